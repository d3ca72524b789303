// The last strip of a side (thesis 3.2; docs/algorithm.md §4.2): the corners of the last curve
// that its windows do not vouch for are shown within δ of the boundary by straightest walks.
#include "tiling/last_strip.h"

#include "candidates/boundary_walk.h"
#include "candidates/crossings.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/incidence.h"

#include <algorithm>
#include <vector>

namespace straightstrip {
namespace {

// Whether C's point j is a corner the windows do not vouch for: a joint, or a spherical mesh
// vertex (an interior one: a boundary vertex of C is an end).
template <Kernel K>
bool is_corner(const Mesh<K>& mesh, const Polyline<K>& C, std::span<const std::size_t> joints, size_t j) {
  const SurfacePoint<K>& p = C.points[j];
  return std::binary_search(joints.begin(), joints.end(), j) ||
         (p.kind == PointKind::vertex && !mesh.is_boundary_vertex(p.vertex) &&
          mesh.kind(p.vertex) == VertexKind::spherical);
}

// The arclength from C's start to each of its points, exact.
template <Kernel K>
std::vector<typename K::FT> arclengths(const Polyline<K>& C) {
  std::vector<typename K::FT> cum{typename K::FT(0)};
  for (size_t i = 1; i < C.points.size(); ++i) {
    const Vec3<K> e = C.points[i].xyz - C.points[i - 1].xyz;
    cum.push_back(cum.back() + K::sqrt(dot<K>(e, e)));
  }
  return cum;
}

}  // namespace

template <Kernel K>
std::optional<std::size_t> corner_beyond_boundary_reach(const Mesh<K>& mesh, const Polyline<K>& C,
                                                        std::span<const std::size_t> joints,
                                                        const WindowPropagation<K>& W, const typename K::FT& delta,
                                                        bool every_point_of_chain) {
  if (C.points.size() < 3) return std::nullopt;
  const std::vector<typename K::FT> cum = arclengths(C);
  const double scale = K::to_double(delta);
  std::optional<std::map<int, std::vector<int>>> by_face;
  for (size_t j = 1; j + 1 < C.points.size(); ++j) {
    // A severed chain can fold back within 2δ of itself (a pocket): then the windows of one arm
    // hide the level line of the other, and any point of it may be the one farther than δ
    // from the boundary, so with `every_point_of_chain` every point is asked.
    if (!(every_point_of_chain && !joints.empty()) && !is_corner(mesh, C, joints, j)) continue;
    // Within δ of an end along C itself: C ends on the boundary.
    if (shown_at_most<K>(cum[j], delta, scale) || shown_at_most<K>(cum.back() - cum[j], delta, scale)) continue;
    if (!by_face) by_face = search::segments_by_face(mesh, C);
    if (!walk_reaches_boundary(mesh, C, *by_face, W, j, delta)) return j;
  }
  return std::nullopt;
}

#define STRAIGHTSTRIP_INSTANTIATE_LAST_STRIP(K)                                                                    \
  template std::optional<std::size_t> corner_beyond_boundary_reach<K>(                                             \
      const Mesh<K>&, const Polyline<K>&, std::span<const std::size_t>, const WindowPropagation<K>&, const K::FT&, bool);
STRAIGHTSTRIP_INSTANTIATE_LAST_STRIP(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_LAST_STRIP(ExactKernel)
#undef STRAIGHTSTRIP_INSTANTIATE_LAST_STRIP

}  // namespace straightstrip
