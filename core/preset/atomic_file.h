// Replacing a file's content atomically, as editors do: through symbolic links to the file they
// point to, keeping its permissions and (where the process may) its owner. What savePreset and
// the editor's settings and autosave write with.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace motionlab {

// Makes file hold text, so that a reader sees the old content or the new one and a failure at
// any step leaves the old file as it was:
// - file is first resolved: a symbolic link (a chain of them, relative ones against the folder
//   of the link) is followed to the file it points to, which is then replaced, and the links
//   stay links; more than 40 links in a row (a loop) are an error. A dangling link creates the file
//   it names, if that file's folder exists.
// - text goes to a new hidden file ".<name>.tmp-<pid>-<n>" in the folder of that target,
//   created exclusively, written, given the target's owner and group (as root, or where the
//   system allows it: best effort) and permissions, synced; then renamed over the target, and
//   the folder synced (best effort).
// - Only a regular file, or nothing, is replaced: a device, FIFO or socket at the target is
//   refused, and a folder cannot be replaced by a file.
// Returns nothing on success, or the reason it failed, without the file's name ("the folder a/b
// does not exist", "cannot create a temporary file in the folder: Permission denied"), with
// the target added when it is not file itself. Does not create folders. Throws only bad_alloc.
std::optional<std::string> replaceFileAtomically(const std::filesystem::path& file,
                                                 std::string_view text);

}  // namespace motionlab
