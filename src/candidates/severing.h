// Severing (thesis 3.5; docs/algorithm.md §5): a candidate that crosses S is cut at its first
// crossing with S on each side of where it touches U, and the piece kept bounds the strip
// together with the part of S it cuts off.
#pragma once

#include "candidates/candidates.h"

#include <array>
#include <map>
#include <optional>

namespace straightstrip::search {

// Where candidate c first crosses S, going out from its point `from` towards its end (step
// +1) or its start (step −1): c's segment (its far end is the cut), S's segment holding the
// cut (`s_segment`, as Candidate::on_source and the tiling's chain read it), the S point whose
// segments the cut touches (`s_point`, for the crossing tests), and the crossing point. S
// crosses c inside a face, or where S runs along an edge that c crosses, or at a vertex of S
// that c passes through from one side of S to the other.
template <Kernel K>
struct SourceCrossing {
  size_t segment = 0;
  long s_segment = -1;
  long s_point = -1;
  SurfacePoint<K> point;
};

// Where S passes through vertices and runs along edges (a segment whose two points share two
// faces lies along the edge between them), for the crossings of severing that are not inside
// a face.
struct SourcePassages {
  std::map<int, long> vertex_point;  // interior vertex of S -> its index in S
  std::map<int, long> edge_segment;  // Mesh::edge_key of an edge S runs along -> S's segment
};

template <Kernel K>
SourcePassages source_passages(const Mesh<K>& mesh, const Polyline<K>& S);

// Whether a curve through interior vertex v, from neighbour point a to neighbour point b,
// crosses the curve through v from s0 to s1 (rather than touching it or running along it).
template <Kernel K>
bool crosses_at_vertex(const Mesh<K>& mesh, int v, const SurfacePoint<K>& a, const SurfacePoint<K>& b,
                       const SurfacePoint<K>& s0, const SurfacePoint<K>& s1);

template <Kernel K>
std::optional<SourceCrossing<K>> first_source_crossing(const Mesh<K>& mesh, const Polyline<K>& c, size_t from,
                                                       int step, const Polyline<K>& S,
                                                       const std::map<int, std::vector<int>>& by_face,
                                                       const SourcePassages& passages, int side);

// The part of S a severed piece `c` cuts off (its ends on S at segments `on_source`), which
// with c bounds the region whose area the piece encloses.
template <Kernel K>
Polyline<K> cut_off_source(const Polyline<K>& S, const Candidate<K>& c, int side);
// The indices in S of the cut-off part's first and last points.
template <Kernel K>
std::array<size_t, 2> cut_off_range(const Polyline<K>& S, const Candidate<K>& c, int side);

}  // namespace straightstrip::search
