// The region R a neighbour must lie in (thesis 3.2, Fig. 3.1, 3.4): the points within δ of S
// on the side, by S's windows or by the end caps beyond S's end perpendiculars, and the
// boundary arc between S's ends that frames R, on which a neighbour's ends must lie.
#pragma once

#include "candidates/candidates.h"

#include <optional>
#include <vector>

namespace straightstrip::search {

// Positions along the boundary loop are loop index + edge parameter, in double (under both
// kernels: see docs/exactness.md). Two positions this close (in edges) are one point reached
// by two computations, as where a neighbour shares S's end after a walk in double.
constexpr double kLoopRounding = 1e-9;

// The boundary arc between S's ends that holds U's ends, starting at `from`, and U's ends on
// it (one frame per search: it depends on S and U only).
struct SpanFrame {
  double from = 0, span = 0, u0 = 0, u1 = 0;  // u0, u1: U's first and last end, from `from`
  bool u_order = false;                       // U's first end comes first from `from`
};

// S's end (0: start, 1: end) inside a boundary edge: its face, the direction walking from it
// along S, the boundary edge's direction on R's side (side +1: R is left of S) and the turn
// from the one to the other (+1 counter-clockwise).
template <Kernel K>
struct SourceEnd {
  SurfacePoint<K> point;
  int face = -1;
  Vec3<K> dir, edge;
  int turn = 0;
};

// nullopt for an end at a vertex, or an S too short to have a direction there.
template <Kernel K>
std::optional<SourceEnd<K>> source_end(const Mesh<K>& mesh, const Polyline<K>& S, int side, int end);

template <Kernel K>
struct Region {
  const WindowPropagation<K>* W = nullptr;  // S's windows on the side, up to δ
  const typename K::FT* delta = nullptr;
  std::vector<int> loop_index;  // halfedge -> its index in the boundary loop (−1: interior)
  double loop_length = 0;
  std::optional<double> s0, s1;      // S's ends on the loop
  std::optional<SpanFrame> frame;    // nullopt: S or U has an end off the boundary
  // Point-source windows from S's ends over the cone from the end's perpendicular on R's
  // side to the boundary edge, reaching δ: R's part beyond S's end perpendiculars, where S
  // meets the boundary obliquely.
  std::vector<WindowPropagation<K>> caps;
};

template <Kernel K>
Region<K> frame_region(const Mesh<K>& mesh, const Polyline<K>& S, const WindowPropagation<K>& W,
                       const typename K::FT& delta, const UpperBound<K>& U, int side);

// A point's position along the boundary loop; nullopt off the boundary.
template <Kernel K>
std::optional<double> loop_position(const Mesh<K>& mesh, const Region<K>& R, const SurfacePoint<K>& p);

// Along the loop from a to b; a point rounding before a counts as at a, not a whole loop
// ahead.
double forward_along_loop(double loop_length, double a, double b);

// Whether y is not shown to lie outside R: some window of S or of a cap holds it within δ, or
// none holds it at all and it lies within δ of the boundary. `beyond`, when given and y is not
// in R: (d − δ)/δ in double at y by the nearest window covering it (left as it was when none
// does), for the failure message.
template <Kernel K>
bool in_region(const Mesh<K>& mesh, const Region<K>& R, const SurfacePoint<K>& y, double* beyond = nullptr);

}  // namespace straightstrip::search
