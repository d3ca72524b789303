// Tests of the mesh generators (src/mesh/generators.cpp): the analogues of the thesis' test
// meshes (Table 5.1, Fig. 5.1) and the analytic shapes of docs/algorithm.md §14.2. Each test states a fact
// about the generated mesh that a wrong generator would break: face counts, exact
// coordinates, points on the analytic surface, orientation, disk topology, determinism.
#include <catch2/catch.hpp>

#include "mesh/generators.h"
#include "mesh/raw_mesh.h"
#include "mesh/topology.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <cstdint>
#include <unordered_map>
#include <vector>

using namespace straightstrip;
using Catch::Matchers::Contains;

namespace {

const std::vector<std::string> kShapes = {"grid",     "jittered_grid", "hat",     "taller_hat", "hull",
                                          "fuselage", "hood",          "cylinder", "cone",       "saddle",
                                          "roof",     "paraboloid",    "mushroom", "terrain",    "lshape",
                                          "scan",     "refined"};

// Shapes whose grid is forced square (the concentric square-to-disk map needs m = k; the
// refined tensor grid is square too), so their face count is the nearest 2m²: within half
// the gap 4m + 2 between neighbours.
bool square_grid_only(const std::string& shape) {
  return shape == "hat" || shape == "taller_hat" || shape == "mushroom" || shape == "refined" ||
         shape == "paraboloid";
}

struct Vec {
  double x, y, z;
};
Vec sub(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec cross(Vec a, Vec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec nearest(const RawMesh& mesh, int v) {
  const auto& p = mesh.points[static_cast<size_t>(v)];
  return {p[0].nearest, p[1].nearest, p[2].nearest};
}

// What an independent look at the connectivity and exact geometry finds; every field is
// what a valid disk must have, so a test compares each to its required value.
struct DiskFacts {
  long vertices = 0, edges = 0, faces = 0;
  long non_triangles = 0;
  long zero_area_faces = 0;         // exactly collinear corners (mpq cross product = 0)
  long overused_edges = 0;          // undirected edges in three or more faces
  long same_direction_edges = 0;    // a directed edge used twice: inconsistent orientation
  long unreferenced_vertices = 0;
  long boundary_loops = 0;
  long components = 0;
  std::set<int> boundary_vertices;
  long euler() const { return vertices - edges + faces; }
};

int find_root(std::vector<int>& parent, int v) {
  while (parent[static_cast<size_t>(v)] != v) {
    parent[static_cast<size_t>(v)] = parent[static_cast<size_t>(parent[static_cast<size_t>(v)])];
    v = parent[static_cast<size_t>(v)];
  }
  return v;
}

std::uint64_t key(int from, int to) {
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32 | static_cast<std::uint32_t>(to);
}

DiskFacts examine(const RawMesh& mesh, bool exact_areas = true) {
  DiskFacts facts;
  const int n = static_cast<int>(mesh.points.size());
  facts.vertices = n;
  facts.faces = static_cast<long>(mesh.faces.size());
  std::unordered_map<std::uint64_t, int> directed;  // (from, to) → uses
  std::vector<char> referenced(static_cast<size_t>(n), 0);
  std::vector<int> parent(static_cast<size_t>(n));
  for (int v = 0; v < n; ++v) parent[static_cast<size_t>(v)] = v;
  for (const auto& f : mesh.faces) {
    if (f.size() != 3) {
      ++facts.non_triangles;
      continue;
    }
    for (int c = 0; c < 3; ++c) {
      referenced[static_cast<size_t>(f[c])] = 1;
      ++directed[key(f[c], f[(c + 1) % 3])];
      parent[static_cast<size_t>(find_root(parent, f[c]))] = find_root(parent, f[(c + 1) % 3]);
    }
    if (exact_areas) {
      const auto& a = mesh.points[static_cast<size_t>(f[0])];
      const auto& b = mesh.points[static_cast<size_t>(f[1])];
      const auto& c = mesh.points[static_cast<size_t>(f[2])];
      mpq_class u[3], w[3];
      for (int q = 0; q < 3; ++q) {
        u[q] = b[q].exact - a[q].exact;
        w[q] = c[q].exact - a[q].exact;
      }
      const bool zero = u[1] * w[2] == u[2] * w[1] && u[2] * w[0] == u[0] * w[2] &&
                        u[0] * w[1] == u[1] * w[0];
      if (zero) ++facts.zero_area_faces;
    }
  }
  // An undirected edge is one directed edge (boundary) or two opposite ones (interior);
  // more uses show up as a directed edge used twice, which also makes it overused.
  std::map<int, std::vector<int>> boundary_next;  // boundary halfedges: from → to
  for (const auto& [edge, uses] : directed) {
    const int from = static_cast<int>(edge >> 32), to = static_cast<int>(edge & 0xffffffffU);
    if (uses > 1) ++facts.same_direction_edges;
    const auto twin = directed.find(key(to, from));
    if (twin == directed.end()) {
      ++facts.edges;
      if (uses > 2) ++facts.overused_edges;
      boundary_next[from].push_back(to);
    } else if (from < to) {
      ++facts.edges;
      if (uses + twin->second > 2) ++facts.overused_edges;
    }
  }
  for (int v = 0; v < n; ++v) {
    if (!referenced[static_cast<size_t>(v)]) ++facts.unreferenced_vertices;
    if (find_root(parent, v) == v && referenced[static_cast<size_t>(v)]) ++facts.components;
  }
  // Boundary loops: follow the boundary halfedges; a vertex with two outgoing boundary
  // halfedges (pinched) makes the walk ambiguous, and counts as an extra loop.
  std::set<int> unvisited;
  for (const auto& [from, tos] : boundary_next) {
    unvisited.insert(from);
    facts.boundary_vertices.insert(from);
    if (tos.size() > 1) ++facts.boundary_loops;
  }
  while (!unvisited.empty()) {
    ++facts.boundary_loops;
    int v = *unvisited.begin();
    while (unvisited.erase(v)) v = boundary_next[v].front();
  }
  return facts;
}

void require_valid_disk(const RawMesh& mesh, bool exact_areas = true) {
  const DiskFacts facts = examine(mesh, exact_areas);
  CHECK(facts.non_triangles == 0);
  CHECK(facts.zero_area_faces == 0);
  CHECK(facts.overused_edges == 0);
  CHECK(facts.same_direction_edges == 0);
  CHECK(facts.unreferenced_vertices == 0);
  CHECK(facts.components == 1);
  CHECK(facts.boundary_loops == 1);
  CHECK(facts.euler() == 1);
  CHECK(mesh.point_line.size() == mesh.points.size());
  CHECK(mesh.face_line.size() == mesh.faces.size());
}

// A direction that points outside (curved shapes) or up (graphs over the plane) at point c:
// every face normal must have a positive component along it.
Vec outside(const std::string& shape, Vec c, double top) {
  if (shape == "hat" || shape == "taller_hat" || shape == "mushroom") return c;  // away from the centre
  if (shape == "cylinder" || shape == "cone") return {c.x, c.y, 0};  // away from the z axis
  if (shape == "fuselage") return {0, c.y, c.z};                     // away from the x axis
  if (shape == "hull") return {0, c.y, c.z - top};                   // down and out, into the water
  return {0, 0, 1};                                                  // graphs: up
}

// Faces whose normal does not point outside / up: zero for a correctly oriented mesh. (A
// triangle folded over in a flat mesh keeps the edge directions consistent; only this sees it.)
long inward_faces(const RawMesh& mesh, const std::string& shape) {
  double top = -1e300;
  for (const auto& p : mesh.points) top = std::max(top, p[2].nearest);
  long inward = 0;
  for (const auto& f : mesh.faces) {
    const Vec a = nearest(mesh, f[0]), b = nearest(mesh, f[1]), c = nearest(mesh, f[2]);
    const Vec centroid{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
    if (!(dot(cross(sub(b, a), sub(c, a)), outside(shape, centroid, top)) > 0)) ++inward;
  }
  return inward;
}

std::vector<std::array<mpq_class, 3>> exact_points(const RawMesh& mesh) {
  std::vector<std::array<mpq_class, 3>> out;
  for (const auto& p : mesh.points) out.push_back({p[0].exact, p[1].exact, p[2].exact});
  return out;
}

bool same_mesh(const RawMesh& a, const RawMesh& b) {
  if (a.faces != b.faces || a.points.size() != b.points.size()) return false;
  for (size_t v = 0; v < a.points.size(); ++v)
    for (int q = 0; q < 3; ++q)
      if (a.points[v][q].exact != b.points[v][q].exact || a.points[v][q].nearest != b.points[v][q].nearest)
        return false;
  return true;
}

mpq_class exact_of(double d) { return mpq_class(d); }

mpq_class ratio(long p, long q) {
  mpq_class r(p, q);
  r.canonicalize();  // gmpxx leaves (p, q) as given, and == compares canonical forms
  return r;
}

}  // namespace

TEST_CASE("the catalogue lists every shape, its description and its parameters", "[generators]") {
  const auto& catalogue = shape_catalogue();
  std::vector<std::string> names;
  for (const ShapeInfo& s : catalogue) {
    names.push_back(s.name);
    CHECK(!s.description.empty());
    for (const ShapeParameter& q : s.parameters) CHECK(!q.meaning.empty());
  }
  REQUIRE(names == kShapes);

  // Naming every parameter at its default changes nothing: the defaults are what is listed.
  for (const ShapeInfo& s : catalogue) {
    INFO("shape " << s.name);
    std::map<std::string, double> defaults;
    for (const ShapeParameter& q : s.parameters) defaults[q.name] = q.default_value;
    CHECK(same_mesh(generate(s.name, 300, 7, defaults), generate(s.name, 300, 7)));
  }
  auto parameters_of = [&](const std::string& shape) {
    std::vector<std::string> out;
    for (const ShapeInfo& s : catalogue)
      if (s.name == shape)
        for (const ShapeParameter& q : s.parameters) out.push_back(q.name);
    return out;
  };
  CHECK(parameters_of("grid") == std::vector<std::string>{"width", "height"});
  CHECK(parameters_of("roof") == std::vector<std::string>{"width", "length", "undulation", "bays_x", "bays_y"});
  CHECK(parameters_of("cone") == std::vector<std::string>{"half_angle", "r0", "r1", "angle"});
}

TEST_CASE("face counts are within the stated tolerance of the target", "[generators]") {
  // Free aspect: within 1 % from a thousand faces up (the dimensions range over ±10 % of
  // their ideal, so some m×k lands close). Square-only shapes: the nearest 2m², so within
  // 2m + 1 ≤ √(2N) + 1. Eight faces are always exactly a 2×2 grid.
  for (const std::string& shape : kShapes) {
    for (long target : {8L, 1000L, 20000L}) {
      INFO("shape " << shape << ", target " << target);
      const RawMesh mesh = generate(shape, target);
      const double faces = static_cast<double>(mesh.faces.size());
      if (shape == "lshape") {
        // 6n² faces: within half the gap 12n + 6 between neighbours, n ≈ √(N/6).
        CHECK(std::fabs(faces - static_cast<double>(target)) <= 6 * std::sqrt(static_cast<double>(target) / 6) + 3);
        const long n = std::lround(std::sqrt(faces / 6));
        CHECK(static_cast<long>(mesh.faces.size()) == 6 * n * n);
      } else if (target == 8 && shape == "refined") {
        CHECK(mesh.faces.size() == 18);  // three cells a side: a coarse, a fine and a coarse one
      } else if (target == 8) {
        CHECK(mesh.faces.size() == 8);
        CHECK(mesh.points.size() == 9);
      } else if (square_grid_only(shape)) {
        CHECK(std::fabs(faces - static_cast<double>(target)) <= std::sqrt(2.0 * static_cast<double>(target)) + 1);
      } else {
        CHECK(std::fabs(faces - static_cast<double>(target)) <= 0.01 * static_cast<double>(target));
      }
    }
  }
}

TEST_CASE("every shape at several sizes is a valid, consistently oriented disk", "[generators]") {
  for (const std::string& shape : kShapes) {
    for (long target : {8L, 50L, 333L, 2000L, 20000L}) {
      INFO("shape " << shape << ", target " << target);
      const RawMesh mesh = generate(shape, target, 3);
      CHECK(mesh.file == "generated:" + shape);
      require_valid_disk(mesh);
    }
  }
}

TEST_CASE("faces are counter-clockwise seen from outside or from above", "[generators]") {
  for (const std::string& shape : kShapes) {
    for (long target : {8L, 1000L, 20000L}) {
      INFO("shape " << shape << ", target " << target);
      CHECK(inward_faces(generate(shape, target, 5), shape) == 0);
    }
  }
}

TEST_CASE("build_disk_topology accepts every shape", "[generators]") {
  for (const std::string& shape : kShapes) {
    for (long target : {8L, 1000L, 20000L}) {
      INFO("shape " << shape << ", target " << target);
      const RawMesh mesh = generate(shape, target, 11);
      Topology topology;
      CHECK_NOTHROW(topology = build_disk_topology(mesh));
      CHECK(topology.num_faces() == static_cast<int>(mesh.faces.size()));
      CHECK(topology.num_vertices() == static_cast<int>(mesh.points.size()));
      CHECK(topology.boundary_loop.size() == examine(mesh, false).boundary_vertices.size());
    }
  }
}

TEST_CASE("a 10x10 unit grid has coordinates exactly k/10", "[generators]") {
  const RawMesh mesh = generate("grid", 200);
  REQUIRE(mesh.points.size() == 121);
  REQUIRE(mesh.faces.size() == 200);
  std::set<std::pair<int, int>> seen;
  for (const auto& p : mesh.points) {
    // Each coordinate is some k/10 exactly (the rational, not the double 0.1), and its
    // double is the correctly rounded one.
    const mpq_class x10 = p[0].exact * 10, y10 = p[1].exact * 10;
    REQUIRE(x10.get_den() == 1);
    REQUIRE(y10.get_den() == 1);
    CHECK(p[2].exact == 0);
    const int i = static_cast<int>(x10.get_num().get_si()), j = static_cast<int>(y10.get_num().get_si());
    CHECK(p[0].exact == ratio(i, 10));
    CHECK(p[1].exact == ratio(j, 10));
    CHECK(p[0].nearest == i / 10.0);
    CHECK(p[1].nearest == j / 10.0);
    seen.insert({i, j});
  }
  CHECK(seen.size() == 121);
  CHECK(*seen.begin() == std::pair<int, int>{0, 0});
  CHECK(*seen.rbegin() == std::pair<int, int>{10, 10});

  // Width 0.3 means 3/10 (not the double nearest it): spacing 3/100 exactly.
  const RawMesh narrow = generate("grid", 200, 1, {{"width", 0.3}, {"height", 0.3}});
  std::set<mpq_class> xs;
  for (const auto& p : narrow.points) xs.insert(p[0].exact);
  std::set<mpq_class> expected;
  for (int i = 0; i <= 10; ++i) expected.insert(ratio(3 * i, 100));
  CHECK(xs == expected);
}

TEST_CASE("grid coordinates that are not decimals are rounded to 17 digits", "[generators]") {
  // 18 faces: a 3×3 grid; 1/3 and 2/3 have no decimal, so they are 17-digit decimals.
  const RawMesh mesh = generate("grid", 18);
  std::set<mpq_class> xs;
  for (const auto& p : mesh.points) xs.insert(p[0].exact);
  const mpz_class scale("100000000000000000");  // 10^17
  const std::set<mpq_class> expected = {0, mpq_class(mpz_class("33333333333333333"), scale),
                                        mpq_class(mpz_class("66666666666666667"), scale), 1};
  CHECK(xs == expected);
  // The double kept is the correctly rounded value of the decimal (strtod), e.g. 1/3's.
  for (const auto& p : mesh.points)
    if (p[0].exact > 0 && p[0].exact < mpq_class(1, 2)) CHECK(p[0].nearest == 1.0 / 3.0);
}

TEST_CASE("written OFF text holds exactly the generated coordinates", "[generators]") {
  for (std::string shape : {"grid", "jittered_grid", "hat", "roof"}) {
    INFO("shape " << shape);
    const RawMesh mesh = generate(shape, 400, 2);
    std::stringstream text;
    write_off(mesh, text);
    const RawMesh back = read_off(text, "round-trip.off");
    CHECK(back.faces == mesh.faces);
    CHECK(exact_points(back) == exact_points(mesh));
  }
}

TEST_CASE("the jittered grid is deterministic, seeded and bounded", "[generators]") {
  const long target = 2000;
  const double jitter = 0.25;
  const RawMesh grid = generate("grid", target);
  const RawMesh a = generate("jittered_grid", target, 42);
  const RawMesh b = generate("jittered_grid", target, 42);
  const RawMesh c = generate("jittered_grid", target, 43);
  CHECK(same_mesh(a, b));
  CHECK(a.faces == grid.faces);
  REQUIRE(a.points.size() == grid.points.size());
  REQUIRE(c.points.size() == grid.points.size());

  // Spacing from the grid's own coordinates (vertex 1 is the grid's (1, 0)).
  const mpq_class hx = grid.points[1][0].exact;
  mpq_class hy;
  for (const auto& p : grid.points)
    if (p[0].exact == 0 && p[1].exact > 0) {
      hy = p[1].exact;
      break;
    }
  const std::set<int> boundary = examine(grid, false).boundary_vertices;
  long moved = 0, differs_between_seeds = 0, interior = 0;
  // The offset is jitter·spacing·(2ρ − 1) in double, then rounded to 17 digits: allow
  // 1e-12 of the spacing for that rounding.
  const mpq_class bound_x = mpq_class(exact_of(jitter)) * hx * mpq_class(1000000000001, 1000000000000);
  const mpq_class bound_y = mpq_class(exact_of(jitter)) * hy * mpq_class(1000000000001, 1000000000000);
  for (size_t v = 0; v < grid.points.size(); ++v) {
    INFO("vertex " << v);
    CHECK(a.points[v][2].exact == 0);
    if (boundary.count(static_cast<int>(v))) {
      // On the rectangle, and in fact where the grid has it.
      CHECK(a.points[v][0].exact == grid.points[v][0].exact);
      CHECK(a.points[v][1].exact == grid.points[v][1].exact);
      continue;
    }
    ++interior;
    const mpq_class dx = a.points[v][0].exact - grid.points[v][0].exact;
    const mpq_class dy = a.points[v][1].exact - grid.points[v][1].exact;
    CHECK(abs(dx) <= bound_x);
    CHECK(abs(dy) <= bound_y);
    if (dx != 0 || dy != 0) ++moved;
    if (a.points[v][0].exact != c.points[v][0].exact || a.points[v][1].exact != c.points[v][1].exact)
      ++differs_between_seeds;
  }
  // Offsets are only ever halved toward zero to keep triangles valid, so nearly every
  // interior vertex moves, and another seed moves it elsewhere.
  CHECK(moved >= interior * 99 / 100);
  CHECK(differs_between_seeds >= interior * 99 / 100);
  require_valid_disk(a);
  require_valid_disk(c);

  // jitter 0 is the grid itself.
  CHECK(same_mesh(generate("jittered_grid", target, 42, {{"jitter", 0}}), grid));
  // Close to the limit (0.49) the mesh stays valid for many seeds.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    INFO("seed " << seed);
    const RawMesh mesh = generate("jittered_grid", 500, seed, {{"jitter", 0.49}});
    require_valid_disk(mesh);
    CHECK(inward_faces(mesh, "jittered_grid") == 0);
  }
}

TEST_CASE("every shape is deterministic for a given seed", "[generators]") {
  for (const std::string& shape : kShapes) {
    INFO("shape " << shape);
    CHECK(same_mesh(generate(shape, 1500, 9), generate(shape, 1500, 9)));
  }
}

TEST_CASE("hat vertices are on the sphere and its boundary is the equator", "[generators]") {
  // 17-digit rounding moves each coordinate by at most 5e-17 relative and the formulas add a
  // few ulps (1.1e-16 each): |p|² = R² to 2e-15 relative, i.e. |p| = R to 1e-15.
  for (double radius : {1.0, 2.5}) {
    for (long target : {8L, 1000L, 20000L}) {
      INFO("radius " << radius << ", target " << target);
      const RawMesh mesh = generate("hat", target, 1, {{"radius", radius}});
      const mpq_class r2 = exact_of(radius) * exact_of(radius);
      const mpq_class tolerance = r2 * mpq_class(2, mpz_class("1000000000000000"));
      const std::set<int> boundary = examine(mesh, false).boundary_vertices;
      long bad_radius = 0, boundary_off_equator = 0, interior_not_above = 0, poles = 0;
      for (size_t v = 0; v < mesh.points.size(); ++v) {
        const auto& p = mesh.points[v];
        const mpq_class d2 = p[0].exact * p[0].exact + p[1].exact * p[1].exact + p[2].exact * p[2].exact;
        if (abs(d2 - r2) > tolerance) ++bad_radius;
        if (boundary.count(static_cast<int>(v))) {
          if (p[2].exact != 0) ++boundary_off_equator;
        } else if (!(p[2].exact > 0)) {
          ++interior_not_above;
        }
        if (p[0].exact == 0 && p[1].exact == 0 && p[2].exact == exact_of(radius)) ++poles;
      }
      CHECK(bad_radius == 0);
      CHECK(boundary_off_equator == 0);
      CHECK(interior_not_above == 0);
      // m = k even for these targets (2, 22, 100): the pole is a vertex.
      CHECK(poles == 1);
      // The rim: 4m boundary vertices, all of them at z = 0.
      const long m = std::lround(std::sqrt(static_cast<double>(mesh.faces.size()) / 2));
      CHECK(static_cast<long>(boundary.size()) == 4 * m);
    }
  }
}

TEST_CASE("taller hat vertices are on the ellipsoid", "[generators]") {
  const double ratio = 2;
  const RawMesh mesh = generate("taller_hat", 5000);
  long bad = 0;
  double top = 0;
  for (const auto& p : mesh.points) {
    const double x = p[0].nearest, y = p[1].nearest, z = p[2].nearest / ratio;
    if (std::fabs(x * x + y * y + z * z - 1) > 2e-15) ++bad;
    CHECK(p[2].exact >= 0);
    top = std::max(top, p[2].nearest);
  }
  CHECK(bad == 0);
  CHECK(top == ratio);
}

TEST_CASE("cylinder vertices are at the radius from the axis", "[generators]") {
  // Exactly R would need irrational coordinates; each coordinate is cos/sin in double
  // (≤ 1 ulp) rounded to 17 digits, so x² + y² = R² to 2e-15 relative (distance to 1e-15).
  for (double radius : {1.0, 0.7}) {
    const RawMesh mesh = generate("cylinder", 3000, 1, {{"radius", radius}, {"height", 2}});
    const mpq_class r2 = exact_of(radius) * exact_of(radius);
    const mpq_class tolerance = r2 * mpq_class(2, mpz_class("1000000000000000"));
    long bad = 0;
    std::set<mpq_class> heights;
    for (const auto& p : mesh.points) {
      if (abs(p[0].exact * p[0].exact + p[1].exact * p[1].exact - r2) > tolerance) ++bad;
      CHECK(p[0].nearest >= -1e-15);  // angle 0..π/2: the first quadrant
      CHECK(p[1].exact >= 0);
      heights.insert(p[2].exact);
    }
    CHECK(bad == 0);
    CHECK(*heights.begin() == 0);
    CHECK(*heights.rbegin() == 2);
  }
}

TEST_CASE("cone vertices are on the cone within the slant range", "[generators]") {
  const double alpha = 0.5, r0 = 0.5, r1 = 1.5;
  const RawMesh mesh = generate("cone", 3000);
  long off_cone = 0, out_of_range = 0;
  for (const auto& p : mesh.points) {
    const double x = p[0].nearest, y = p[1].nearest, z = p[2].nearest;
    const double slant = std::sqrt(x * x + y * y + z * z);
    // Angle from the axis: atan2(ρ, z) = α to a few ulps of the computed trig (1e-15 rad).
    if (std::fabs(std::atan2(std::hypot(x, y), z) - alpha) > 1e-15) ++off_cone;
    if (slant < r0 * (1 - 1e-15) || slant > r1 * (1 + 1e-15)) ++out_of_range;
  }
  CHECK(off_cone == 0);
  CHECK(out_of_range == 0);
}

TEST_CASE("saddle and roof heights follow their formulas", "[generators]") {
  const RawMesh saddle = generate("saddle", 2000, 1, {{"curvature", 0.3}});
  for (const auto& p : saddle.points) {
    const double x = p[0].nearest, y = p[1].nearest;
    CHECK(std::fabs(p[2].nearest - 0.3 * (x * x - y * y)) <= 1e-15);
    CHECK(abs(p[0].exact) <= 1);
  }

  // Undulation 0: exactly flat, plan coordinates exact multiples of the spacing.
  const RawMesh flat = generate("roof", 20000, 1, {{"undulation", 0}});
  for (const auto& p : flat.points) CHECK(p[2].exact == 0);
  // Domes: never above the undulation, reaching it near the bay centres, zero on the
  // boundary (the bays' outer lines).
  const RawMesh roof = generate("roof", 20000);
  const std::set<int> boundary = examine(roof, false).boundary_vertices;
  double top = 0;
  for (size_t v = 0; v < roof.points.size(); ++v) {
    const auto& p = roof.points[v];
    CHECK(p[2].nearest >= 0);
    CHECK(p[2].nearest <= 0.15);
    if (boundary.count(static_cast<int>(v))) CHECK(p[2].exact == 0);
    top = std::max(top, p[2].nearest);
  }
  CHECK(top >= 0.14);
  // Bay lines inside the roof are exactly flat where the grid has vertices on them: a 12×12
  // grid over 4×4 (288 faces) has vertices on x = 4/3, 8/3 (3 bays; columns 4 and 8, whose
  // coordinates are 17-digit roundings) and y = 1, 2, 3 (4 bays).
  const RawMesh square = generate("roof", 288, 1, {{"length", 4}});
  long on_bay_lines = 0;
  for (const auto& p : square.points) {
    const bool on_x_line = p[0].nearest == square.points[4][0].nearest || p[0].nearest == square.points[8][0].nearest;
    const bool on_y_line = p[1].exact == 1 || p[1].exact == 2 || p[1].exact == 3;
    if (on_x_line || on_y_line) {
      ++on_bay_lines;
      CHECK(p[2].exact == 0);
    }
  }
  CHECK(on_bay_lines == 2 * 13 + 3 * 13 - 6);
}

TEST_CASE("hull, fuselage and hood stay in their boxes; symmetric shapes are mirror-symmetric", "[generators]") {
  auto mirror_symmetric = [](const RawMesh& mesh, int axis) {
    std::set<std::array<mpq_class, 3>> points;
    for (const auto& p : mesh.points) points.insert({p[0].exact, p[1].exact, p[2].exact});
    for (auto p : points) {
      p[static_cast<size_t>(axis)] = -p[static_cast<size_t>(axis)];
      if (!points.count(p)) return false;
    }
    return true;
  };

  const RawMesh hull = generate("hull", 5000);
  CHECK(mirror_symmetric(hull, 1));
  double bow_half_breadth = 0;
  for (const auto& p : hull.points) {
    CHECK(p[0].exact >= 0);
    CHECK(p[0].exact <= 4);
    CHECK(std::fabs(p[1].nearest) <= 0.5);
    CHECK(p[2].nearest >= -0.6);
    if (p[0].exact == 4) bow_half_breadth = std::max(bow_half_breadth, std::fabs(p[1].nearest));
  }
  // A pointed-ish bow, but not a point: 5 % of the half-beam.
  CHECK(bow_half_breadth == Approx(0.025).epsilon(1e-12));

  const RawMesh fuselage = generate("fuselage", 5000);
  for (const auto& p : fuselage.points) {
    const double r = std::hypot(p[1].nearest, p[2].nearest);
    CHECK(p[2].nearest >= 0);  // the upper half
    CHECK(r <= 0.5 * (1 + 1e-15));
    CHECK(r >= 0.05 * (1 - 1e-15));  // the nose never closes
    if (p[0].nearest <= 3) CHECK(r == Approx(0.5).epsilon(1e-15));
  }
  CHECK(mirror_symmetric(fuselage, 1));

  const RawMesh hood = generate("hood", 5000);
  for (const auto& p : hood.points) {
    CHECK(std::fabs(p[0].nearest) <= 0.8);
    CHECK(std::fabs(p[1].nearest) <= 0.6);
    CHECK(p[2].nearest <= 0);
  }
  CHECK(mirror_symmetric(hood, 0));
  CHECK(mirror_symmetric(hood, 1));
  CHECK(mirror_symmetric(generate("saddle", 5000), 0));
  CHECK(mirror_symmetric(generate("saddle", 5000), 1));

  // The hats are symmetric in both axes, and the rim passes exactly through (±R, 0, 0) and
  // (0, ±R, 0) (angles are carried from the first octant by the square's symmetries).
  for (std::string shape : {"hat", "taller_hat"}) {
    INFO("shape " << shape);
    const RawMesh hat = generate(shape, 2000, 1, {{"radius", 1.5}});
    CHECK(mirror_symmetric(hat, 0));
    CHECK(mirror_symmetric(hat, 1));
    std::set<std::array<mpq_class, 3>> points;
    for (const auto& p : hat.points) points.insert({p[0].exact, p[1].exact, p[2].exact});
    const mpq_class r = exact_of(1.5);
    CHECK(points.count({r, 0, 0}) == 1);
    CHECK(points.count({-r, 0, 0}) == 1);
    CHECK(points.count({0, r, 0}) == 1);
    CHECK(points.count({0, -r, 0}) == 1);
  }
}

TEST_CASE("a million faces", "[generators]") {
  for (std::string shape : {"grid", "hat", "roof"}) {
    INFO("shape " << shape);
    const RawMesh mesh = generate(shape, 1000000);
    CHECK(std::fabs(static_cast<double>(mesh.faces.size()) - 1e6) <= 1e-3 * 1e6);
    const DiskFacts facts = examine(mesh, false);
    CHECK(facts.euler() == 1);
    CHECK(facts.boundary_loops == 1);
    CHECK(facts.same_direction_edges == 0);
  }
}

TEST_CASE("bad shape names, parameters and values are refused with the choices", "[generators]") {
  CHECK_THROWS_AS(generate("sphere", 100), InputError);
  CHECK_THROWS_WITH(generate("sphere", 100), Contains("sphere") && Contains("grid") && Contains("roof") &&
                                                 Contains("taller_hat"));
  CHECK_THROWS_WITH(generate("grid", 100, 1, {{"widht", 2}}),
                    Contains("widht") && Contains("width") && Contains("height"));
  CHECK_THROWS_WITH(generate("grid", 7), Contains("7") && Contains("8"));
  CHECK_THROWS_AS(generate("grid", -5), InputError);
  CHECK_THROWS_AS(generate("grid", 1000000000L), InputError);
  CHECK_THROWS_WITH(generate("hat", 100, 1, {{"radius", 0}}), Contains("radius") && Contains("> 0"));
  CHECK_THROWS_AS(generate("hat", 100, 1, {{"radius", -1}}), InputError);
  CHECK_THROWS_WITH(generate("jittered_grid", 100, 1, {{"jitter", 0.5}}), Contains("jitter") && Contains("0.5"));
  CHECK_THROWS_AS(generate("jittered_grid", 100, 1, {{"jitter", -0.1}}), InputError);
  CHECK_THROWS_WITH(generate("cone", 100, 1, {{"r1", 0.5}}), Contains("r1") && Contains("r0"));
  CHECK_THROWS_AS(generate("cone", 100, 1, {{"half_angle", std::numbers::pi / 2}}), InputError);
  CHECK_THROWS_AS(generate("cylinder", 100, 1, {{"angle", 2 * std::numbers::pi}}), InputError);
  CHECK_THROWS_AS(generate("cylinder", 100, 1, {{"height", std::nan("")}}), InputError);
  CHECK_THROWS_AS(generate("saddle", 100, 1, {{"curvature", HUGE_VAL}}), InputError);
  CHECK_THROWS_WITH(generate("roof", 100, 1, {{"bays_x", 2.5}}), Contains("bays_x") && Contains("integer"));
  CHECK_THROWS_AS(generate("roof", 100, 1, {{"bays_y", 0}}), InputError);
  CHECK_THROWS_AS(generate("fuselage", 100, 1, {{"nose", 1.5}}), InputError);
  CHECK_THROWS_AS(generate("hood", 100, 1, {{"crown", -0.1}}), InputError);
  // A parameter of another shape is unknown here.
  CHECK_THROWS_WITH(generate("hat", 100, 1, {{"jitter", 0.1}}), Contains("jitter") && Contains("radius"));
  // Valid edge values are accepted.
  CHECK_NOTHROW(generate("fuselage", 100, 1, {{"nose", 0}}));
  CHECK_NOTHROW(generate("fuselage", 100, 1, {{"nose", 1}}));
  CHECK_NOTHROW(generate("roof", 100, 1, {{"bays_x", 1}}));
}

// ------------------------------------------------------------------------------------------
// The corpus of hard shapes (README, "Robustness")

namespace {

// The interior angle of the mesh at each boundary vertex: the sum of its faces' corner angles.
std::map<int, double> boundary_angles(const RawMesh& mesh) {
  const std::set<int> boundary = examine(mesh, false).boundary_vertices;
  std::map<int, double> angle;
  for (const auto& f : mesh.faces) {
    for (size_t i = 0; i < 3; ++i) {
      const int v = f[i];
      if (!boundary.count(v)) continue;
      const Vec a = sub(nearest(mesh, f[(i + 1) % 3]), nearest(mesh, v));
      const Vec b = sub(nearest(mesh, f[(i + 2) % 3]), nearest(mesh, v));
      angle[v] += std::acos(dot(a, b) / std::sqrt(dot(a, a) * dot(b, b)));
    }
  }
  return angle;
}

double face_area(const RawMesh& mesh, const std::vector<int>& f) {
  const Vec n = cross(sub(nearest(mesh, f[1]), nearest(mesh, f[0])), sub(nearest(mesh, f[2]), nearest(mesh, f[0])));
  return std::sqrt(dot(n, n)) / 2;
}

}  // namespace

TEST_CASE("the paraboloid's vertices are on z = 1.5 (x^2 + y^2) over [-1, 1]^2", "[generators][corpus]") {
  const RawMesh mesh = generate("paraboloid", 2048);
  CHECK(mesh.faces.size() == 2048);
  CHECK(mesh.points.size() == 33 * 33);
  long off = 0;
  for (const auto& p : mesh.points) {
    // x and y are exact grid values (k/16); z is their formula in double rounded to 17 digits.
    const mpq_class z = mpq_class(3, 2) * (p[0].exact * p[0].exact + p[1].exact * p[1].exact);
    if (abs(p[2].exact - z) > mpq_class(1, mpz_class("100000000000000"))) ++off;
    CHECK(abs(p[0].exact) <= 1);
    CHECK(abs(p[1].exact) <= 1);
  }
  CHECK(off == 0);
}

TEST_CASE("the mushroom's rim turns down below its widest circle", "[generators][corpus]") {
  const RawMesh mesh = generate("mushroom", 2000);
  const std::set<int> boundary = examine(mesh, false).boundary_vertices;
  double widest = 0, rim_radius = 0, lowest_rim = 1e300, top = -1e300;
  for (size_t v = 0; v < mesh.points.size(); ++v) {
    const Vec p = nearest(mesh, static_cast<int>(v));
    const double r = std::hypot(p.x, p.y);
    widest = std::max(widest, r);
    top = std::max(top, p.z);
    if (boundary.count(static_cast<int>(v))) {
      rim_radius = std::max(rim_radius, r);
      lowest_rim = std::min(lowest_rim, p.z);
    }
    // On the ellipsoid (x² + y²) + (z / 0.6)² = 1, to rounding.
    CHECK(std::fabs(r * r + (p.z / 0.6) * (p.z / 0.6) - 1) < 1e-14);
  }
  CHECK(top == Approx(0.6));
  CHECK(widest == Approx(1).epsilon(5e-3));  // rings 0.14 rad apart: one within 0.07 rad of the equator
  CHECK(rim_radius < 0.9 * widest);          // the rim has turned in ...
  CHECK(lowest_rim < -0.3);                  // ... and down, below the widest circle at z = 0
}

TEST_CASE("the terrain has peaks and pits placed by the seed", "[generators][corpus]") {
  const RawMesh a = generate("terrain", 2000, 1), b = generate("terrain", 2000, 2);
  double high = -1e300, low = 1e300;
  for (const auto& p : a.points) {
    high = std::max(high, p[2].nearest);
    low = std::min(low, p[2].nearest);
  }
  // Three peaks and two pits of 0.25 each: the extremes come near ± 0.25 (bumps may overlap).
  CHECK(high > 0.15);
  CHECK(low < -0.15);
  // Another seed moves them: same grid (x, y), other heights.
  long moved = 0;
  REQUIRE(a.points.size() == b.points.size());
  for (size_t v = 0; v < a.points.size(); ++v) {
    CHECK(a.points[v][0].exact == b.points[v][0].exact);
    if (a.points[v][2].exact != b.points[v][2].exact) ++moved;
  }
  CHECK(moved > static_cast<long>(a.points.size()) / 2);
}

TEST_CASE("the L shape has one reflex boundary corner, at the origin", "[generators][corpus]") {
  for (long target : {8L, 600L, 2400L}) {
    INFO("target " << target);
    const RawMesh mesh = generate("lshape", target);
    require_valid_disk(mesh);
    long reflex = 0;
    for (const auto& [v, angle] : boundary_angles(mesh)) {
      if (angle > std::numbers::pi * 1.25) {
        ++reflex;
        CHECK(mesh.points[static_cast<size_t>(v)][0].exact == 0);
        CHECK(mesh.points[static_cast<size_t>(v)][1].exact == 0);
        CHECK(angle == Approx(1.5 * std::numbers::pi).epsilon(0.02));  // gently curved: nearly 3π/2
      }
    }
    CHECK(reflex == 1);
    // No vertex in the removed quadrant.
    for (const auto& p : mesh.points) CHECK(!(p[0].exact > 0 && p[1].exact > 0));
  }
}

TEST_CASE("the scan is irregular, noisy and seeded", "[generators][corpus]") {
  const RawMesh scan = generate("scan", 2000, 4);
  const RawMesh plain = generate("scan", 2000, 4, {{"jitter", 0}, {"flips", 0}, {"noise", 0}});
  require_valid_disk(scan);
  CHECK(inward_faces(scan, "scan") == 0);
  // Edge flips change the connectivity: vertex degrees are no longer the grid's.
  auto degrees = [](const RawMesh& m) {
    std::map<int, int> count;
    for (const auto& f : m.faces)
      for (int v : f) ++count[v];
    std::map<int, long> histogram;
    for (const auto& [v, n] : count) ++histogram[n];
    return histogram;
  };
  CHECK(degrees(scan) != degrees(plain));
  CHECK(scan.faces != plain.faces);
  // Noise: heights off the smooth formula by up to 0.1 spacing, and not all on it.
  long off = 0;
  for (const auto& p : scan.points) {
    const double x = p[0].nearest, y = p[1].nearest;
    const double smooth = 0.4 * std::exp(-2 * (x * x + y * y)) + 0.08 * std::sin(3 * x) * std::cos(2 * y);
    const double spacing = 2.0 / 32;  // 2000 faces: a 32 × 31 or 31 × 32 grid, spacing ≤ 2/31
    CHECK(std::fabs(p[2].nearest - smooth) <= 0.1 * 2.0 / 31 + 1e-15);
    if (std::fabs(p[2].nearest - smooth) > 0.01 * spacing) ++off;
  }
  CHECK(off > static_cast<long>(scan.points.size()) / 2);
  CHECK(!same_mesh(scan, generate("scan", 2000, 5)));
}

TEST_CASE("the refined mesh has small triangles beside large ones", "[generators][corpus]") {
  const RawMesh mesh = generate("refined", 2000);
  double smallest = 1e300, largest = 0;
  for (const auto& f : mesh.faces) {
    smallest = std::min(smallest, face_area(mesh, f));
    largest = std::max(largest, face_area(mesh, f));
  }
  // Refinement 4: fine cells 16 times smaller than coarse ones (the bump stretches both).
  CHECK(largest / smallest > 10);
  // And they are neighbours: some edge is shared by faces whose areas differ by 3 or more.
  std::map<std::pair<int, int>, std::vector<double>> edge_areas;
  for (const auto& f : mesh.faces)
    for (size_t i = 0; i < 3; ++i)
      edge_areas[std::minmax(f[i], f[(i + 1) % 3])].push_back(face_area(mesh, f));
  double jump = 0;
  for (const auto& [e, areas] : edge_areas)
    if (areas.size() == 2) jump = std::max(jump, std::max(areas[0], areas[1]) / std::min(areas[0], areas[1]));
  CHECK(jump >= 3);
}
