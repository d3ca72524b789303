// Writing an output file whole or not at all: the text goes to a temporary beside the target
// and is renamed over it, so a reader (a viewer, `check`, a resumed run reading its
// checkpoint) sees the old file or the new one, never a part (docs/format.md).
#pragma once

#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace straightstrip {

// A file that could not be written; what() names the path and the reason, which callers
// may also word their own way.
class FileWriteError : public std::runtime_error {
 public:
  FileWriteError(const std::string& file, const std::string& why)
      : std::runtime_error("cannot write '" + file + "': " + why), path(file), reason(why) {}
  std::string path, reason;
};

// Writes `text` to `path` through `path` + ".tmp": written, flushed, renamed. On failure the
// temporary is removed and FileWriteError is thrown; `path` is then as it was.
void write_file_atomically(const std::string& path, const std::string& text);

// The same for a writer that streams its text (`write` may throw: the temporary is removed
// and the exception passes on).
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// Throws FileWriteError when `path` could not be written now (its folder missing or read-only,
// or `path` a folder), so that a command can refuse before its computation rather than after.
// Leaves no file behind.
void check_writable(const std::string& path);

}  // namespace straightstrip
