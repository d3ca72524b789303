// Candidate neighbours N of a source S (thesis 3.2–3.3, Fig. 3.4; docs/algorithm.md §4):
// geodesics from boundary to boundary that touch the upper bound U and cross neither S nor U.
//
// Candidates pass through *apexes* (apexes.h), the points a neighbour can pass through or end
// at: U's convex corners (both halves of the butterfly, Fig. 3.4), U's ends on the boundary
// (where surfaces spreading geodesics apart leave the best neighbour touching U only there)
// and S's ends (on a hemisphere neighbours share S's poles, Fig. 2.2). At each apex its cone
// is sampled, then zoomed in on the best direction (sampling.h); its point-source windows
// (butterfly.h: restricted to the faces near R, bending at most `max_bends` times at vertices
// within their exit cones) give the bitangents, the curves through another apex. Along
// straight runs of U a candidate runs along U (on a plane N is U itself).
// Each is validated exactly (validity.h; docs/algorithm.md §11): no segment of N crosses a
// segment of S, of U (completion included) or of N itself, where "crosses" is a proper
// crossing inside a common face decided by exact orientations (crossings.h; touching is
// allowed: N must touch U), every point of N but the touching one lies in R (region.h: some
// window of S, or of S's end caps, holds it within δ), and N's ends lie on the boundary
// between S's ends and U's ends. The enclosed area between S and N (area.h; docs/algorithm.md
// §12): for an apex's sampled directions, carried within its butterfly's windows (thesis 3.3,
// Fig. 3.5: two curves in one window differ by the triangle between their ends and the
// unfolded apex), and otherwise measured face by face (`area_between`, the slow reference:
// faces between the curves are summed whole, the faces the curves cut are clipped by the
// curves' segments, in double). The valid candidate of largest area wins; ties go to the
// earlier candidate in the search order (apexes: corners in U's order, then U's ends, then
// S's ends; for each, bitangents, then its samples; straight runs of U last).
//
// Severing (thesis 3.5; severing.h), when asked for: a candidate crossing S is cut at its
// first crossing with S on each side of where it touches U; the piece kept must still touch
// U, lie in R, cross neither U nor itself, and end on S or on the boundary between S's end
// and U's end on that side. Its area (between it and the part of S it cuts off) is summed face by face.
//
// Open: areas carried for the bitangents too and across adjacent windows and butterflies
// (each window's first candidate is still summed), and the butterfly's quasi-geodesics
// through any number of vertices.
#pragma once

#include "kernel/degeneracy.h"
#include "mesh/mesh.h"
#include "mesh/surface_point.h"
#include "upper_bound/upper_bound.h"
#include "windows/windows.h"

#include <array>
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
  // Also sum every carried area face by face and record the difference (tests).
  bool verify_carried_areas = false;
  // Severing (thesis 3.5; docs/algorithm.md §5): also admit geodesic segments with one or both
  // ends on S. A candidate that crosses S is cut where it first crosses S on each side of its
  // touching point; the tiling asks for these only when a search without them found nothing.
  bool sever = false;
  // A severed piece holds every point of the part of S it cuts off within δ, not only the
  // corners there (docs/algorithm.md §5.1): between corners that part is a geodesic, which can
  // run farther than δ from a piece crossing it. The severed search asks it again with this
  // on only when its winner fails it; the fallback (cross_pieces.h) always.
  bool hold_cut_off_part = false;
  // ... every point of it as a corner is held (§11.11), with none of §5.1's admissions by the
  // piece's ends or the boundary walk: the fallback's choice (docs/algorithm.md §4.3).
  bool hold_cut_off_part_strictly = false;
  // Trace the bending variant of every direction even where it is the straightest one (the
  // search counts such a twin without tracing it, search.cpp): tests compare the two ways.
  bool trace_every_twin = false;
};

