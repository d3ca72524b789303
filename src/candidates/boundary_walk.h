// Whether a point of a curve lies within δ of the boundary on the curve's side, shown by a
// straightest walk (docs/algorithm.md §4.2, §5.1): where the windows of the curve do not vouch
// for it (the last strip's corners, a severed piece's cut-off part near the boundary).
#pragma once

#include "kernel/degeneracy.h"
#include "mesh/mesh.h"
#include "mesh/surface_point.h"
#include "windows/windows.h"

#include <cstddef>
#include <map>
#include <vector>

namespace straightstrip {

// Whether a ≤ b is shown, exactly under the exact kernel: false when a > b, and also when the
// exact kernel cannot decide (a = b to beyond its precision). The tests of the last strip and
// of the cut-off part (docs/algorithm.md §4.2, §5.1) admit a point only on what is shown.
template <Kernel K>
bool shown_at_most(const typename K::FT& a, const typename K::FT& b, double scale) {
  try {
    return K::sign(a - b, scale) != Sign::positive;
  } catch (const UndecidableSign&) {
    return false;
  }
}

// Whether some straightest walk from C's point j reaches the boundary with length at most δ
// (exact under the exact kernel), entering the side (its first step covered by C's windows
// there, `W`) and crossing C nowhere (`by_face`: C's segments by face). Sampled in every corner
// of every face at the point and zoomed on the shortest sample: a sufficient test (a nearest
// boundary point that no sampled walk reaches within δ is not shown).
template <Kernel K>
bool walk_reaches_boundary(const Mesh<K>& mesh, const Polyline<K>& C, const std::map<int, std::vector<int>>& by_face,
                           const WindowPropagation<K>& W, std::size_t j, const typename K::FT& delta);

}  // namespace straightstrip
