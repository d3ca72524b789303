// Butterflies (thesis 3.3, Fig. 3.4; docs/algorithm.md §13): each apex's point-source windows
// over its cone, which give the bitangents (the geodesics from the apex through another apex,
// where validity changes as the direction turns) and the quasi-geodesics bending at the
// interior vertices they reach; then each apex group is sampled (sampling.h).
#pragma once

#include "candidates/apexes.h"
#include "candidates/search.h"

#include <vector>

namespace straightstrip::search {

// The faces the butterflies propagate over: those that can hold a candidate (R's, by S's
// windows or its end caps, and those U and S pass through) and one ring of faces round them
// (U's completion runs beyond the windows).
template <Kernel K>
std::vector<char> faces_near_region(const SearchContext<K>& ctx);

// How far a butterfly propagates (see butterfly.cpp).
template <Kernel K>
typename K::FT butterfly_reach(const SearchContext<K>& ctx);

// For each apex in order: its butterfly (propagated, or taken from a filled `cache`), its
// bitangents and curves through vertices, and once its group is complete the group's samples.
// With `cache`, the butterflies are kept there for the next search on the same S, W and U.
template <Kernel K>
void search_butterflies(SearchContext<K>& ctx, const std::vector<Apex<K>>& apexes, ButterflyCache<K>* cache);

}  // namespace straightstrip::search
