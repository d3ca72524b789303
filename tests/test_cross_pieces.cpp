// The fallback candidates (docs/algorithm.md §4.3): on the unit square as a 10 × 10 grid, S a
// chain folded into a pocket (two straight arms from a tip at (0.54, 0.32) up to the top edge,
// along (∓0.2, 0.7), the tip a joint), δ = 0.3, so that the pocket between the arms is
// narrower than 2δ and the windows of each arm cross the other (the taller hat's and the
// terrain's pockets, §4.1). On a plane every distance is Euclidean, so the piece the fallback
// gives is judged in closed form: it lies between the arms and within δ of S, the tip (the
// farthest point of the part of S it cuts off from a straight piece) is within δ of it, and
// its area is the polygon's between it and that part.
#include "mesh_builders.h"

#include "candidates/cross_pieces.h"
#include "candidates/severing.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/incidence.h"
#include "upper_bound/upper_bound.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>

using namespace straightstrip;
using namespace straightstrip::test;

namespace {

using P2 = std::array<double, 2>;

double cross2(const P2& a, const P2& b) { return a[0] * b[1] - a[1] * b[0]; }

// The distance from p to the segment ab.
double to_segment(const P2& p, const P2& a, const P2& b) {
  const P2 ab{b[0] - a[0], b[1] - a[1]}, ap{p[0] - a[0], p[1] - a[1]};
  const double t = std::clamp((ab[0] * ap[0] + ab[1] * ap[1]) / (ab[0] * ab[0] + ab[1] * ab[1]), 0.0, 1.0);
  return std::hypot(ap[0] - t * ab[0], ap[1] - t * ab[1]);
}

template <Kernel K>
P2 xy(const SurfacePoint<K>& p) {
  const auto x = p.xyz.to_double();
  return {x[0], x[1]};
}

}  // namespace

TEMPLATE_TEST_CASE("fallback: in a pocket narrower than 2δ, a piece cutting the tip off within δ", "[cross_pieces]",
                   DoubleKernel, ExactKernel) {
  using K = TestType;
  using FT = typename K::FT;
  const Mesh<K> mesh = make_mesh<K>(flat_grid(10, 10, "0.1"));
  DegeneracyLog log;
  // The tip lies below the diagonal of cell (5, 3), in its lower face 2·(10·3 + 5).
  const P2 tip{0.54, 0.32};
  const SurfacePoint<K> at =
      locate_in_face(mesh, 70, Vec3<K>(K::from_input(exact("0.54")), K::from_input(exact("0.32")), FT(0)));
  auto arm = [&](const char* dx) {
    return walk_to_boundary(mesh, at, 70, Vec3<K>(K::from_input(exact(dx)), K::from_input(exact("0.7")), FT(0)), log);
  };
  const Polyline<K> left = arm("-0.2"), right = arm("0.2");
  Polyline<K> S;
  S.points.assign(left.points.rbegin(), left.points.rend());
  S.points.insert(S.points.end(), right.points.begin() + 1, right.points.end());
  const std::vector<size_t> joints{left.points.size() - 1};
  // Side +1 (left of S, walked from the left arm's top down to the tip and up): the pocket.
  const FT delta = K::from_input(exact("0.3"));
  WindowStats ws;
  const WindowPropagation<K> W = propagate_from_source(mesh, S, +1, delta, log, ws, joints);
  const UpperBound<K> U = trace_upper_bound(mesh, W, S, +1, delta, log);
  CandidateStats stats;
  const auto best = best_cross_piece(mesh, S, W, delta, U, +1, log, stats, CandidateOptions{});
  REQUIRE(best);
  CHECK(stats.valid > 0);
  const auto& piece = best->curve.points;
  REQUIRE(piece.size() >= 2);
  // Between the arms (the arms' lines through the tip, to rounding) and within δ of S.
  const P2 up_left{-0.2, 0.7}, up_right{0.2, 0.7};
  const P2 s_top_left = xy(S.points.front()), s_top_right = xy(S.points.back());
  for (const auto& p : piece) {
    const P2 q = xy(p), from_tip{q[0] - tip[0], q[1] - tip[1]};
    CHECK(cross2(up_left, from_tip) <= 1e-12);
    CHECK(cross2(up_right, from_tip) >= -1e-12);
    CHECK(std::min(to_segment(q, tip, s_top_left), to_segment(q, tip, s_top_right)) <= 0.3 + 1e-12);
  }
  // The two-way bound: the part of S it cuts off holds the tip (a straight piece is nearest a
  // straight arm at the arm's ends), and the tip lies within δ of the piece.
  REQUIRE((best->on_source[0] >= 0 || best->on_source[1] >= 0));
  const auto [from, to] = search::cut_off_range(S, *best, +1);
  CHECK(from < joints[0]);
  CHECK(to > joints[0]);
  double tip_to_piece = 1e9;
  for (size_t i = 0; i + 1 < piece.size(); ++i) tip_to_piece = std::min(tip_to_piece, to_segment(tip, xy(piece[i]), xy(piece[i + 1])));
  CHECK(tip_to_piece <= 0.3 * (1 + 1e-9));
  // The area: the polygon of the piece and the part of S back from its last end to its first
  // (an end on the top edge closes along that straight edge).
  std::vector<P2> polygon;
  for (const auto& p : piece) polygon.push_back(xy(p));
  const size_t hi = best->on_source[1] >= 0 ? to - 1 : to, lo = best->on_source[0] >= 0 ? from + 1 : from;
  for (size_t j = hi + 1; j-- > lo;) polygon.push_back(xy(S.points[j]));
  double twice = 0;
  for (size_t i = 0; i < polygon.size(); ++i) twice += cross2(polygon[i], polygon[(i + 1) % polygon.size()]);
  CHECK(best->area == Approx(std::abs(twice) / 2).epsilon(1e-9));
  CHECK(best->area >= 0.3 * 0.3 / 16);
}
