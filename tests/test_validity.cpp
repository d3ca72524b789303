// Validity of a candidate neighbour (thesis 3.2, Fig. 3.4; thesis 3.5 for severing;
// docs/algorithm.md §11): each rule alone, on the unit square as a 10 × 10 grid with S the
// line y = 0.41 and δ = 0.1, so that R on side +1 is the strip 0.41 ≤ y ≤ 0.51 and U the line
// y = 0.51, both along +x. Each rule refuses a hand-made curve with the expected reason and
// place and accepts U itself (on a plane the one neighbour, thesis 3.2), under both kernels.
#include "mesh_builders.h"

#include "candidates/search.h"
#include "candidates/validity.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/incidence.h"
#include "upper_bound/upper_bound.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace straightstrip;
using namespace straightstrip::search;
using namespace straightstrip::test;

namespace {

// Grid faces: cell (i, j) of the 10 × 10 grid holds faces 2(10 j + i), below its diagonal from
// (i, j) to (i + 1, j + 1), and 2(10 j + i) + 1, above it (grid_faces).
constexpr int lower_face(int i, int j) { return 2 * (10 * j + i); }

template <Kernel K>
struct Plane {
  using FT = typename K::FT;
  Mesh<K> mesh = make_mesh<K>(flat_grid(10, 10, "0.1"));
  DegeneracyLog log;
  Polyline<K> S = line("0.5", "0.41", "1", "0");
  FT delta = K::from_input(exact("0.1"));
  WindowStats window_stats;
  WindowPropagation<K> W = propagate_from_source(mesh, S, +1, delta, log, window_stats);
  UpperBound<K> U = trace_upper_bound(mesh, W, S, +1, delta, log);
  CandidateOptions options;
  CandidateStats stats;
  SearchContext<K> ctx{mesh, S, W, delta, U, +1, options, log, stats};

  // The straight line through (x, y) along (dx, dy), from boundary to boundary.
  Polyline<K> line(const char* x, const char* y, const char* dx, const char* dy) {
    return trace_source_geodesic(mesh, triple(x, y, "0"), triple(dx, dy, "0"), log).curve;
  }
  // U's first component as a polyline.
  Polyline<K> bound() const {
    Polyline<K> p;
    for (const auto& q : U.polylines.front()) p.points.push_back(q.point);
    return p;
  }
  SurfacePoint<K> in_face(int f, const char* x, const char* y) const {
    return point_of_face(mesh, f, Vec3<K>(K::from_input(exact(x)), K::from_input(exact(y)), FT(0)));
  }
};

// The index of the segment of `c` whose x range holds x strictly (c runs along ±x).
template <Kernel K>
long segment_at(const Polyline<K>& c, double x) {
  for (size_t i = 0; i + 1 < c.points.size(); ++i) {
    const double a = c.points[i].xyz.to_double()[0], b = c.points[i + 1].xyz.to_double()[0];
    if (std::min(a, b) < x && x < std::max(a, b)) return static_cast<long>(i);
  }
  return -1;
}

// The rule refused, for the reason and at the point given.
void refused_at(const Verdict& r, Refusal why, long point) {
  REQUIRE(r);
  CHECK(r->why == why);
  CHECK(r->point == point);
}

}  // namespace

namespace Catch {
template <>
struct StringMaker<Verdict> {
  static std::string convert(const Verdict& v) {
    if (!v) return "holds";
    return "refused (" + std::to_string(static_cast<int>(v->why)) + ") at point " + std::to_string(v->point) +
           ", face " + std::to_string(v->face);
  }
};
}  // namespace Catch

TEMPLATE_TEST_CASE("on the plane U is the line δ above S, along it", "[validity]", DoubleKernel, ExactKernel) {
  Plane<TestType> P;
  REQUIRE(P.U.status == UpperBoundStatus::found);
  REQUIRE(P.U.polylines.size() == 1);
  const auto u = P.bound();
  REQUIRE(u.points.size() >= 2);
  CHECK(u.points.front().xyz.to_double()[0] == Approx(0).margin(1e-12));
  CHECK(u.points.back().xyz.to_double()[0] == Approx(1).margin(1e-12));
  for (const auto& p : u.points) CHECK(p.xyz.to_double()[1] == Approx(0.51).margin(1e-12));
}