struct CandidateStats {
  long traced = 0;       // candidate curves traced
  long valid = 0;        // of those, valid
  long rejected_walk = 0;  // the walk failed (crossed itself, hit a refused exact tie, ...)
  long outside_region = 0;  // a point of the candidate lies beyond δ from S
  long not_spanning = 0;    // its ends do not bracket U along the boundary
  // Over candidates leaving R: the smallest (d − δ)/δ, in double, at the point found beyond R
  // (−1: none).
  double least_excess = -1;
  long crossing_source = 0, crossing_self = 0, crossing_bound = 0;
  long cut_at_source = 0;      // severing: candidates cut where they cross S
  long area_escaped = 0;       // refused: the face-by-face area escaped R (validity.h, area_escapes)
  long missed_joint = 0;       // refused: a joint of a severed S farther than δ (validity.h, misses_joint)
  long lowered = 0;            // traced again through a lowered apex (lowered_apex.h)
  long butterfly_windows = 0;  // point-source windows propagated for bitangents
  long areas_summed = 0;        // enclosed areas summed face by face (area_between)
  long areas_carried = 0;       // ... and carried within a butterfly window (thesis Fig. 3.5)
  double carried_area_error = 0;  // with verify_carried_areas: the largest relative difference

  // Every counter (the long fields) once, as f(member pointer): a search that counts a curve
  // again without tracing it again (search.cpp, a direction's twin trace) adds each one's
  // increase. least_excess and carried_area_error are extremes, which a repeat leaves alone.
  template <class F>
  static void counters(F&& f) {
    for (long CandidateStats::*m :
         {&CandidateStats::traced, &CandidateStats::valid, &CandidateStats::rejected_walk,
          &CandidateStats::outside_region, &CandidateStats::not_spanning, &CandidateStats::crossing_source,
          &CandidateStats::crossing_self, &CandidateStats::crossing_bound, &CandidateStats::cut_at_source,
          &CandidateStats::area_escaped, &CandidateStats::missed_joint, &CandidateStats::lowered,
          &CandidateStats::butterfly_windows, &CandidateStats::areas_summed, &CandidateStats::areas_carried})
      f(m);
  }
};

template <Kernel K>
struct Candidate {
  Polyline<K> curve;   // from boundary to boundary, oriented along U (R on its right)
  double area = 0;     // enclosed between S and this curve, on the side
  std::string origin;  // "corner k, direction j" / "straight piece k"
  // Severed (CandidateOptions::sever): the segment of S holding the curve's first and last
  // point, when that end lies on S (where the two cross: inside a face, on an edge S runs
  // along, or at a vertex of S, which counts as held by the segment the tiling's chain keeps)
  // instead of on the mesh boundary; −1 for an end on the boundary.
  std::array<long, 2> on_source{-1, -1};
};

// Whether two mesh polylines cross properly inside a common face (exact orientations).
// `same` skips neighbouring segments (a polyline against itself); `shared` names points the
// two share (index in a, index in b), whose segments are not tested against each other
// (they meet there).
template <Kernel K>
bool polylines_cross(const Mesh<K>& mesh, const Polyline<K>& a, const Polyline<K>& b, bool same = false,
                     const std::vector<std::array<long, 2>>& shared = {});

// The area between S and N on `side` (N oriented along U), face by face, in double.
template <Kernel K>
double area_between(const Mesh<K>& mesh, const Polyline<K>& S, const Polyline<K>& N, int side);

// The butterflies of one search (one per apex, in the search's apex order; nullopt where the
// propagation was refused), kept for a second search on the same S, W and U: the severed
// search (tiling.h) asks for the same butterflies, whose propagation is a large part of a
// search under the exact kernel.
template <Kernel K>
struct ButterflyCache {
  bool filled = false;
  std::vector<std::optional<WindowPropagation<K>>> fly;
};

// The valid candidate of largest enclosed area, or nullopt when there is none.
// `W`: the windows of S on `side` up to `delta` (U's own): a candidate's points must lie in R.
// `cache`: when given, filled by the first search and reused by the next (same S, W, U).
template <Kernel K>
std::optional<Candidate<K>> best_candidate(const Mesh<K>& mesh, const Polyline<K>& S, const WindowPropagation<K>& W,
                                           const typename K::FT& delta, const UpperBound<K>& U, int side,
                                           DegeneracyLog& log, CandidateStats& stats,
                                           const CandidateOptions& options = {}, ButterflyCache<K>* cache = nullptr);

}  // namespace straightstrip
