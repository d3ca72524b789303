// The ustar archive of `serve`'s cut-sheet download (docs/serve_api.md): 512-byte headers of
// octal fields, each file's bytes padded to 512, two zero blocks at the end (POSIX.1-2001 pax
// "ustar Interchange Format").
#include "view/tar_archive.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace straightstrip::view {
namespace {

constexpr std::size_t kBlock = 512;

// An octal number in `width` bytes: width − 1 digits, zero-padded, and a NUL.
void octal(char* field, std::size_t width, unsigned long long value) {
  if (value >> (3 * (width - 1))) throw std::invalid_argument("tar: a number too large for its header field");
  for (std::size_t i = width - 1; i-- > 0; value >>= 3) field[i] = static_cast<char>('0' + (value & 7));
  field[width - 1] = '\0';
}

std::array<char, kBlock> header(const std::string& name, std::size_t size, std::time_t mtime) {
  std::array<char, kBlock> h{};
  if (name.size() > 100) throw std::invalid_argument("tar: path over 100 bytes: " + name);
  std::memcpy(h.data(), name.data(), name.size());
  octal(h.data() + 100, 8, 0644);              // mode
  octal(h.data() + 108, 8, 0);                 // uid
  octal(h.data() + 116, 8, 0);                 // gid
  octal(h.data() + 124, 12, size);             // size
  octal(h.data() + 136, 12, static_cast<unsigned long long>(std::max<std::time_t>(mtime, 0)));
  h[156] = '0';                                // a regular file
  std::memcpy(h.data() + 257, "ustar", 6);     // magic with its NUL
  std::memcpy(h.data() + 263, "00", 2);        // version
  // The checksum is the byte sum of the header with its own field read as eight spaces.
  std::memset(h.data() + 148, ' ', 8);
  unsigned sum = 0;
  for (const char c : h) sum += static_cast<unsigned char>(c);
  octal(h.data() + 148, 7, sum);  // six digits, NUL, and the space already there
  return h;
}

}  // namespace

std::string tar_archive(const std::vector<std::pair<std::string, std::string>>& files, std::time_t mtime) {
  std::string out;
  for (const auto& [name, bytes] : files) {
    const auto h = header(name, bytes.size(), mtime);
    out.append(h.data(), h.size());
    out += bytes;
    out.append((kBlock - bytes.size() % kBlock) % kBlock, '\0');
  }
  out.append(2 * kBlock, '\0');
  return out;
}

std::vector<std::pair<std::string, std::string>> folder_files(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path base = fs::path(dir).parent_path();
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    out.emplace_back(fs::relative(entry.path(), base).generic_string(), bytes.str());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace straightstrip::view
