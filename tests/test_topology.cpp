// Tests for the disk validation and halfedge connectivity (src/mesh/topology.cpp).
//
// Connectivity is checked by its invariants (twins are involutions between opposite
// halfedges, the boundary loop is closed and counter-clockwise, turning around a vertex
// visits exactly the faces that contain it, V − E + F = 1) and every rejection by a small
// mesh whose message must name the offending element.
#include "mesh/topology.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

using namespace straightstrip;
namespace fs = std::filesystem;

namespace {

InputNumber integer(long n) {
  InputNumber x;
  x.exact = n;
  x.nearest = static_cast<double>(n);
  return x;
}

InputNumber decimal(const char* text) { return *parse_decimal(text); }

// A planar grid of (nx+1) x (ny+1) vertices, counter-clockwise, as quads or split triangles.
RawMesh grid(int nx, int ny, bool triangles) {
  RawMesh m;
  m.file = "grid";
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.points.push_back({integer(i), integer(j), integer(0)});
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      if (triangles) {
        m.faces.push_back({a, b, c});
        m.faces.push_back({a, c, d});
      } else {
        m.faces.push_back({a, b, c, d});
      }
    }
  return m;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError was thrown");
  return "";
}

// Every invariant the header promises, checked from scratch.
void check_invariants(const RawMesh& raw, const Topology& t) {
  const int nh = 3 * t.num_faces();
  REQUIRE(static_cast<int>(t.twin.size()) == nh);
  REQUIRE(t.num_vertices() == static_cast<int>(raw.points.size()));
  int boundary = 0;
  for (int h = 0; h < nh; ++h) {
    if (t.twin[h] < 0) {
      ++boundary;
      continue;
    }
    REQUIRE(t.twin[t.twin[h]] == h);
    REQUIRE(t.source(t.twin[h]) == t.target(h));
    REQUIRE(t.target(t.twin[h]) == t.source(h));
  }
  // The loop is every boundary halfedge once, each one's target the next one's source.
  REQUIRE(static_cast<int>(t.boundary_loop.size()) == boundary);
  std::set<int> in_loop(t.boundary_loop.begin(), t.boundary_loop.end());
  REQUIRE(static_cast<int>(in_loop.size()) == boundary);
  for (size_t k = 0; k < t.boundary_loop.size(); ++k) {
    const int h = t.boundary_loop[k], g = t.boundary_loop[(k + 1) % t.boundary_loop.size()];
    REQUIRE(t.twin[h] < 0);
    REQUIRE(t.target(h) == t.source(g));
  }
  // Turning counter-clockwise from vertex_halfedge visits exactly the faces holding v.
  std::vector<std::set<int>> faces_at(t.num_vertices());
  for (int f = 0; f < t.num_faces(); ++f)
    for (int v : t.faces[f]) faces_at[v].insert(f);
  for (int v = 0; v < t.num_vertices(); ++v) {
    const int start = t.vertex_halfedge[v];
    REQUIRE(t.source(start) == v);
    std::set<int> visited;
    for (int h = start; h >= 0;) {
      REQUIRE(t.source(h) == v);
      REQUIRE(visited.insert(Topology::face_of(h)).second);
      h = t.ccw_around_source(h);
      if (h == start) break;
    }
    REQUIRE(visited == faces_at[v]);
    // A boundary vertex is one with a boundary halfedge in or out.
    bool touches_boundary = false;
    for (int f : faces_at[v])
      for (int i = 0; i < 3; ++i) {
        const int h = 3 * f + i;
        if (t.twin[h] < 0 && (t.source(h) == v || t.target(h) == v)) touches_boundary = true;
      }
    REQUIRE(t.is_boundary_vertex(v) == touches_boundary);
  }
  const long edges = (3L * t.num_faces() + boundary) / 2;
  REQUIRE(t.num_vertices() - edges + t.num_faces() == 1);
}