TEMPLATE_TEST_CASE("validity, grazing: the double kernel refuses two points within rounding", "[validity]",
                   DoubleKernel, ExactKernel) {
  Plane<TestType> P;
  auto c = P.bound();
  REQUIRE(c.points.size() >= 3);
  CHECK_FALSE(grazes_vertex(P.ctx, c));
  // A point 1e-12 after U's second point, in the face U's second segment runs in: 1e-12 of
  // the diagonal (√2) is below the grazing distance 1e-8 of it.
  const int f = common_faces(P.mesh, c.points[1], c.points[2]).front();
  const auto second = c.points[1].xyz;
  SurfacePoint<TestType> near = point_of_face(
      P.mesh, f, Vec3<TestType>(second.x + TestType::from_input(exact("0.000000000001")), second.y, second.z));
  c.points.insert(c.points.begin() + 2, near);
  const Verdict r = grazes_vertex(P.ctx, c);
  if constexpr (TestType::is_exact) {
    CHECK_FALSE(r);  // the exact kernel decides every side, however near
  } else {
    refused_at(r, Refusal::grazing, 1);
  }
}

TEMPLATE_TEST_CASE("validity, spanning: N's ends lie on S's arc holding U, beyond U's ends, in U's order",
                   "[validity]", DoubleKernel, ExactKernel) {
  Plane<TestType> P;
  const std::array<long, 2> unsevered{-1, -1};
  CHECK_FALSE(spans_side(P.ctx, P.bound(), unsevered));
  // Between S's ends and U's ends (0.41 < 0.46 < 0.51 at x = 0 and x = 1): spans.
  CHECK_FALSE(spans_side(P.ctx, P.line("0.5", "0.46", "1", "0"), unsevered));
  SECTION("an end inside the mesh") {
    auto c = P.bound();
    c.points.pop_back();  // U's last point but one lies inside the square
    const Verdict r = spans_side(P.ctx, c, unsevered);
    refused_at(r, Refusal::end_off_boundary, static_cast<long>(c.points.size()) - 1);
  }
  SECTION("ends on the arc between S's ends that does not hold U (below S)") {
    const Verdict r = spans_side(P.ctx, P.line("0.5", "0.3", "1", "0"), unsevered);
    refused_at(r, Refusal::beyond_source_ends, 0);
  }
  SECTION("ends against U's order") {
    const Verdict r = spans_side(P.ctx, P.line("0.5", "0.51", "-1", "0"), unsevered);
    refused_at(r, Refusal::against_bound_order, -1);
  }
  SECTION("an end past U's end") {
    // y = 0.56 meets the left edge 0.05 above U's end: the boundary between the two, beyond U
    // and farther than δ from S, would lie inside the strip. The first end is refused first.
    const Verdict r = spans_side(P.ctx, P.line("0.5", "0.56", "1", "0"), unsevered);
    refused_at(r, Refusal::past_bound_end, 0);
  }
  SECTION("a severed end on S is not placed") {
    // The same line with its first end on S (a severed piece): only its last end is placed,
    // and it lies past U's last end too.
    const auto c = P.line("0.5", "0.56", "1", "0");
    const Verdict r = spans_side(P.ctx, c, std::array<long, 2>{0, -1});
    refused_at(r, Refusal::past_bound_end, static_cast<long>(c.points.size()) - 1);
  }
}

TEMPLATE_TEST_CASE("validity, spanning: a severed piece's ends on S come in S's order", "[validity]", DoubleKernel,
                   ExactKernel) {
  // Side +1: a piece walked along U runs with S, so its first end on S lies on an earlier
  // segment of S than its last end (the next chain is S up to the first end, the piece, S on
  // from the last). The other way round the chain would run back over S (a pocket's hairpin
  // gives such pieces: issue 21, where cutting S off between them threw a length error).
  using K = TestType;
  using FT = typename K::FT;
  Plane<K> P;
  const auto& S = P.S;
  REQUIRE(S.points.size() > 6);
  // The point a quarter (q = 1) or three quarters (q = 3) along S's segment j, in its face.
  auto along = [&](size_t j, int q) {
    const int f = common_faces(P.mesh, S.points[j], S.points[j + 1]).front();
    const Vec3<K> x = FT(4 - q) / FT(4) * S.points[j].xyz + FT(q) / FT(4) * S.points[j + 1].xyz;
    return point_of_face(P.mesh, f, x);
  };
  auto piece = [&](size_t j0, int q0, size_t j1, int q1) {
    Polyline<K> c;
    c.points = {along(j0, q0), P.in_face(lower_face(5, 5), "0.55", "0.505"), along(j1, q1)};
    return c;
  };
  // In S's order, on two segments and on one: the rule holds (the region rules judge the rest).
  CHECK_FALSE(follows_source_order(P.ctx, piece(2, 1, 5, 3), {2, 5}));
  CHECK_FALSE(follows_source_order(P.ctx, piece(3, 1, 3, 3), {3, 3}));
  CHECK_FALSE(spans_side(P.ctx, piece(2, 1, 5, 3), {2, 5}));
  // Against it, on two segments and on one.
  refused_at(follows_source_order(P.ctx, piece(5, 3, 2, 1), {5, 2}), Refusal::against_source_order, -1);
  refused_at(follows_source_order(P.ctx, piece(3, 3, 3, 1), {3, 3}), Refusal::against_source_order, -1);
  refused_at(spans_side(P.ctx, piece(5, 3, 2, 1), {5, 2}), Refusal::against_source_order, -1);
  // One end on S only: nothing to order.
  CHECK_FALSE(follows_source_order(P.ctx, piece(5, 3, 2, 1), {5, -1}));
}

