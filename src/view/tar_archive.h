// A folder's files as one POSIX ustar archive, for `serve` to hand out the workshop folder of
// `sheets` (docs/serve_api.md; thesis Fig. 1.1b) as a single download that `tar -x` unpacks.
#pragma once

#include <ctime>
#include <string>
#include <utility>
#include <vector>

namespace straightstrip::view {

// (path inside the archive, contents) in the order given, regular files of mode 0644 and
// time `mtime`. Throws std::invalid_argument for a path over ustar's 100 bytes (the workshop's
// names are far shorter).
std::string tar_archive(const std::vector<std::pair<std::string, std::string>>& files, std::time_t mtime);

// Every regular file under `dir`, its path relative to `dir`'s parent (so "sheets/cutlist.csv"
// for dir ".../sheets"), sorted by path.
std::vector<std::pair<std::string, std::string>> folder_files(const std::string& dir);

}  // namespace straightstrip::view
