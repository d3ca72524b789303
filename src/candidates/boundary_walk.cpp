// Whether a point of a curve lies within δ of the boundary on its side (docs/algorithm.md
// §4.2, §5.1), shown by a straightest walk no longer than δ.
#include "candidates/boundary_walk.h"

#include "candidates/crossings.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/incidence.h"
#include "walk/walk.h"

#include <algorithm>
#include <optional>

namespace straightstrip {
namespace {

// Directions sampled in each corner of a face at the corner point (between two of the face's
// vertices as seen from it), and the halvings of the bracket round the shortest walk where no
// sample is short enough (a nearest boundary point at a boundary vertex is met by one
// direction only).
constexpr int kWalksPerCorner = 8;
constexpr int kZoomSteps = 24;

// One walk from C's corner j: its length when it enters the side (its first step is covered by
// C's windows there), crosses C nowhere and ends on the boundary within 2δ (a longer one shows
// nothing); nullopt otherwise.
template <Kernel K>
std::optional<double> walk_length(const Mesh<K>& mesh, const Polyline<K>& C, const std::map<int, std::vector<int>>& by_face,
                                  const WindowPropagation<K>& W, size_t j, int face, const Vec3<K>& d,
                                  const typename K::FT& delta, DegeneracyLog& log, typename K::FT* exact) {
  Polyline<K> walk;
  try {
    walk = walk_to_boundary(mesh, C.points[j], face, d, log);
    if (walk.points.size() < 2 || !W.distance(walk.points[1])) return std::nullopt;
    double length = 0;
    for (size_t i = 0; i + 1 < walk.points.size(); ++i) length += (walk.points[i + 1].xyz - walk.points[i].xyz).approx_norm();
    if (length > 2 * K::to_double(delta)) return std::nullopt;
    if (search::first_crossing(mesh, walk, C, by_face, false, {{0, static_cast<long>(j)}})) return std::nullopt;
    typename K::FT sum(0);
    for (size_t i = 0; i + 1 < walk.points.size(); ++i) {
      const Vec3<K> e = walk.points[i + 1].xyz - walk.points[i].xyz;
      sum = sum + K::sqrt(dot<K>(e, e));
    }
    *exact = sum;
    return length;
  } catch (const WalkError&) {
  } catch (const UndecidableSign&) {
  }
  return std::nullopt;
}

// Whether some walk from C's corner j into the side reaches the boundary within δ: samples in
// each corner of each face at the point, then the bracket round the shortest one halved.
template <Kernel K>
bool within_delta_of_boundary_impl(const Mesh<K>& mesh, const Polyline<K>& C, const std::map<int, std::vector<int>>& by_face,
                              const WindowPropagation<K>& W, size_t j, const typename K::FT& delta, DegeneracyLog& log) {
  using FT = typename K::FT;
  const SurfacePoint<K>& P = C.points[j];
  const double scale = K::to_double(delta);
  for (const int f : incident_faces(mesh, P)) {
    const auto& v = mesh.face(f);
    for (int i = 0; i < 3; ++i) {
      // The corner of f at P between the rays to two of its vertices (none where P is one of
      // them, or where P lies on the edge between them).
      const Vec3<K> a = mesh.point(v[static_cast<size_t>(i)]) - P.xyz, b = mesh.point(v[static_cast<size_t>((i + 1) % 3)]) - P.xyz;
      // A corner opens where the turn from a to b is shown positive (zero: P on that edge).
      if (shown_at_most<K>(dot<K>(cross<K>(a, b), mesh.normal(f)), FT(0), a.approx_norm() * b.approx_norm())) continue;
      auto direction = [&](double t) { return Vec3<K>((FT(1) - K::from_double(t)) * a + K::from_double(t) * b); };
      auto holds = [&](double t, double* length) {
        FT exact(0);
        const auto l = walk_length(mesh, C, by_face, W, j, f, direction(t), delta, log, &exact);
        if (!l) return false;
        *length = *l;
        return shown_at_most<K>(exact, delta, scale);
      };
      double best_t = -1, best = 1e300;
      for (int s = 0; s < kWalksPerCorner; ++s) {
        const double t = (s + 0.5) / kWalksPerCorner;
        double l = 1e300;
        if (holds(t, &l)) return true;
        if (l < best) best = l, best_t = t;
      }
      if (best_t < 0) continue;
      // The walks' length is continuous in the direction between vertex hits: shrink the
      // bracket of the shortest sample towards the shorter of its two halves' midpoints.
      double lo = std::max(0.0, best_t - 1.0 / kWalksPerCorner), hi = std::min(1.0, best_t + 1.0 / kWalksPerCorner);
      for (int s = 0; s < kZoomSteps; ++s) {
        const double m0 = lo + (hi - lo) / 3, m1 = hi - (hi - lo) / 3;
        double l0 = 1e300, l1 = 1e300;
        if (holds(m0, &l0) || holds(m1, &l1)) return true;
        (l0 <= l1 ? hi : lo) = l0 <= l1 ? m1 : m0;
      }
    }
  }
  return false;
}

}  // namespace

template <Kernel K>
bool walk_reaches_boundary(const Mesh<K>& mesh, const Polyline<K>& C, const std::map<int, std::vector<int>>& by_face,
                           const WindowPropagation<K>& W, std::size_t j, const typename K::FT& delta) {
  DegeneracyLog log;  // the walks are a test: what they meet is not the tiling's
  return within_delta_of_boundary_impl(mesh, C, by_face, W, j, delta, log);
}

#define STRAIGHTSTRIP_INSTANTIATE_BOUNDARY_WALK(K)                                                              \
  template bool walk_reaches_boundary<K>(const Mesh<K>&, const Polyline<K>&, const std::map<int, std::vector<int>>&, \
                                         const WindowPropagation<K>&, std::size_t, const K::FT&);
STRAIGHTSTRIP_INSTANTIATE_BOUNDARY_WALK(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_BOUNDARY_WALK(ExactKernel)
#undef STRAIGHTSTRIP_INSTANTIATE_BOUNDARY_WALK

}  // namespace straightstrip
