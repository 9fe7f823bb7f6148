#pragma once

// The one way the project saves a user file (a .fdp, a .wrl, a PNG, an export): the new content goes into a
// temporary file beside the target, is flushed to disk, takes the mode of the file it replaces (or the umask
// default for a new file) and is renamed over the target; the folder is synced so the rename survives a crash.
// Any failure leaves an existing file at the target as it was and removes the temporary. Plain C++, no Qt.

#include <functional>
#include <ostream>
#include <string>
#include <string_view>

namespace fdp::sys {

// Writes `contents` to `path` as described above. On failure returns false and, when `error` is not null, sets it
// to what failed, naming the file or folder concerned and the system's reason, e.g. "cannot create a temporary
// file in '/home/me/faces': Permission denied". The message does not repeat the target; callers put it in front
// ("cannot save 'face.fdp': ..."). Never throws except std::bad_alloc.
bool writeFileAtomically(const std::string& path, std::string_view contents, std::string* error);

// The same with the contents streamed by `writeContents` into the temporary, for output too large to hold in
// memory twice. The save fails, as above, when `writeContents` returns false, when the stream is in a failed state
// afterwards, or when a write to the temporary fails. An exception from `writeContents` removes the temporary and
// is passed on.
bool writeFileAtomically(const std::string& path, const std::function<bool(std::ostream&)>& writeContents,
                         std::string* error);

// fsync()s the folder `folder` so that a rename or a new file in it is on disk. False with the reason in `error`
// (when not null) if the folder cannot be opened or synced. writeFileAtomically calls it after the rename, where
// a failure can no longer undo the save and is not reported.
bool syncDirectory(const std::string& folder, std::string* error);

}  // namespace fdp::sys
