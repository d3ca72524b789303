// What the candidate search and the greedy choice (thesis 3.3; docs/algorithm.md §4 and §8)
// record in the degeneracy log (kernel/degeneracy.h). A candidate touching S or U exactly is
// recorded as DegeneracyKind::candidate_tangent, the upper bound's (upper_bound.h).
#pragma once

#include "kernel/degeneracy.h"

namespace straightstrip::DegeneracyKind {

// Two valid candidates enclose areas equal to within the search's tie tolerance: the first
// in the search's order is kept.
inline constexpr DegeneracyKindValue equal_area_tie{10, "equal_area_tie"};

}  // namespace straightstrip::DegeneracyKind
