// Tests of a self-crossing source geodesic's report and of the direction search
// (src/walk/walk.cpp, src/walk/direction_search.cpp): the crossing point named lies on both
// passes; the directions suggested really give an S that does not cross itself, and none
// nearer does; `--direction auto`'s pick is at least as long as every other good direction.
#include "mesh/generators.h"
#include "mesh_builders.h"
#include "walk/direction_search.h"
#include "walk/walk.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

using namespace straightstrip;
using namespace straightstrip::test;

namespace {

using D3 = std::array<double, 3>;

double distance_to_segment(const D3& p, const D3& a, const D3& b) {
  D3 ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ap{p[0] - a[0], p[1] - a[1], p[2] - a[2]};
  const double ab2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  double t = ab2 > 0 ? (ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / ab2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const D3 d{ap[0] - t * ab[0], ap[1] - t * ab[1], ap[2] - t * ab[2]};
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

// A terrain whose highest peak makes S, from the bounding-box centre along y, wind round
// it and cross itself (found by trying: 400 faces, peaks of 0.8).
RawMesh peaked_terrain() { return generate("terrain", 400, 1, {{"amplitude", 0.8}}); }

std::array<InputNumber, 3> box_centre(const RawMesh& raw) {
  std::array<InputNumber, 3> out;
  for (int k = 0; k < 3; ++k) {
    mpq_class lo = raw.points[0][k].exact, hi = lo;
    for (const auto& p : raw.points) {
      if (p[k].exact < lo) lo = p[k].exact;
      if (p[k].exact > hi) hi = p[k].exact;
    }
    out[k] = rational((lo + hi) / 2);
  }
  return out;
}

std::array<InputNumber, 3> as_input(const D3& d) {
  return {InputNumber::from_double(d[0]), InputNumber::from_double(d[1]), InputNumber::from_double(d[2])};
}

bool crosses(const Mesh<DoubleKernel>& mesh, const std::array<InputNumber, 3>& p, const D3& d) {
  DegeneracyLog log;
  try {
    trace_source_geodesic(mesh, p, as_input(d), log);
    return false;
  } catch (const WalkError&) {
    return true;
  }
}

}  // namespace

TEMPLATE_TEST_CASE("a self-crossing S names the point where its two passes cross", "[walk][direction]", DoubleKernel,
                   ExactKernel) {
  using K = TestType;
  const RawMesh raw = peaked_terrain();
  const auto mesh = make_mesh<K>(raw);
  const auto p = box_centre(raw);
  DegeneracyLog log;
  try {
    trace_source_geodesic(mesh, p, triple(0, 1, 0), log);
    FAIL("S did not cross itself");
  } catch (const SelfCrossing& e) {
    REQUIRE(e.face >= 0);
    // On both passes' segments ...
    CHECK(distance_to_segment(e.crossing, e.first_pass[0], e.first_pass[1]) < 1e-12);
    CHECK(distance_to_segment(e.crossing, e.second_pass[0], e.second_pass[1]) < 1e-12);
    // ... which are two pieces of the curve walked: the first a segment of it, the second
    // leaving its last point (the walk stopped there), and they are not neighbours.
    REQUIRE(e.walked.size() >= 3);
    long on_walked = -1;
    for (size_t i = 1; i < e.walked.size(); ++i)
      if (distance_to_segment(e.crossing, e.walked[i - 1], e.walked[i]) < 1e-12) on_walked = static_cast<long>(i);
    CHECK(on_walked > 0);
    CHECK((e.second_pass[0] == e.walked.front() || e.second_pass[0] == e.walked.back()));
    CHECK(e.first_pass[1] != e.second_pass[0]);
    // Inside the face it names: on its plane, barycentric coordinates in [0, 1].
    const auto& t = mesh.face(e.face);
    const D3 a = mesh.point(t[0]).to_double(), b = mesh.point(t[1]).to_double(), c = mesh.point(t[2]).to_double();
    const D3 n = mesh.normal(e.face).to_double();
    const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const D3& x = e.crossing;
    const double height = ((x[0] - a[0]) * n[0] + (x[1] - a[1]) * n[1] + (x[2] - a[2]) * n[2]) / std::sqrt(nn);
    CHECK(std::fabs(height) < 1e-12);
    auto twice_area = [&](const D3& u, const D3& v, const D3& w) {  // signed, along n
      const D3 uv{v[0] - u[0], v[1] - u[1], v[2] - u[2]}, uw{w[0] - u[0], w[1] - u[1], w[2] - u[2]};
      return ((uv[1] * uw[2] - uv[2] * uw[1]) * n[0] + (uv[2] * uw[0] - uv[0] * uw[2]) * n[1] +
              (uv[0] * uw[1] - uv[1] * uw[0]) * n[2]) / nn;
    };
    for (double bary : {twice_area(x, b, c), twice_area(a, x, c), twice_area(a, b, x)}) CHECK(bary > -1e-12);
    // The message names the point itself (6 significant digits, as xyz_text prints).
    CHECK_THAT(e.what(), Catch::Contains("crosses itself in face " + std::to_string(e.face) + " at ("));
  }
}

TEST_CASE("the directions suggested give an S that does not cross itself, and none nearer does", "[walk][direction]") {
  const RawMesh raw = peaked_terrain();
  const auto mesh = make_mesh<DoubleKernel>(raw);
  const auto p = box_centre(raw);
  const std::vector<DirectionTrial> trials = scan_directions(mesh, p, triple(0, 1, 0));
  CHECK(trials.size() == 180 / kDirectionStepDegrees);
  const std::vector<DirectionTrial> good = nearest_good_directions(trials);
  REQUIRE(!good.empty());
  for (const DirectionTrial& g : good) {
    INFO("suggested " << g.degrees << " degrees");
    CHECK(!crosses(mesh, p, g.direction));
    // Every searched direction strictly between the given one and this one crosses.
    for (const DirectionTrial& t : trials)
      if (t.degrees * g.degrees > 0 && std::abs(t.degrees) < std::abs(g.degrees)) CHECK(crosses(mesh, p, t.direction));
  }
  // The given direction is the 0° one, and it crosses.
  CHECK(crosses(mesh, p, trials[90 / kDirectionStepDegrees - 1].direction));
  DegeneracyLog log;
  try {
    trace_source_geodesic_or_suggest(mesh, p, triple(0, 1, 0), log);
    FAIL("S did not cross itself");
  } catch (const SelfCrossing& e) {
    CHECK_THAT(e.what(), Catch::Contains("nearest directions whose S does not cross itself: ") &&
                             Catch::Contains((good[0].degrees > 0 ? "+" : "") + std::to_string(good[0].degrees) + "°"));
  }
}

TEST_CASE("the automatic direction is the longest S that does not cross itself", "[walk][direction]") {
  const RawMesh raw = peaked_terrain();
  const auto mesh = make_mesh<DoubleKernel>(raw);
  const auto p = box_centre(raw);
  const std::vector<DirectionTrial> trials = scan_directions(mesh, p, triple(1, 0, 0));
  const auto best = longest_good_direction(trials);
  REQUIRE(best);
  DegeneracyLog log;
  const double best_length = trace_source_geodesic(mesh, p, as_input(best->direction), log).curve.length();
  CHECK(best_length == Approx(best->length));
  long good = 0;
  for (const DirectionTrial& t : trials) {
    if (crosses(mesh, p, t.direction)) continue;
    ++good;
    CHECK(trace_source_geodesic(mesh, p, as_input(t.direction), log).curve.length() <= best_length);
  }
  CHECK(good > 1);
}