// Twice the signed area enclosed by the boundary loop in the xy-plane, exactly.
mpq_class loop_area2(const RawMesh& raw, const Topology& t) {
  mpq_class sum = 0;
  for (int h : t.boundary_loop) {
    const auto& a = raw.points[t.source(h)];
    const auto& b = raw.points[t.target(h)];
    sum += a[0].exact * b[1].exact - a[1].exact * b[0].exact;
  }
  return sum;
}

}  // namespace

TEST_CASE("a 2x2 quad grid triangulated into fans has the right connectivity", "[topology]") {
  const RawMesh raw = grid(2, 2, false);
  std::vector<std::string> notes;
  const Topology t = build_disk_topology(raw, {.triangulate_polygons = true}, &notes);
  REQUIRE(t.num_faces() == 8);
  REQUIRE(t.num_vertices() == 9);
  check_invariants(raw, t);
  // 16 edges: the 8 on the square's outline and 8 inside (4 grid edges, 4 diagonals).
  CHECK(std::count(t.twin.begin(), t.twin.end(), -1) == 8);
  CHECK(t.boundary_loop.size() == 8);
  CHECK(loop_area2(raw, t) == 2 * 4);  // counter-clockwise, around the 2x2 square
  CHECK_FALSE(t.is_boundary_vertex(4));
  for (int v : {0, 1, 2, 3, 5, 6, 7, 8}) CHECK(t.is_boundary_vertex(v));
  // Fans from the first corner: quad (0, 1, 4, 3) becomes (0, 1, 4) and (0, 4, 3).
  CHECK(t.faces[0] == std::array<int, 3>{0, 1, 4});
  CHECK(t.faces[1] == std::array<int, 3>{0, 4, 3});
  REQUIRE(notes.size() == 4);
  CHECK(notes[0] == "face 0: 4-gon split into 2 triangles");
  // The centre vertex has six faces around it: turning visits them all and comes back.
  int turns = 0;
  for (int h = t.vertex_halfedge[4]; turns == 0 || h != t.vertex_halfedge[4];
       h = t.ccw_around_source(h))
    ++turns;
  CHECK(turns == 6);
}

TEST_CASE("polygons are refused unless triangulation is asked for", "[topology]") {
  RawMesh raw = grid(1, 1, false);
  raw.face_line = {40};
  CHECK_THAT(message_of([&] { build_disk_topology(raw); }),
             Catch::Contains("grid: face 0 (line 40) is a 4-gon") &&
                 Catch::Contains("--triangulate"));
  // A long list of polygons is summarised after the first few.
  std::vector<std::string> notes;
  const RawMesh big = grid(4, 4, false);
  const Topology t = build_disk_topology(big, {.triangulate_polygons = true}, &notes);
  check_invariants(big, t);
  REQUIRE(notes.size() == 11);
  CHECK_THAT(notes.back(), Catch::Contains("16 polygons became 32 triangles"));
}

TEST_CASE("clockwise meshes are valid too; their boundary loop runs clockwise", "[topology]") {
  RawMesh raw = grid(3, 2, true);
  for (auto& f : raw.faces) std::reverse(f.begin(), f.end());
  const Topology t = build_disk_topology(raw);
  check_invariants(raw, t);
  CHECK(t.boundary_loop.size() == 10);
  CHECK(loop_area2(raw, t) == -2 * 6);
}

