// The upper bound U (thesis 3.2, Fig. 3.2, and ch. 4; docs/algorithm.md §3 and, for the convex
// corners, §3.4): the boundary, away from S, of R = {x on one side : d(x, S) ≤ δ}, traced from
// the windows of window propagation (windows.h).
//
// How it is traced. Inside one window w the distance is one closed-form function, so
// {d_w = δ} ∩ w is a segment (linear window: the line parallel to S's line at δ in the
// unfolding) or an arc (vertex window: the circle of radius δ − σ about the pseudo-source).
// A point of that curve lies on U exactly when no other window covering it is closer than
// δ there. Which windows can cover the same point at all? Windows never overlap across the
// boundary ray they share, only where the geodesics from S overlap, that is beyond a
// spherical vertex (reached, or a vertex of S): there the windows left and right of the
// vertex both go on, and the pseudo-source's own windows cover the overlap. So
//  - the windows in a spherical pseudo-source's cone are skipped: for a point x of that cone
//    the path S → v → x is a broken line in the unfolding of the windows beside it, never
//    shorter than their straight path to x (Window::dominated; this is the pruning of
//    windows that are provably not shortest that docs/algorithm.md §3 allows for U alone);
//  - each curve piece is clipped only by the windows of its face that can overlap its own
//    window (Window::overlap_splits; across segments of S, a spherical vertex of S or a joint
//    of a severed S between them), never by its neighbours, so no two structurally equal quantities are ever
//    compared (under the exact kernel such a comparison is an exact-zero test that a deep
//    expression can make unaffordable).
// Straight pieces are exact. Arcs are clipped exactly (their end points are exact
// intersections) and then replaced by their chords, which lie inside R (docs/algorithm.md §3).
//
// Order and connection. Windows are ordered along S (windows.h) in pre-order: a window
// before its children. A piece of window w is placed between w's children by where it starts:
// at w's left ray (or its entry edge) before all of them, at the edge through which child r
// left, after child r's subtree. Consecutive pieces are taken to meet; the tracer checks it in
// double (UpperBoundStats::gaps, 0 in every test) and starts a new component where the mesh
// boundary cuts U.
//
// Boundary completion (thesis ch. 4). Where U stops short of the mesh boundary (the
// boundary runs outward from an end of S and no window covers the corner between S's last
// perpendicular and the boundary), U is continued straight, in the unfolding, along the
// line at distance δ from the line supporting S's end, until the boundary: the first
// boundary point at distance δ from that line. Completion points are flagged.
//
// Convex corners (docs/algorithm.md §3.4, thesis Fig. 3.2 red dots): points of U where R's interior
// angle exceeds π, i.e. where U, walked with R on its right, turns left. At a shared ray
// U is straight (two linear windows: one line) or turns towards R (a chord), so convex
// corners are where the envelope switches from one window to an overlapping one; their
// turn is tested exactly. The admissible double cone there is the set of lines through the
// corner between U's incoming and outgoing directions.
//
// Failure modes, explicit: `reaches_boundary_everywhere` (no window's level curve survives:
// R reaches the mesh boundary all along this side, which is then finished).
#pragma once

#include "kernel/degeneracy.h"
#include "mesh/mesh.h"
#include "mesh/surface_point.h"
#include "windows/windows.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace straightstrip {

// What the tracer records (degeneracy.h).
namespace DegeneracyKind {
// A convex corner of U exactly on a mesh vertex, or exactly on an edge.
inline constexpr DegeneracyKindValue upper_bound_corner_on_vertex{7, "upper_bound_corner_on_vertex"};
inline constexpr DegeneracyKindValue upper_bound_corner_on_edge{8, "upper_bound_corner_on_edge"};
// A line through a point of U tangent to U, so that no cone of candidates opens there. The
// tracer meets it first (U exactly straight where the envelope switches windows: no convex
// corner, so no apex) and the candidate search again (a candidate touching S or U exactly);
// declared with the lower of the two stages, under the name the files have always carried.
inline constexpr DegeneracyKindValue candidate_tangent{9, "candidate_tangent"};
}  // namespace DegeneracyKind

enum class PieceEnd : std::uint8_t {
  window_ray,     // a boundary ray of the piece's window
  face_edge,      // an interior edge of the face (U goes on in the next face)
  mesh_boundary,  // a boundary edge: U ends here (a component ends)
  envelope,       // an overlapping window becomes closer than δ here
  completion,     // the boundary completion starts or ends here
};

