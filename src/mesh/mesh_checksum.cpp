// The mesh checksum (mesh_checksum.h; docs/format.md §2): FNV-1a over the canonical text.
#include "mesh/mesh_checksum.h"

#include <cstdint>
#include <cstdio>

namespace straightstrip {
namespace {

// FNV-1a, 64 bits: the offset basis and prime of the published definition.
class Fnv1a64 {
 public:
  void add(const std::string& text) {
    for (unsigned char c : text) hash_ = (hash_ ^ c) * 1099511628211ull;
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

constexpr const char* kPrefix = "fnv1a64:";

}  // namespace

std::string mesh_checksum(const RawMesh& mesh, const Topology& topology) {
  Fnv1a64 h;
  // One token per line, so that no two different meshes share a text.
  h.add("vertices " + std::to_string(mesh.points.size()) + "\n");
  for (const auto& p : mesh.points)
    h.add(exact_text(p[0].exact) + " " + exact_text(p[1].exact) + " " + exact_text(p[2].exact) + "\n");
  h.add("triangles " + std::to_string(topology.faces.size()) + "\n");
  for (const auto& f : topology.faces)
    h.add(std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n");
  char digits[17];
  std::snprintf(digits, sizeof digits, "%016llx", static_cast<unsigned long long>(h.value()));
  return kPrefix + std::string(digits);
}

bool is_mesh_checksum(const std::string& text) {
  const std::string prefix = kPrefix;
  if (text.size() != prefix.size() + 16 || text.compare(0, prefix.size(), prefix) != 0) return false;
  for (size_t i = prefix.size(); i < text.size(); ++i)
    if (!((text[i] >= '0' && text[i] <= '9') || (text[i] >= 'a' && text[i] <= 'f'))) return false;
  return true;
}

}  // namespace straightstrip