TEMPLATE_TEST_CASE("validity, region: every point but the shared ones lies within δ of S", "[validity]", DoubleKernel,
                   ExactKernel) {
  Plane<TestType> P;
  Candidate<TestType> u;
  u.curve = P.bound();
  CHECK_FALSE(lies_in_region(P.ctx, u, kNoPoint, kNoPoint));  // at distance δ exactly: in R
  Candidate<TestType> c;
  c.curve = P.line("0.5", "0.56", "1", "0");
  // Point 0 is skipped as the touching point; point 1, where y = 0.56 crosses the diagonal of
  // cell (0, 5) at x = 0.06, lies 0.15 from S: (0.15 − 0.1)/0.1 = 0.5 beyond δ.
  REQUIRE(c.curve.points.size() > 2);
  CHECK(c.curve.points[1].xyz.to_double()[0] == Approx(0.06));
  const Verdict r = lies_in_region(P.ctx, c, 0, kNoPoint);
  REQUIRE(r);
  CHECK(r->why == Refusal::outside_region);
  CHECK(r->point == 1);
  CHECK(r->excess == Approx(0.5).epsilon(1e-9));
}

TEMPLATE_TEST_CASE("validity, crossing S: a proper crossing inside a face, not a touch", "[validity]", DoubleKernel,
                   ExactKernel) {
  Plane<TestType> P;
  CHECK_FALSE(crosses_source(P.ctx, P.line("0.5", "0.46", "1", "0"), {}));
  // y = 0.45 − (x − 0.55)/2 meets no grid vertex and crosses S (y = 0.41) at x = 0.63, below
  // the diagonal of cell (6, 4) (there at y = 0.43).
  const auto c = P.line("0.55", "0.45", "1", "-0.5");
  const Verdict r = crosses_source(P.ctx, c, {});
  REQUIRE(r);
  CHECK(r->why == Refusal::crosses_source);
  CHECK(r->face == lower_face(6, 4));
  CHECK(r->point == segment_at(c, 0.63));
}

TEMPLATE_TEST_CASE("validity, crossing itself: segments two apart crossing in one face", "[validity]", DoubleKernel,
                   ExactKernel) {
  Plane<TestType> P;
  // In the face below the diagonal of cell (5, 5): (0.55, 0.51) → (0.59, 0.53) and
  // (0.59, 0.51) → (0.56, 0.54) meet at x = 0.865/1.5 ≈ 0.5767, inside both.
  const int f = lower_face(5, 5);
  Polyline<TestType> c;
  c.points = {P.in_face(f, "0.55", "0.51"), P.in_face(f, "0.59", "0.53"), P.in_face(f, "0.59", "0.51")};
  CHECK_FALSE(crosses_itself(P.ctx, c));  // a turn back is no crossing
  c.points.push_back(P.in_face(f, "0.56", "0.54"));
  const Verdict r = crosses_itself(P.ctx, c);
  REQUIRE(r);
  CHECK(r->why == Refusal::crosses_itself);
  CHECK(r->point == 0);
  CHECK(r->face == f);
}

TEMPLATE_TEST_CASE("validity, crossing U: a proper crossing, and none where N touches U", "[validity]", DoubleKernel,
                   ExactKernel) {
  Plane<TestType> P;
  CHECK_FALSE(crosses_bound(P.ctx, P.line("0.5", "0.46", "1", "0"), kNoPoint, -1, -1, SharedEnd{}));
  CHECK_FALSE(crosses_bound(P.ctx, P.bound(), kNoPoint, -1, -1, SharedEnd{}));  // along U: no crossing
  // y = 0.5 + (x − 0.55)/2 meets no grid vertex and crosses U (y = 0.51) at x = 0.57, below
  // the diagonal of cell (5, 5) (there at y = 0.57).
  const auto c = P.line("0.55", "0.5", "1", "0.5");
  const Verdict r = crosses_bound(P.ctx, c, kNoPoint, -1, -1, SharedEnd{});
  REQUIRE(r);
  CHECK(r->why == Refusal::crosses_bound);
  CHECK(r->face == lower_face(5, 5));
  CHECK(r->point == segment_at(c, 0.57));
}