template <Kernel K>
struct UpperBoundPiece {
  int face = -1;
  int window = -1;  // −1 for completion pieces
  Vec3<K> a, b;     // ends, in the plane of `face`, in U's order
  PieceEnd end_a = PieceEnd::window_ray, end_b = PieceEnd::window_ray;
  int edge_a = -1, edge_b = -1;  // the halfedge of `face` for face_edge / mesh_boundary ends
  bool chord = false;            // a chord of an arc about the window's pseudo-source
  bool completion = false;
  SurfacePoint<K> point_a, point_b;  // completion pieces: the walk's own points
  // The other linear window whose level line (distance δ) made each end, or −1.
  int level_a = -1, level_b = -1;
  std::vector<std::int32_t> key;  // placement along U (see the file comment)
};

template <Kernel K>
struct UpperBoundPoint {
  SurfacePoint<K> point;
  bool completion = false;
  // Linear windows whose level lines hold the point by construction (its piece's window, and
  // the one whose level line ended that piece there), −1 for none: exactly δ from their
  // segments, developed as those windows are (the tiling carries this into a severed source's
  // level points, LevelPoint below).
  std::array<int, 2> level_windows{-1, -1};
};

template <Kernel K>
struct ConvexCorner {
  SurfacePoint<K> point;   // on U (a face point, or an edge point when exactly on an edge)
  int component = -1;
  int index = -1;          // index of the point in the component's polyline
  int face = -1;           // the face whose plane holds the directions below
  Vec3<K> incoming;        // U's direction arriving at the corner
  Vec3<K> outgoing;        // U's direction leaving it; the cone lies between the two
  double cone_angle = 0;   // R's interior angle − π, in radians (for reports)
};

enum class UpperBoundStatus { found, reaches_boundary_everywhere };

struct UpperBoundStats {
  long pieces = 0;
  long chords = 0;
  long envelope_switches = 0;
  long completion_points = 0;
  long gaps = 0;  // consecutive pieces that do not meet (a tracing bug: 0 in every test)
  long clipped_pairs = 0;  // (piece, overlapping window) pairs tested
};

template <Kernel K>
struct UpperBound {
  UpperBoundStatus status = UpperBoundStatus::found;
  std::vector<std::vector<UpperBoundPiece<K>>> components;      // pieces, in order
  std::vector<std::vector<UpperBoundPoint<K>>> polylines;       // the same, as points
  std::vector<ConvexCorner<K>> convex_corners;
  UpperBoundStats stats;
};

// A point of a severed source that lies, by construction, exactly δ (the strip width) from
// the line of one of the source's own segments, as developed into some face (thesis 3.5): it
// was a point of the upper bound of the curve the source was severed from, on the level line
// of a window of a segment the source keeps (or of one on the same straight run). The
// development is the one the window engine makes: from `face` (where the segment lies) across
// `crossings` (entry halfedges, in order), so a window of the source's propagation reached
// that way has a level line through the point, which the tracer need not prove
// (upper_bound.cpp). The tiling finds these points (tiling/severed_chain.h); a geodesic source
// has none.
struct LevelPoint {
  std::size_t index = 0;    // in the source's points
  std::size_t segment = 0;  // points[segment] to points[segment + 1]
  int face = -1;            // the segment's face
  std::vector<int> crossings;
};

// Traces U for the windows of `windows` (propagated from `source` to `side` up to `delta`;
// the source's joints, if it is severed, are the windows' own: WindowPropagation::joints).
// `level_points`: the source's points known to lie on its strips' level lines.
template <Kernel K>
UpperBound<K> trace_upper_bound(const Mesh<K>& mesh, const WindowPropagation<K>& windows,
                                const Polyline<K>& source, int side, const typename K::FT& delta,
                                DegeneracyLog& log, std::span<const LevelPoint> level_points = {});

// The farthest a completion point of U (§3.3) lies from the mesh boundary, in space (a lower
// bound of the distance on the mesh, in double), or −1 when U has none. Completion points
// farther than δ from S are meant to be within δ of the boundary (thesis Fig. 3.1). Where
// this exceeds δ, the completion does not frame R there (docs/algorithm.md §4.1, the bowl),
// and a failed search says so.
template <Kernel K>
double completion_reach(const Mesh<K>& mesh, const UpperBound<K>& U);

}  // namespace straightstrip
