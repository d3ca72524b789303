// How far a point lies from the mesh boundary in space (thesis Fig. 3.1: the boundary bounds a
// strip's width where a curve ends on it; docs/algorithm.md §11.6 and §3.3). The distance in
// space is a lower bound of the distance on the mesh, computed in double under both kernels.
#pragma once

#include "mesh/mesh.h"

#include <algorithm>
#include <array>
#include <span>

namespace straightstrip {

// The squared distance in space from y to the segment of boundary halfedge h.
template <Kernel K>
double squared_distance_to_edge(const Mesh<K>& mesh, int h, const std::array<double, 3>& y) {
  const auto a = mesh.point_xyz(mesh.source(h)), b = mesh.point_xyz(mesh.target(h));
  const double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ay[3] = {y[0] - a[0], y[1] - a[1], y[2] - a[2]};
  const double l2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  const double t = l2 > 0 ? std::clamp((ab[0] * ay[0] + ab[1] * ay[1] + ab[2] * ay[2]) / l2, 0.0, 1.0) : 0.0;
  const double q[3] = {ay[0] - t * ab[0], ay[1] - t * ab[1], ay[2] - t * ab[2]};
  return q[0] * q[0] + q[1] * q[1] + q[2] * q[2];
}

// Whether y lies within `reach` of some edge of `boundary` (halfedges without a twin), in space.
template <Kernel K>
bool near_boundary(const Mesh<K>& mesh, std::span<const int> boundary, const std::array<double, 3>& y, double reach) {
  for (int h : boundary)
    if (squared_distance_to_edge(mesh, h, y) <= reach * reach) return true;
  return false;
}

// The squared distance in space from y to the nearest edge of `boundary`, or −1 when it is empty.
template <Kernel K>
double squared_distance_to_boundary(const Mesh<K>& mesh, std::span<const int> boundary, const std::array<double, 3>& y) {
  double best = -1;
  for (int h : boundary) {
    const double d2 = squared_distance_to_edge(mesh, h, y);
    if (best < 0 || d2 < best) best = d2;
  }
  return best;
}

}  // namespace straightstrip
