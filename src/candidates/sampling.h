// The sampled directions of an apex's cone and the zoom on the best of them (thesis 3.3,
// Fig. 3.4–3.5; docs/algorithm.md §13): between the bitangents, where validity changes, the
// best candidate of a cone is found by sampling and bisection.
#pragma once

#include "candidates/apexes.h"
#include "candidates/search.h"

namespace straightstrip::search {

// Samples apex A (a corner once, for its double cone): the cone's two edges and
// `directions_per_corner` evenly between them, then zooms in on the best. Their areas are
// carried from one to the next within a butterfly window of `carry` (see AreaCarry).
template <Kernel K>
void sample_apex(SearchContext<K>& ctx, const Apex<K>& A, AreaCarry<K>& carry);

}  // namespace straightstrip::search
