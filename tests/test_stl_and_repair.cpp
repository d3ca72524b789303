// Tests of the STL reader (src/mesh/raw_mesh.cpp) and of --repair (src/mesh/repair.cpp):
// an STL in either encoding reads as the same mesh as the OFF of it; a soup with duplicate
// vertices, flipped faces, a degenerate face and a stray component is repaired into the
// disk it came from, each change counted; a refused soup's message suggests --repair.
#include "mesh/generators.h"
#include "mesh/raw_mesh.h"
#include "mesh/repair.h"
#include "mesh/topology.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace straightstrip;

namespace {

// A generated mesh with every coordinate rounded to a float, so that binary STL holds it exactly.
RawMesh float_mesh(const std::string& shape, long faces) {
  RawMesh mesh = generate(shape, faces, 3);
  for (auto& p : mesh.points)
    for (auto& c : p) c = InputNumber::from_double(static_cast<float>(c.nearest));
  return mesh;
}

std::string ascii_stl(const RawMesh& mesh) {
  std::ostringstream out;
  out << "solid test\n";
  for (const auto& f : mesh.faces) {
    out << "  facet normal 0 0 1\n    outer loop\n";
    for (int v : f) {
      const auto& p = mesh.points[static_cast<size_t>(v)];
      out << "      vertex " << exact_text(p[0].exact) << ' ' << exact_text(p[1].exact) << ' ' << exact_text(p[2].exact)
          << "\n";
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid test\n";
  return out.str();
}

void put_u32(std::string& s, std::uint32_t u) {
  for (int k = 0; k < 4; ++k) s.push_back(static_cast<char>((u >> (8 * k)) & 0xff));
}
void put_float(std::string& s, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  put_u32(s, u);
}

// The header deliberately starts with "solid", as many exporters' binary files do.
std::string binary_stl(const RawMesh& mesh) {
  std::string s = "solid but binary";
  s.resize(80, ' ');
  put_u32(s, static_cast<std::uint32_t>(mesh.faces.size()));
  for (const auto& f : mesh.faces) {
    for (int k = 0; k < 3; ++k) put_float(s, 0);
    for (int v : f)
      for (int k = 0; k < 3; ++k) put_float(s, static_cast<float>(mesh.points[static_cast<size_t>(v)][k].nearest));
    s += std::string(2, '\0');
  }
  return s;
}

// Each face as its corners' exact coordinates: two meshes with the same geometry and
// connectivity but other vertex numbers compare equal.
using Corner = std::array<mpq_class, 3>;
std::vector<std::vector<Corner>> faces_by_coordinates(const RawMesh& mesh) {
  std::vector<std::vector<Corner>> out;
  for (const auto& f : mesh.faces) {
    std::vector<Corner> face;
    for (int v : f) {
      const auto& p = mesh.points[static_cast<size_t>(v)];
      face.push_back({p[0].exact, p[1].exact, p[2].exact});
    }
    out.push_back(face);
  }
  return out;
}

// Each face as its own three vertices (an STL-like soup), every third face turned over.
RawMesh soup_of(const RawMesh& mesh, long& flipped) {
  RawMesh soup;
  soup.file = "soup";
  flipped = 0;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    std::vector<int> face;
    for (int v : mesh.faces[f]) {
      face.push_back(static_cast<int>(soup.points.size()));
      soup.points.push_back(mesh.points[static_cast<size_t>(v)]);
    }
    if (f % 3 == 1) {
      std::swap(face[1], face[2]);
      ++flipped;
    }
    soup.faces.push_back(face);
  }
  soup.point_line.assign(soup.points.size(), 0);
  soup.face_line.assign(soup.faces.size(), 0);
  return soup;
}

std::array<InputNumber, 3> point(double x, double y, double z) {
  return {InputNumber::from_double(x), InputNumber::from_double(y), InputNumber::from_double(z)};
}

}  // namespace

TEST_CASE("STL in both encodings reads as the same mesh as the OFF of it", "[io][stl]") {
  const RawMesh mesh = float_mesh("scan", 300);
  std::stringstream off;
  write_off(mesh, off);
  const RawMesh from_off = read_off(off, "m.off");
  std::istringstream ascii(ascii_stl(mesh)), binary(binary_stl(mesh));
  const RawMesh from_ascii = read_stl(ascii, "m.stl");
  const RawMesh from_binary = read_stl(binary, "m.stl");
  for (const RawMesh* stl : {&from_ascii, &from_binary}) {
    // Shared vertices recovered: as many as the OFF has, each face the same corners in order.
    CHECK(stl->points.size() == from_off.points.size());
    CHECK(stl->faces.size() == from_off.faces.size());
    CHECK(faces_by_coordinates(*stl) == faces_by_coordinates(from_off));
    CHECK_NOTHROW(build_disk_topology(*stl));
  }
  CHECK(from_ascii.points.size() == from_binary.points.size());
  // ASCII STL names lines: face 5 is the sixth facet, which starts on line 2 + 7·5.
  CHECK(from_ascii.face_name(5) == "face 5 (line 37)");
}

TEST_CASE("bad STL files are refused naming the facet, line or byte", "[io][stl]") {
  const RawMesh mesh = float_mesh("grid", 8);
  std::string bin = binary_stl(mesh);
  {
    std::istringstream truncated(bin.substr(0, bin.size() - 7));
    // Not the binary layout's size, and it starts with "solid": read as ASCII, which fails.
    CHECK_THROWS_AS(read_stl(truncated, "t.stl"), InputError);
  }
  {
    std::string no_solid = bin;
    no_solid.replace(0, 5, "xxxxx");
    std::istringstream truncated(no_solid.substr(0, no_solid.size() - 7));
    CHECK_THROWS_WITH(read_stl(truncated, "t.stl"), Catch::Contains("announces 8 facets") && Catch::Contains("truncated"));
  }
  {
    std::string nan = bin;
    const float q = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(nan.data() + 84 + 50 * 3 + 12 + 4, &q, 4);  // facet 3, vertex 0, y
    std::istringstream in(nan);
    CHECK_THROWS_WITH(read_stl(in, "n.stl"), Catch::Contains("facet 3") && Catch::Contains("nan"));
  }
  {
    std::string text = ascii_stl(mesh);
    const size_t second = text.find("endloop", text.find("endloop") + 1);
    text.insert(second, "      vertex 0 0 0\n");  // facet 1 gets a fourth vertex
    std::istringstream in(text);
    CHECK_THROWS_WITH(read_stl(in, "a.stl"), Catch::Contains("a.stl:14") && Catch::Contains("facet 1") &&
                                                  Catch::Contains("more than 3 vertices"));
  }
  {
    std::istringstream in("solid x\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 zero\n");
    CHECK_THROWS_WITH(read_stl(in, "b.stl"), Catch::Contains("b.stl:4") && Catch::Contains("'zero'"));
  }
  {
    std::istringstream in("solid x\n  facet normal 0 0 1\n    outer loop\n");
    CHECK_THROWS_WITH(read_stl(in, "c.stl"), Catch::Contains("ends inside facet 0"));
  }
}

TEST_CASE("repair mends a soup with duplicate vertices, flipped faces, a degenerate face and a stray piece",
          "[repair]") {
  const RawMesh disk = generate("jittered_grid", 200, 2);
  long flipped = 0;
  RawMesh soup = soup_of(disk, flipped);
  const long corners = static_cast<long>(soup.points.size());
  // A copy of vertex 0 moved by 1e-9 (well within 1e-6 of the diagonal √2) used by face 0.
  soup.points.push_back(soup.points[0]);
  soup.points.back()[0] = InputNumber::from_double(soup.points[0][0].nearest + 1e-9);
  soup.faces[0][0] = static_cast<int>(soup.points.size()) - 1;
  // A degenerate face (collinear corners), a stray triangle far off and an unused vertex.
  const int n = static_cast<int>(soup.points.size());
  for (auto p : {point(5, 5, 0), point(6, 5, 0), point(7, 5, 0), point(9, 9, 1), point(10, 9, 1), point(9, 10, 1),
                 point(-4, -4, -4)})
    soup.points.push_back(p);
  soup.faces.push_back({n, n + 1, n + 2});
  soup.faces.push_back({n + 3, n + 4, n + 5});
  soup.point_line.assign(soup.points.size(), 0);
  soup.face_line.assign(soup.faces.size(), 0);

  // Refused as it is, with the advice.
  CHECK_THROWS_WITH(build_disk_topology_suggesting_repair(soup),
                    Catch::Contains("same coordinates") && Catch::Contains("--repair would have merged") &&
                        Catch::Contains("rerun with --repair"));

  RepairReport report;
  const RawMesh repaired = repair_mesh(soup, report);
  // Every corner beyond the first at each grid vertex is an exact duplicate.
  CHECK(report.merged_duplicates == corners - static_cast<long>(disk.points.size()));
  CHECK(report.merged_near == 1);
  CHECK(report.degenerate_faces == 1);
  CHECK(report.duplicate_faces == 0);
  // One orientation for all: the flipped third, or (CGAL keeps the other) the rest.
  CHECK((report.reversed_faces == flipped ||
         report.reversed_faces == static_cast<long>(disk.faces.size()) + 1 - flipped));
  CHECK(report.components == 2);
  CHECK(report.dropped_component_faces == 1);
  CHECK(report.isolated_vertices == 2);  // corner 0, which face 0 no longer uses, and the stray one
  const std::vector<std::string> changes = report.changes();
  CHECK(changes.size() == 6);

  // The disk again: its vertices (exact coordinates kept), its faces, one orientation.
  CHECK(repaired.points.size() == disk.points.size());
  CHECK(repaired.faces.size() == disk.faces.size());
  Topology topology;
  REQUIRE_NOTHROW(topology = build_disk_topology(repaired));
  std::map<Corner, int> original;
  for (size_t v = 0; v < disk.points.size(); ++v)
    original[{disk.points[v][0].exact, disk.points[v][1].exact, disk.points[v][2].exact}] = static_cast<int>(v);
  long same = 0, opposite = 0;
  std::map<std::vector<int>, int> disk_faces;
  for (const auto& f : disk.faces) disk_faces[f] = 1;
  auto rotations = [](std::vector<int> f) {
    std::vector<std::vector<int>> out;
    for (int k = 0; k < 3; ++k) {
      out.push_back(f);
      std::rotate(f.begin(), f.begin() + 1, f.end());
    }
    return out;
  };
  for (const auto& f : repaired.faces) {
    std::vector<int> ids;
    for (int v : f) {
      const auto& p = repaired.points[static_cast<size_t>(v)];
      REQUIRE(original.count({p[0].exact, p[1].exact, p[2].exact}));
      ids.push_back(original.at({p[0].exact, p[1].exact, p[2].exact}));
    }
    bool found = false;
    for (const auto& r : rotations(ids)) found = found || disk_faces.count(r);
    if (found) ++same;
    else {
      std::swap(ids[1], ids[2]);
      for (const auto& r : rotations(ids)) found = found || disk_faces.count(r);
      if (found) ++opposite;
    }
  }
  CHECK(same + opposite == static_cast<long>(disk.faces.size()));
  CHECK((same == 0 || opposite == 0));
}

TEST_CASE("a mesh that needs no repair is left as it is, and its refusals suggest nothing", "[repair]") {
  const RawMesh disk = generate("hat", 300);
  RepairReport report;
  const RawMesh repaired = repair_mesh(disk, report);
  CHECK(report.changes().empty());
  CHECK(faces_by_coordinates(repaired) == faces_by_coordinates(disk));
  CHECK(repair_advice(disk).empty());
  // Two boundary loops (a hole) are not --repair's to mend: the refusal stays as it was.
  RawMesh holed = generate("grid", 200);
  holed.faces.erase(holed.faces.begin() + 90, holed.faces.begin() + 92);
  holed.face_line.resize(holed.faces.size());
  try {
    build_disk_topology_suggesting_repair(holed);
    FAIL("a mesh with a hole was accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Contains("boundary loops") && !Catch::Contains("--repair"));
  }
}
