// The area a candidate encloses with S (thesis 3.3, Fig. 3.5; docs/algorithm.md §12): summed
// face by face (the reference), or carried in closed form from a reference candidate whose
// halves run in the same windows of the apex's butterflies.
#pragma once

#include "candidates/candidates.h"

#include <array>
#include <utility>
#include <vector>

namespace straightstrip::search {

// Areas carried within butterfly windows. Two candidates through one apex whose halves run
// in the same window of its butterfly (the same edges crossed, from the apex to the same
// boundary edge: straight lines in the window's unfolding) enclose areas that differ by the
// triangles between their ends and the apex unfolded into the window's face (the boundary
// edge closes each triangle). The first candidate of a window pair is summed face by face
// (the reference); the next ones in it are carried from it in constant time, and a candidate
// in another window pair becomes the new reference.
template <Kernel K>
struct AreaCarry {
  // The apex group's butterflies, each with the half of N it holds: +1 the half leaving the
  // apex (N's direction is the walk's), −1 the half arriving at it.
  std::vector<std::pair<const WindowPropagation<K>*, int>> halves;
  bool has_reference = false;
  double reference_area = 0;
  std::vector<int> reference_windows;
  std::vector<std::array<double, 3>> reference_ends;
  long references = 0;  // how many candidates became the reference (a summed one, then carried from)
};

// The window of butterfly B holding the walked half (from the apex out to a boundary edge)
// as one of its straight geodesics, or null.
template <Kernel K>
const Window<K>* terminal_window(const Mesh<K>& mesh, const WindowPropagation<K>& B,
                                 const std::vector<const SurfacePoint<K>*>& half);

// The area between S and candidate c (touching U at its point `touch`): carried within
// `carry` when it holds c's halves in its reference's windows, else summed face by face (and
// then c becomes carry's reference when its halves lie in windows). With `verify`, a carried
// area is also summed and the relative difference recorded in stats.
template <Kernel K>
double measure_area(const Mesh<K>& mesh, const Polyline<K>& S, int side, AreaCarry<K>* carry, const Candidate<K>& c,
                    size_t touch, bool verify, CandidateStats& stats);

}  // namespace straightstrip::search
