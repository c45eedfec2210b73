#pragma once
// Outputs are written to a temporary file beside the target and renamed over
// it, so a failed or interrupted write never leaves a truncated file behind
// (and never destroys the previous version of the target).

#include <filesystem>
#include <functional>

namespace hexray {

/// Throws the InputError write_file_atomically would give for `path`'s
/// folder (missing, not a folder, not writable), so a command can fail
/// before it does any work.
void check_output_folder(const std::filesystem::path& path);

/// Calls `write(tmp)` with a fresh path in the target's folder, then renames
/// `tmp` to `path` (where `path` is an existing regular file: swaps the two
/// in one step and removes the old one, which ext4 does without first
/// writing the new file's data out, as it does for a rename over a file). If `write` throws, the temporary file is removed and the
/// exception propagates; `path` is left untouched. Throws InputError when the
/// folder does not exist, is not a folder or takes no new file, or the
/// rename fails.
void write_file_atomically(const std::filesystem::path& path,
                           std::function<void(const std::filesystem::path& tmp)> write);

}  // namespace hexray
