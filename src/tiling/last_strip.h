// The last strip of a side (thesis 3.2: the region between the last curve and the boundary;
// docs/algorithm.md §4.2): taken when U reaches the boundary everywhere, it holds the width
// bound both ways only if the last curve's corners lie within δ of the boundary too.
#pragma once

#include "mesh/mesh.h"
#include "mesh/surface_point.h"
#include "windows/windows.h"

#include <cstddef>
#include <optional>
#include <span>

namespace straightstrip {

// Where the windows of C do not vouch for the boundary (docs/algorithm.md §4.2): the corners
// of C (its joints, where a severed chain turns towards the side, and the spherical mesh
// vertices it passes through) that lie farther than δ along C from both of its ends. Each must
// be shown within δ of the boundary on the side by a straightest walk from it, into the side
// and crossing C nowhere, of length at most δ (exact under the exact kernel). The index in C of
// the first corner no walk shows so, or nullopt when the last strip holds: a sufficient test,
// which refuses a corner whose nearest boundary point no sampled walk reaches within δ.
// `W`: C's windows on the side, which tell a walk's first step into the side from one into
// the other side. `every_point_of_chain`: on a severed C, every point is asked, not only the
// corners (a chain folded back within 2δ of itself hides its own level line; asked where the
// fallback finishes such pockets, docs/algorithm.md §4.2).
template <Kernel K>
std::optional<std::size_t> corner_beyond_boundary_reach(const Mesh<K>& mesh, const Polyline<K>& C,
                                                        std::span<const std::size_t> joints,
                                                        const WindowPropagation<K>& W, const typename K::FT& delta,
                                                        bool every_point_of_chain = false);

}  // namespace straightstrip
