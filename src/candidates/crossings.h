// Crossings between mesh polylines (thesis 3.2, Fig. 3.4: a neighbour N crosses neither S, nor
// U, nor itself): a proper crossing inside a common face, decided by exact orientations, so
// that touching (N must touch U) is never taken for crossing.
#pragma once

#include "candidates/candidates.h"

#include <array>
#include <map>
#include <optional>
#include <vector>

namespace straightstrip::search {

// Whether segments pq and rs of face f cross at a point inside both.
template <Kernel K>
bool cross_properly(const Mesh<K>& mesh, int f, const SurfacePoint<K>& p, const SurfacePoint<K>& q,
                    const SurfacePoint<K>& r, const SurfacePoint<K>& s);

// Segment i of a polyline and the faces holding it: the index a candidate is tested against
// (S and U are tested many times, their index is built once per search).
template <Kernel K>
std::map<int, std::vector<int>> segments_by_face(const Mesh<K>& mesh, const Polyline<K>& p);

// Where a polyline first crosses another: its segment and the face holding the crossing.
struct CrossingPlace {
  long segment = -1;
  int face = -1;
};

// The first crossing of a with b (a's segments in order, then the faces holding each), with
// b's segments indexed by face; `same` and `shared` as for polylines_cross.
template <Kernel K>
std::optional<CrossingPlace> first_crossing(const Mesh<K>& mesh, const Polyline<K>& a, const Polyline<K>& b,
                                            const std::map<int, std::vector<int>>& by_face, bool same,
                                            const std::vector<std::array<long, 2>>& shared);

}  // namespace straightstrip::search
