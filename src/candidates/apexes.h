// The apexes of the candidate search (thesis 3.3, Fig. 3.4; docs/algorithm.md §13): the points
// a neighbour can pass through or end at, each with the cone of walking directions it may
// leave in — U's convex corners, U's ends on the boundary, S's ends.
#pragma once

#include "candidates/candidates.h"

#include <string>
#include <vector>

namespace straightstrip::search {

// An apex is one of:
//  - a convex corner of U, both halves of its double cone (N passes through it);
//  - an end of U on the boundary, from U's direction turned towards R to the boundary edge
//    (N starts or ends there, touching U at its end: where the surface spreads geodesics
//    apart, as in a saddle valley, a geodesic tangent to U inside leaves R, and the best
//    neighbour touches U only at its ends);
//  - an end of S, from S's direction turned towards R to the boundary edge (N shares S's
//    end: on a hemisphere the only non-crossing great arcs share their poles, thesis
//    Fig. 2.2).
template <Kernel K>
struct Apex {
  SurfacePoint<K> point;
  int face = -1;
  Vec3<K> u, v;      // the cone's edges (walking directions in `face`)
  int to_n = +1;     // N's direction is to_n × the walking direction
  int ways = 0;      // consider()'s: 0 through, +1 N starts here, −1 N ends here
  int component = -1, index = -1;  // on U, for the crossing test (−1: not on U)
  bool corner = false;
  int group = 0;       // the point's: a corner's two halves share it
  bool target = true;  // a target for the others' bitangents (a corner's first half only)
  std::string name;
};

// The apexes in the search's order: corners in U's order, then U's ends, then S's ends.
template <Kernel K>
std::vector<Apex<K>> collect_apexes(const Mesh<K>& mesh, const Polyline<K>& S, const UpperBound<K>& U, int side);

}  // namespace straightstrip::search