TEST_CASE("zero area is decided exactly, in the rationals the file denotes", "[topology]") {
  RawMesh raw;
  raw.points = {{integer(0), integer(0), integer(0)},
                {integer(1), integer(0), integer(0)},
                {decimal("0.1"), decimal("0.3"), integer(0)},
                {decimal("0.2"), decimal("0.6"), integer(0)},
                {decimal("0.3"), decimal("0.9"), integer(0)}};
  // A fan round vertex 1 closed by the triangle (2, 3, 4): a disk, if that one has area.
  raw.faces = {{0, 1, 2}, {2, 1, 3}, {3, 1, 4}, {2, 3, 4}};
  raw.face_line = {6, 7, 8, 9};
  // The doubles nearest to these corners are not collinear; the rationals are.
  const auto& p = raw.points;
  const double cross = (p[3][0].nearest - p[2][0].nearest) * (p[4][1].nearest - p[2][1].nearest) -
                       (p[3][1].nearest - p[2][1].nearest) * (p[4][0].nearest - p[2][0].nearest);
  CHECK(cross != 0);
  CHECK_THAT(message_of([&] { build_disk_topology(raw); }),
             Catch::Contains("face 3 (line 9) has zero area") &&
                 Catch::Contains("vertex 2, vertex 3 and vertex 4 are collinear"));
  // A sliver with height 10^-30 is not degenerate.
  raw.points[4] = {decimal("0.3"), decimal("0.900000000000000000000000000001"), integer(0)};
  check_invariants(raw, build_disk_topology(raw));
}

TEST_CASE("duplicates are exact equalities of the coordinates, whatever their spelling",
          "[topology]") {
  RawMesh raw = grid(2, 1, true);
  raw.points.push_back({decimal("1.000"), decimal("10e-1"), decimal("-0")});  // = vertex 4
  raw.faces.push_back({4, 1, 2});
  CHECK_THAT(message_of([&] { build_disk_topology(raw); }),
             Catch::Contains("vertex 6 has the same coordinates as vertex 4 (1, 1, 0)"));
}

TEST_CASE("face lists that are not triangles of the mesh are refused first", "[topology]") {
  RawMesh raw = grid(1, 1, true);
  raw.faces[1] = {0, 2};
  CHECK_THAT(message_of([&] { build_disk_topology(raw); }),
             Catch::Contains("face 1 has 2 vertices"));
  raw.faces[1] = {0, 2, 0};
  CHECK_THAT(message_of([&] { build_disk_topology(raw); }),
             Catch::Contains("face 1 lists vertex 0 more than once"));
  raw.faces[1] = {0, 2, 9};
  CHECK_THAT(message_of([&] { build_disk_topology(raw); }),
             Catch::Contains("face 1 refers to vertex 9, but the mesh has 4 vertices"));
  raw.faces.clear();
  CHECK_THAT(message_of([&] { build_disk_topology(raw); }), Catch::Contains("no faces"));
}

TEST_CASE("a vertex with two boundary gaps in one component is non-manifold", "[topology]") {
  // A U of seven unit squares round the centre of a 3x3 block, its two arms pinched
  // together at the top: the pinch vertex has two fans, each between two boundary gaps.
  RawMesh raw;
  std::vector<int> id(16, -1);
  const int pinch_from = 3 * 4 + 2, pinch_to = 3 * 4 + 1;  // (2, 3) becomes (1, 3)
  for (int k = 0; k < 16; ++k) {
    if (k == pinch_from) continue;
    id[k] = static_cast<int>(raw.points.size());
    raw.points.push_back({integer(k % 4), integer(k / 4), integer(0)});
  }
  id[pinch_from] = id[pinch_to];
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      if ((i == 1 && j == 1) || (i == 1 && j == 2)) continue;
      const int a = j * 4 + i, b = a + 1, c = a + 5, d = a + 4;
      raw.faces.push_back({id[a], id[b], id[c]});
      raw.faces.push_back({id[a], id[c], id[d]});
    }
  CHECK_THAT(message_of([&] { build_disk_topology(raw); }),
             Catch::Contains("vertex " + std::to_string(id[pinch_to]) +
                             " is not a manifold vertex: its 3 faces form 2 fans"));
}

