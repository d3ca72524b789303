// The last strip's rule (docs/algorithm.md §4.2): on the unit square as a 10 × 10 grid, C a
// chain of two straight arms from a joint P = (0.52, 0.81) out to the left and right edges
// along (∓1, 0.2), so that C turns towards side +1 (up) at P. Above C every point lies within
// 0.19 / √1.04 ≈ 0.18631 of C (the top edge over P, its feet on both arms), while P lies 0.19
// from the boundary (the top edge). For 0.18631 < δ < 0.19, U reaches the boundary everywhere
// and yet the strip from C to the boundary is wider than δ at P: the side is not finished.
// On a plane every distance is Euclidean, so the figures are closed forms.
#include "mesh_builders.h"

#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/incidence.h"
#include "tiling/last_strip.h"
#include "upper_bound/upper_bound.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace straightstrip;
using namespace straightstrip::test;

namespace {

template <Kernel K>
struct Corner {
  Mesh<K> mesh = make_mesh<K>(flat_grid(10, 10, "0.1"));
  DegeneracyLog log;
  Polyline<K> C;
  std::vector<size_t> joints;
  Corner() {
    using FT = typename K::FT;
    // P lies in cell (5, 8), below its diagonal: face 2 · (10 · 8 + 5).
    const SurfacePoint<K> P =
        locate_in_face(mesh, 170, Vec3<K>(K::from_input(exact("0.52")), K::from_input(exact("0.81")), FT(0)));
    auto arm = [&](const char* dx) {
      return walk_to_boundary(mesh, P, 170, Vec3<K>(K::from_input(exact(dx)), K::from_input(exact("0.2")), FT(0)), log);
    };
    const Polyline<K> left = arm("-1"), right = arm("1");
    C.points.assign(left.points.rbegin(), left.points.rend());
    C.points.insert(C.points.end(), right.points.begin() + 1, right.points.end());
    joints = {left.points.size() - 1};
  }
  // The last strip's verdict at width δ, with U's status.
  std::pair<UpperBoundStatus, std::optional<size_t>> at(const char* delta) {
    const typename K::FT d = K::from_input(exact(delta));
    WindowStats ws;
    const WindowPropagation<K> W = propagate_from_source(mesh, C, +1, d, log, ws, joints);
    const UpperBound<K> U = trace_upper_bound(mesh, W, C, +1, d, log);
    return {U.status, corner_beyond_boundary_reach(mesh, C, joints, W, d)};
  }
};

}  // namespace

TEMPLATE_TEST_CASE("last strip: a joint farther than δ from the boundary leaves the side unfinished", "[last_strip]",
                   DoubleKernel, ExactKernel) {
  using K = TestType;
  Corner<K> c;
  REQUIRE(c.joints[0] > 0);
  const auto p = c.C.points[c.joints[0]].xyz.to_double();
  // The closed forms: P is 0.19 from the top edge and farther from the others; the farthest
  // point above C is 0.19 / √1.04 from it.
  const double to_boundary = std::min({p[0], 1 - p[0], p[1], 1 - p[1]});
  CHECK(to_boundary == Approx(0.19).epsilon(1e-12));
  const double widest = 0.19 / std::sqrt(1.04);
  // δ = 0.188: above the widest point (U reaches the boundary everywhere, the old rule finished
  // the side), below P's distance to the boundary (the strip would be 1.0106 δ wide at P).
  REQUIRE(widest < 0.188);
  REQUIRE(to_boundary > 0.188);
  const auto [status, far] = c.at("0.188");
  CHECK(status == UpperBoundStatus::reaches_boundary_everywhere);
  // The point named is one the strip would leave farther than δ from the boundary: the joint
  // or a point of an arm beside it (on the chain every point is asked, §4.2), by the closed
  // form, its distance to the top edge.
  REQUIRE(far);
  const auto q = c.C.points[*far].xyz.to_double();
  CHECK(1 - q[1] > 0.188);
  CHECK(std::abs(q[0] - p[0]) < 0.05);
  // δ = 0.195: P lies within δ of the top edge, and a walk from it shows so.
  const auto [status_wide, far_wide] = c.at("0.195");
  CHECK(status_wide == UpperBoundStatus::reaches_boundary_everywhere);
  CHECK_FALSE(far_wide);
  // δ = 0.18: the widest point lies beyond δ, so U has a level part and the rule is not asked
  // by the tiling (it would still answer for P, which is farther than δ from the boundary).
  CHECK(c.at("0.18").first == UpperBoundStatus::found);
}
