// Tests for the numerical sanity checks (src/mesh/numerical_sanity.cpp) and the mesh checksum
// (src/mesh/mesh_checksum.cpp): what is refused, with which numbers and element, and what a
// checksum does and does not depend on.
#include "mesh/generators.h"
#include "mesh/mesh_checksum.h"
#include "mesh/numerical_sanity.h"
#include "mesh/topology.h"

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

using namespace straightstrip;

namespace {

std::string refusal(const RawMesh& raw, const GeometryLimits& limits) {
  try {
    check_geometry_scale(raw, build_disk_topology(raw), limits);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The 50-face hat with vertex v's coordinate k replaced by `value` (exactly, as a file would hold it).
RawMesh hat_with(int v, int k, const std::string& value) {
  RawMesh raw = generate("hat", 50);
  raw.file = "hat50.off";
  raw.points[v][k] = *parse_decimal(value);
  return raw;
}

GeometryLimits double_kernel_limits() {
  GeometryLimits limits;
  limits.min_corner_angle = min_corner_angle_for(false);
  return limits;
}

}  // namespace

TEST_CASE("sanity: a generated mesh passes both kernels' limits", "[sanity]") {
  for (const char* shape : {"hat", "grid", "roof", "cylinder"}) {
    const RawMesh raw = generate(shape, 200);
    CHECK(refusal(raw, double_kernel_limits()).empty());
    CHECK(refusal(raw, GeometryLimits{}).empty());
  }
}

TEST_CASE("sanity: a vertex moved to -8e11 is refused by name, with its distance and ratio", "[sanity]") {
  // The mutation fuzz of issue 27: walk ended in "straightest_exit: target angle beyond Θ(v)".
  const RawMesh raw = hat_with(7, 0, "-8e11");
  const std::string message = refusal(raw, GeometryLimits{});  // the exact kernel's limits too
  CHECK(message.find("vertex 7 is out of scale") != std::string::npos);
  CHECK(message.find("8e+11 from the median vertex") != std::string::npos);
  CHECK(message.find("limit 1e+06 times") != std::string::npos);
  CHECK(message.find("--allow-extreme-geometry") != std::string::npos);
}

TEST_CASE("sanity: the outlier limit is a ratio to the median distance, not an absolute size", "[sanity]") {
  // Scaled by 1e9 as a whole, the hat is as sane as at its own size.
  RawMesh big = generate("hat", 50);
  for (auto& p : big.points)
    for (auto& c : p) c = *parse_decimal(exact_text(c.exact * mpq_class(1000000000)));
  CHECK(refusal(big, double_kernel_limits()).empty());
  // A vertex at 2e5 of a unit mesh is within 1e6 times the median distance; at 2e6 it is not.
  GeometryLimits outliers_only;  // no corner limit: the spike's angles are the next check's
  CHECK(refusal(hat_with(7, 2, "2e5"), outliers_only).empty());
  CHECK(refusal(hat_with(7, 2, "2e6"), outliers_only).find("vertex 7 is out of scale") != std::string::npos);
}

TEST_CASE("sanity: corner angles below 1e-10 rad are refused for the double kernel only", "[sanity]") {
  // Two triangles on the edge (0, 3), vertex 3 a hair off the y axis: face 1's corners at
  // vertices 0 and 2 are about 2e-12 rad, while every vertex is within the outlier limit.
  RawMesh raw;
  raw.file = "sliver.off";
  for (const char* p : {"0 0 0", "1 0 0", "0 1 0", "1e-12 0.5 0"}) {
    std::istringstream in(p);
    std::array<InputNumber, 3> q;
    for (auto& c : q) {
      std::string t;
      in >> t;
      c = *parse_decimal(t);
    }
    raw.points.push_back(q);
  }
  raw.faces = {{0, 1, 3}, {0, 3, 2}};
  raw.point_line = {0, 0, 0, 0};
  raw.face_line = {0, 0};
  GeometryLimits limits = double_kernel_limits();
  const std::string message = refusal(raw, limits);
  CHECK(message.find("face 1 has a corner angle of 2e-12 rad at vertex") != std::string::npos);
  CHECK(message.find("below 1e-10 rad") != std::string::npos);
  CHECK(message.find("--kernel exact") != std::string::npos);
  CHECK(refusal(raw, GeometryLimits{}).empty());  // exact kernel: resolved exactly
  limits.min_corner_angle = 1e-13;
  CHECK(refusal(raw, limits).empty());
}

TEST_CASE("checksum: depends on exact coordinates and ids, not on the file format", "[checksum]") {
  const RawMesh hat = generate("hat", 50);
  const Topology topology = build_disk_topology(hat);
  const std::string sum = mesh_checksum(hat, topology);
  CHECK(is_mesh_checksum(sum));
  CHECK(sum.rfind("fnv1a64:", 0) == 0);
  // The same mesh through the exact OFF writer and reader: the same checksum.
  std::stringstream off;
  write_off(hat, off);
  const RawMesh back = read_off(off, "back.off");
  CHECK(mesh_checksum(back, build_disk_topology(back)) == sum);
  // One coordinate changed in its last digit, or two faces swapped: another checksum.
  RawMesh moved = hat;
  moved.points[5][2].exact += mpq_class(1, 1000000000);
  CHECK(mesh_checksum(moved, topology) != sum);
  RawMesh swapped = hat;
  std::swap(swapped.faces[0], swapped.faces[1]);
  CHECK(mesh_checksum(swapped, build_disk_topology(swapped)) != sum);
  // Not a checksum: a wrong prefix, upper case, a short digest.
  CHECK_FALSE(is_mesh_checksum("sha256:0123456789abcdef"));
  CHECK_FALSE(is_mesh_checksum("fnv1a64:0123456789ABCDEF"));
  CHECK_FALSE(is_mesh_checksum("fnv1a64:0123"));
}

TEST_CASE("checksum: FNV-1a of the canonical text, as docs/format.md defines it", "[checksum]") {
  // An independent computation of the documented definition for the unit triangle.
  RawMesh tri;
  tri.file = "tri.off";
  tri.points = {{*parse_decimal("0"), *parse_decimal("0"), *parse_decimal("0")},
                {*parse_decimal("1"), *parse_decimal("0"), *parse_decimal("0")},
                {*parse_decimal("0"), *parse_decimal("0.5"), *parse_decimal("0")}};
  tri.faces = {{0, 1, 2}};
  tri.point_line = {0, 0, 0};
  tri.face_line = {0};
  const std::string text = "vertices 3\n0 0 0\n1 0 0\n0 0.5 0\ntriangles 1\n0 1 2\n";
  unsigned long long h = 14695981039346656037ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char expected[32];
  std::snprintf(expected, sizeof expected, "fnv1a64:%016llx", h);
  CHECK(mesh_checksum(tri, build_disk_topology(tri)) == expected);
}
