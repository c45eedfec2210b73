// toml++'s parser and printer, compiled once into io: every other file
// includes its headers with TOML_HEADER_ONLY=0 (CMakeLists.txt's hexray_toml),
// so they declare what this file defines, and no process binds the shared
// libtomlplusplus at start-up.
#define TOML_IMPLEMENTATION
#include <toml++/toml.h>
