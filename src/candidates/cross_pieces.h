// The fallback candidates (docs/algorithm.md §4.3; thesis 3.5 widened where the thesis is
// silent): when neither the thesis' candidates nor their severed pieces give a valid next
// curve, geodesics through points inside R, in every direction, cut where they cross S.
#pragma once

#include "candidates/candidates.h"

namespace straightstrip {

// The points inside R: along S at arclength spacing `kCrossSpacing`·δ, each moved
// `kCrossDepth`·δ into the side along the geodesic perpendicular to S there. Through each, the
// geodesics in every direction (four quarter-cones of `directions_per_corner`/2 samples, zoomed
// on the best), walked both ways to the boundary and severed at their first crossing with S on
// each side of the point (thesis 3.5): pieces with both ends on S cut a pocket's tip off, a
// piece with one end on S and one on the boundary cuts S's end off. Every validity rule
// (docs/algorithm.md §11) judges each piece, as in the severed search; the valid piece of
// largest area wins. nullopt when none is valid.
template <Kernel K>
std::optional<Candidate<K>> best_cross_piece(const Mesh<K>& mesh, const Polyline<K>& S, const WindowPropagation<K>& W,
                                             const typename K::FT& delta, const UpperBound<K>& U, int side,
                                             DegeneracyLog& log, CandidateStats& stats,
                                             const CandidateOptions& options);

}  // namespace straightstrip
