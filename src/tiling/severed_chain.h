// A severed source (thesis 3.5; docs/algorithm.md §5): when no geodesic neighbour is valid, the
// next source is a chain of geodesic segments, part of its parent and the severed piece N. What
// the later stages need of it beyond its points is held here, beside the points, by the tiling.
#pragma once

#include "mesh/surface_point.h"
#include "upper_bound/upper_bound.h"

#include <cstddef>
#include <vector>

namespace straightstrip {

// A curve of the tiling: a polyline, and, when it is a severed chain, where it bends and which
// of its points are known to lie on its own strips' level lines. A geodesic curve (S, or an
// unsevered neighbour) has neither. The window propagation is given `joints` and the upper
// bound `level_points` explicitly (tiling.cpp).
template <Kernel K>
struct SeveredChain : Polyline<K> {
  // The indices of the points where two of the chain's geodesic segments join (where it bends:
  // inside a face, on an edge the parent ran along, or at one of the parent's vertices), in
  // increasing order.
  std::vector<std::size_t> joints;
  // The chain's points on the level lines of its own strips (LevelPoint, upper_bound.h).
  std::vector<LevelPoint> level_points;
};

}  // namespace straightstrip