TEMPLATE_TEST_CASE("validity, area: no more than R can hold", "[validity]", DoubleKernel, ExactKernel) {
  Plane<TestType> P;
  // Twice δ·length(S) + πδ² = 2 (0.1 + 0.01π) ≈ 0.2628.
  CHECK(P.ctx.region_area_bound == Approx(2 * (0.1 + 0.01 * kPi)));
  CHECK_FALSE(area_escapes(P.ctx, 0.1));  // the strip itself
  CHECK_FALSE(area_escapes(P.ctx, 0.26));
  const Verdict r = area_escapes(P.ctx, 0.27);
  REQUIRE(r);
  CHECK(r->why == Refusal::area_escaped);
}

TEMPLATE_TEST_CASE("validity, severing: a curve crossing S is cut there, one that does not is refused", "[validity]",
                   DoubleKernel, ExactKernel) {
  Plane<TestType> P;
  P.options.sever = true;
  std::vector<std::array<long, 2>> on_s;
  SharedEnd end;
  {
    Candidate<TestType> c;
    c.curve = P.line("0.5", "0.46", "1", "0");
    size_t touch = kNoPoint;
    const Verdict r = sever_at_source(P.ctx, c, touch, end, on_s);
    REQUIRE(r);
    CHECK(r->why == Refusal::no_touching_point);
    touch = 0;
    const Verdict r2 = sever_at_source(P.ctx, c, touch, end, on_s);
    REQUIRE(r2);
    CHECK(r2->why == Refusal::not_severed);
  }
  // From its first point (at x = 0), y = 0.45 − (x − 0.55)/2 first meets S at (0.63, 0.41):
  // the piece kept ends there, on S's segment holding x = 0.63.
  Candidate<TestType> c;
  c.curve = P.line("0.55", "0.45", "1", "-0.5");
  size_t touch = 0;
  CHECK_FALSE(sever_at_source(P.ctx, c, touch, end, on_s));
  CHECK(P.stats.cut_at_source == 1);
  CHECK(touch == 0);
  CHECK(c.on_source[0] == -1);
  CHECK(c.on_source[1] == segment_at(P.S, 0.63));
  const auto cut = c.curve.points.back().xyz.to_double();
  CHECK(cut[0] == Approx(0.63).epsilon(1e-12));
  CHECK(cut[1] == Approx(0.41).epsilon(1e-12));
  REQUIRE(on_s.size() == 1);
  CHECK(on_s[0][0] == static_cast<long>(c.curve.points.size()) - 1);
  // The piece encloses, with the part of S it cuts off, the triangle (0, 0.41), (0, 0.725),
  // (0.63, 0.41): 0.315 · 0.63 / 2.
  const Polyline<TestType> cut_off = cut_off_source(P.S, c, +1);
  CHECK(cut_off.points.front().xyz.to_double()[0] == Approx(0).margin(1e-12));
  CHECK(area_between(P.mesh, cut_off, c.curve, +1) == Approx(0.315 * 0.63 / 2).epsilon(1e-9));
}

TEMPLATE_TEST_CASE("validity, the driver: U itself passes every rule, the first refusal in order is reported",
                   "[validity]", DoubleKernel, ExactKernel) {
  Plane<TestType> P;
  {
    Candidate<TestType> c;
    c.curve = P.bound();
    size_t touch = kNoPoint;
    SharedEnd end;
    CHECK_FALSE(validate(P.ctx, c, touch, -1, -1, end));
  }
  // The line crossing S (from (0, 0.725) to (1, 0.225)) ends below S on the right: spanning
  // is tested before the region and the crossings.
  Candidate<TestType> c;
  c.curve = P.line("0.55", "0.45", "1", "-0.5");
  size_t touch = kNoPoint;
  SharedEnd end;
  const Verdict r = validate(P.ctx, c, touch, -1, -1, end);
  REQUIRE(r);
  CHECK(r->why == Refusal::beyond_source_ends);
  CHECK(r->point == static_cast<long>(c.curve.points.size()) - 1);
  tally(P.stats, *r);
  CHECK(P.stats.not_spanning == 1);
}
