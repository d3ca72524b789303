// Candidate neighbours N of a source S (thesis 3.2–3.3, Fig. 3.4; ALGORITHM.md §4): geodesics
// from boundary to boundary that touch the upper bound U and cross neither S nor U.
//
// What is here (an interim search, see the Open note): candidates are traced by the
// straightest walk (walk.h) both ways from
//  - each convex corner of U, in directions of its admissible double cone (the butterfly):
//    the cone's two edges and `directions_per_corner` directions evenly between them;
//  - each straight piece of U, along it (on developable regions N runs along U: on a plane N
//    is U itself).
// Each is validated exactly: no segment of N crosses a segment of S, of U (completion
// included) or of N itself, where "crosses" is a proper crossing inside a common face
// decided by exact orientations (touching is allowed: N must touch U), and every point of N
// but the touching one lies in R (some window of S holds it within δ). Both are needed: a
// geodesic tangent to U where U bends towards S leaves R without crossing U again. The enclosed area
// between S and N is measured face by face (`area_between`, the slow reference the issue
// asks for: faces between the curves are summed whole, the faces the curves cut are clipped
// by the curves' segments, in double), and the valid candidate of largest area wins; ties go
// to the earlier candidate in U's order, then the earlier direction.
//
// Open (issue 5): the butterfly windows of the point-source mode (windows.h) enumerating all
// quasi-geodesics through a corner, with the area carried from window to window in closed
// form (thesis Fig. 3.5), replace the sampled directions; candidates through vertices then
// come from the exit cones instead of the straightest rule only.
#pragma once

#include "kernel/degeneracy.h"
#include "mesh/mesh.h"
#include "mesh/surface_point.h"
#include "upper_bound/upper_bound.h"
#include "windows/windows.h"

#include <optional>
#include <string>
#include <vector>

namespace straightstrip {

struct CandidateOptions {
  int directions_per_corner = 16;
  bool bitangents = true;  // also the geodesics through a corner and another corner or end of U
  int vertices_per_corner = 24;  // and through the nearest vertices the butterfly reaches
  // Bitangents may bend at up to this many interior vertices (within their exit cones) on the
  // way to their target: the butterfly follows quasi-geodesics through that many vertices.
  int max_bends = 1;
  // Bisection steps between two sampled directions of an apex where validity changes.
  // (12 halvings: 1/4096 of the sample spacing, finer than any sweep the tests compare with.)
  int refinement_steps = 12;
};

struct CandidateStats {
  long traced = 0;       // candidate curves traced
  long valid = 0;        // of those, valid
  long rejected_walk = 0;  // the walk failed (crossed itself, hit a refused exact tie, ...)
  long outside_region = 0;  // a point of the candidate lies beyond δ from S
  long not_spanning = 0;    // its ends do not bracket U along the boundary
  double least_excess = -1;  // over candidates leaving R: the smallest max (d − δ)/δ, in double (−1: none)
  long crossing_source = 0, crossing_self = 0, crossing_bound = 0;
  long butterfly_windows = 0;  // point-source windows propagated for bitangents
};

template <Kernel K>
struct Candidate {
  Polyline<K> curve;   // from boundary to boundary, oriented along U (R on its right)
  double area = 0;     // enclosed between S and this curve, on the side
  std::string origin;  // "corner k, direction j" / "straight piece k"
};

// Whether two mesh polylines cross properly inside a common face (exact orientations).
// `same` skips neighbouring segments (a polyline against itself); `shared_a`, `shared_b`
// (point indices, −1 for none) name one point the two share, whose segments are not tested
// against each other (they meet there).
template <Kernel K>
bool polylines_cross(const Mesh<K>& mesh, const Polyline<K>& a, const Polyline<K>& b, bool same = false,
                     long shared_a = -1, long shared_b = -1);

// The area between S and N on `side` (N oriented along U), face by face, in double.
template <Kernel K>
double area_between(const Mesh<K>& mesh, const Polyline<K>& S, const Polyline<K>& N, int side);

// The valid candidate of largest enclosed area, or nullopt when there is none.
// `W`: the windows of S on `side` up to `delta` (U's own): a candidate's points must lie in R.
template <Kernel K>
std::optional<Candidate<K>> best_candidate(const Mesh<K>& mesh, const Polyline<K>& S, const WindowPropagation<K>& W,
                                           const typename K::FT& delta, const UpperBound<K>& U, int side,
                                           DegeneracyLog& log, CandidateStats& stats,
                                           const CandidateOptions& options = {});

}  // namespace straightstrip
