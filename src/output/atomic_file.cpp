// One temporary-and-rename writer for every file the program writes (docs/format.md): the
// meshes the generator writes, tilings, OBJ and SVG pictures, checkpoints, check reports.
#include "output/atomic_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace straightstrip {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const std::string temporary = path + ".tmp";
  auto discard = [&temporary] {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
  };
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw FileWriteError(path, std::strerror(errno));
    try {
      write(out);
    } catch (...) {
      out.close();
      discard();
      throw;
    }
    out.flush();
    out.close();
    if (!out) {
      discard();
      throw FileWriteError(path, "writing failed (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    discard();
    throw FileWriteError(path, ec.message());
  }
}

void check_writable(const std::string& path) {
  const std::string temporary = path + ".tmp";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw FileWriteError(path, "is a directory");
  const bool existed = std::filesystem::exists(temporary, ec);
  {
    // Appending leaves a temporary that is there already (another run's) as it was.
    std::ofstream out(temporary, std::ios::binary | std::ios::app);
    if (!out) throw FileWriteError(path, std::strerror(errno));
  }
  if (!existed) std::filesystem::remove(temporary, ec);
}

void write_file_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&text](std::ostream& out) { out << text; });
}

}  // namespace straightstrip
