#pragma once
// hexray's optional shared modules (libhexray_oiio.so, libhexray_assimp.so):
// libraries that bind hundreds of shared objects, or run heavy static
// initialisers, at start-up are kept out of the executable and loaded with
// dlopen the first time a command needs them, so `hexray resample` or
// `hexray info` never pays for image or mesh libraries it does not use.

namespace hexray {

/// Loads `module_file` (e.g. "libhexray_oiio.so") from HEXRAY_MODULE_DIR
/// when set, else beside the running executable, else from the build folder
/// it was built in, and returns what its `entry` function (extern "C",
/// taking nothing) returns. Throws std::runtime_error naming every place
/// tried when none loads. The module stays loaded until the process ends.
const void* load_module_entry(const char* module_file, const char* entry);

}  // namespace hexray