TEST_CASE("a punctured torus has one boundary loop but is not a disk", "[topology]") {
  RawMesh raw;
  const int n = 4;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      raw.points.push_back({integer(i), integer(j), integer((i * 7 + j * 3) % 5)});
  // Grid coordinates are only labels here; what matters is the wrap-around connectivity,
  // and the varying heights keep every triangle non-degenerate.
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * n + i, b = j * n + (i + 1) % n, c = ((j + 1) % n) * n + (i + 1) % n,
                d = ((j + 1) % n) * n + i;
      if (i + j > 0) raw.faces.push_back({a, b, c});
      raw.faces.push_back({a, c, d});
    }
  CHECK_THAT(message_of([&] { build_disk_topology(raw); }),
             Catch::Contains("Euler characteristic -1 (genus 1)"));
}

TEST_CASE("every file in tests/data/bad is refused, naming the element at fault",
          "[topology][io]") {
  struct Case {
    const char* file;
    std::vector<const char*> expected;
  };
  const std::vector<Case> cases = {
      {"nonmanifold_edge.off",
       {"edge (1, 2) is shared by 3 faces (face 0 (line 9), face 1 (line 10), face 2 (line 11))",
        "not a 2-manifold"}},
      {"nonmanifold_vertex.off", {"vertex 2 (line 6) is not a manifold vertex", "2 fans"}},
      {"inconsistent_orientation.off",
       {"edge (1, 2) runs from vertex 1 to vertex 2 in both face 0 (line 8) and face 1 (line 9)",
        "not consistently oriented"}},
      {"two_components.off", {"2 connected components", "face 1 (line 11)"}},
      {"closed.off", {"has no boundary"}},
      {"hole.off", {"2 boundary loops", "vertex 6 (line 10)", "holes are not supported"}},
      {"zero_area.off", {"face 1 (line 10) has zero area"}},
      {"nan.off", {"nan.off:7: vertex 4: coordinate 'nan' is not a finite decimal number"}},
      {"inf.obj", {"inf.obj:4: vertex 2: coordinate 'inf'"}},
      {"unreferenced.off", {"vertex 3 (line 6) is not a corner of any face"}},
      {"duplicate_vertex.off",
       {"vertex 4 (line 8) has the same coordinates as vertex 1 (line 5)"}},
      {"truncated.off", {"truncated.off:8: the file ends after 2 faces", "announced 4"}},
      {"truncated_binary.ply", {"the data ends inside vertex 2 (data byte 28)"}},
      {"quad.off", {"face 0 (line 7) is a 4-gon", "--triangulate"}},
      {"index_out_of_range.obj", {"index_out_of_range.obj:5: face 1: vertex index 5 is out of range"}},
      {"garbage.ply", {"garbage.ply:1:", "'ply'"}},
  };
  const fs::path dir = fs::path(STRAIGHTSTRIP_TEST_DATA) / "bad";
  std::set<std::string> covered;
  for (const Case& c : cases) {
    INFO(c.file);
    covered.insert(c.file);
    const std::string path = (dir / c.file).string();
    const std::string message = message_of([&] { build_disk_topology(read_mesh(path)); });
    CHECK_THAT(message, Catch::StartsWith(path));
    CHECK(message.find('\n') == std::string::npos);
    for (const char* words : c.expected) CHECK_THAT(message, Catch::Contains(words));
  }
  // A new bad file must come with its expected message.
  for (const auto& entry : fs::directory_iterator(dir)) {
    INFO(entry.path());
    CHECK(covered.count(entry.path().filename().string()) == 1);
  }
}

TEST_CASE("validation is fast enough for 256K faces", "[topology]") {
  const RawMesh raw = grid(362, 362, true);  // 262,088 triangles
  const auto start = std::chrono::steady_clock::now();
  const Topology t = build_disk_topology(raw);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(t.num_faces() == 262088);
  CHECK(t.boundary_loop.size() == 4 * 362);
  CHECK(loop_area2(raw, t) == 2 * 362 * 362);
  // Quadratic work would take minutes here; the bound is loose for a shared, slow machine.
  CHECK(seconds < 20);
}
