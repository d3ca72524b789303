// Window propagation from a source curve S to one side, up to distance δ (thesis 3.2 and
// ch. 4; docs/algorithm.md §3), after Surazhsky, Surazhsky, Kirsanov, Gortler & Hoppe, "Fast exact
// and approximate geodesics on meshes" (2005) and Bommes & Kobbelt, "Accurate computation of
// geodesic distance fields for polygonal curves on triangle meshes" (2007), with the thesis'
// changes:
//  - linear windows (distance = perpendicular distance, in the unfolding, to the line of one
//    segment of S) and vertex windows (distance = σ + Euclidean distance, in the unfolding,
//    from a pseudo-source at distance σ from S);
//  - EVERY interior vertex that a window reaches (inside its closed cone, within δ) splits
//    it, and, unless it is flat, emits a pseudo-source whose window covers the exit cone of
//    quasi-geodesics through it (docs/algorithm.md §1, thesis Fig. 3.3): the directions between
//    the two rays at angle π from the incoming ray. For a saddle that is the gap of width
//    Θ − 2π between the two halves of the split window, for a spherical vertex the overlap
//    of width 2π − Θ. A vertex of S itself emits, on the chosen side, the gap (saddle) or
//    overlap (spherical) between the perpendiculars of its two segments (S is a
//    quasi-geodesic, so θ ≥ π at saddles and θ ≤ π at spherical vertices on both sides);
//  - a severed source (thesis 3.5) turns towards the chosen side at its joints (the indices
//    of its points where two of its geodesic segments meet, given to the propagation): there
//    its two segments' strips overlap, as beyond a spherical vertex, their perpendiculars are
//    two rays, and no pseudo-source is needed (the joint's disc of radius δ lies in their
//    union);
//  - no merging, no discarding for length; a window goes on into the next face while the
//    smallest distance on its exit interval is ≤ δ;
//  - windows carry an order key: sorted by it they run left to right seen from S looking
//    at the chosen side (for side +1 that is along S, for side −1 against it), children of
//    one window in the clockwise order of its face's boundary, so the upper bound can be
//    traced connected and ordered later.
//
// What a window is. Each Window covers a part of ONE face: the part between its two
// boundary rays (ray 0 on the left, ray 1 on the right, looking away from the source) and,
// for a linear window, in front of the source line. Its origin is one of three:
//  - through_edge: it entered `face` through `halfedge` (an edge of `face`) on the exact
//    parameter interval [b0, b1] (from source(halfedge) to target(halfedge)). Ray i starts
//    at the interval's end point p_i, with direction `axis` (linear) or p_i − pseudo-source
//    (vertex). This is the window "on an edge" of the papers;
//  - source_segment: the strip of one segment of S inside the segment's face;
//  - fan_sector: the part, inside one face around a pseudo-source vertex, of its cone;
//  - point_sector: a point source's cone inside the point's face (point-source mode).
//
// Exactness (docs/exactness.md). Interval ends are exact edge parameters and the
// boundary rays are rebuilt from them in each face, so ray geometry never chains. What
// must be carried from face to face is the source: the source line (a point on it and its
// normal `axis`) or the pseudo-source point, kept in 3D in the plane of the current face
// and carried across edge e by the exact hinge isometry, x ↦ s + unfold_across(e, x − s)
// with s = source(e) (mesh.h). That is one linear map per face crossed (the composition of
// unfoldings that the geometry needs anyway), never a 2D chart per window. A pseudo-source
// sector starts from the vertex's own exact position, so its chain starts afresh. All
// decisions (which edges a window leaves through, whether a vertex is inside or exactly on
// a boundary ray, whether a distance is ≤ δ) are signs of polynomials in these data,
// decided by K::sign; "≤ δ" is tested on squares for vertex windows, so no square root is
// taken for a decision. The exact kernel therefore decides every predicate exactly; the
// distances it reports are exact real numbers (σ + sqrt(...)), and on a flat mesh with an
// axis-rational S they stay rational. The double kernel uses DoubleKernel's tolerance.
//
// Degeneracies (appendix A, docs/algorithm.md §8), all to the DegeneracyLog:
//  - window_edge_through_vertex: a vertex exactly on a boundary ray of a window (or a
//    pseudo-source cone boundary exactly along a mesh edge). Decision: the vertex is taken
//    as reached (closed cones); the two windows sharing that ray then both reach it, and the
//    second pseudo-source from the same face, direction and distance (or along the same ray,
//    one id, from the face across it) is not emitted again.
//  - zero_width_window: a pseudo-source cone of width zero (a vertex that is flat only up
//    to the double kernel's tolerance, or a vertex of S with θ = π on the chosen side).
//    Decision: no window is emitted.
// Windows that merely touch an edge in one point (interval of length zero from clipping), or
// whose boundary ray runs along the edge (the far face would hold the ray only), are not
// windows and are not recorded: the neighbours sharing that point or ray cover it.
//
// Known limits, written down: boundary vertices emit no pseudo-source (thesis ch. 4: the
// upper bound is completed along the boundary instead), so shortest paths that bend round a
// reflex boundary vertex are not represented; spherical vertices with Θ ≤ π are refused
// (UnsupportedVertex with the vertex id), as are cones that would wrap more than once round a
// vertex.
// Under the exact kernel an exact tie between two windows' distances (as at a
// pseudo-source itself) costs a full exact-zero test in distance().
#pragma once

#include "kernel/degeneracy.h"
#include "mesh/mesh.h"
#include "mesh/surface_point.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace straightstrip {

// What the window propagation records (the file comment says when and what is decided).
namespace DegeneracyKind {
inline constexpr DegeneracyKindValue window_edge_through_vertex{5, "window_edge_through_vertex"};
inline constexpr DegeneracyKindValue zero_width_window{6, "zero_width_window"};
}  // namespace DegeneracyKind

// A vertex this implementation does not handle (the known limits above: a spherical vertex of
// total angle at most π, a cone wrapping more than once round a vertex), named by id: a limit
// met by this input, not an internal error.
class UnsupportedVertex : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class WindowKind { linear, vertex };
enum class WindowOrigin { source_segment, through_edge, fan_sector, point_sector };

template <Kernel K>
struct Window {
  using FT = typename K::FT;
  int id = -1;
  int parent = -1;                // the window it was propagated or split from; −1 for S's strips
  WindowKind kind = WindowKind::linear;
  WindowOrigin origin = WindowOrigin::through_edge;
  int face = -1;                  // the face this window covers part of
  int halfedge = -1;              // through_edge: the entry halfedge, an edge of `face`
  FT b0{0}, b1{0};                // through_edge: parameter interval on `halfedge`, b0 < b1
  Vec3<K> base[2];                // boundary rays: start points ...
  Vec3<K> dir[2];                 // ... and directions, tangent to `face`
  // Source, in the plane of `face` (unfolded):
  Vec3<K> source_point;           // linear: a point of the source line; vertex: the pseudo-source
  Vec3<K> axis;                   // linear: normal of the source line towards the side, |axis| = 1/inv_norm
  FT inv_norm{0};                 // linear
  FT sigma{0};                    // vertex: distance from S to the pseudo-source
  int pseudo_source = -1;         // vertex: the pseudo-source's mesh vertex id
  int source_event = -1;          // vertex: its index in pseudo_sources()
  int segment = -1;               // the segment of S this window descends from (a fan at
                                  // S's point j: j, the segment after it)
  std::vector<std::int32_t> order;  // order key (lexicographic), see the file comment
  // The rank each edge of `face` got among this window's children (−1: not a candidate
  // exit), so that a later stage can place a piece of this window between its children.
  std::array<std::int32_t, 3> edge_rank{-1, -1, -1};
  // In the cone of a spherical pseudo-source (a reached spherical vertex, or a spherical
  // vertex of S): its distances are never smaller than those of the windows beside it
  // (see upper_bound.h), so the upper bound skips it; quasi-geodesics keep it.
  bool dominated = false;
  // Identities of the boundary rays as lines: two windows whose rays have one id lie on one
  // line (e.g. the shared boundary of neighbours, however each computed it). A later stage
  // uses them so as never to compare a line with itself (an exact-zero test).
  std::array<std::int64_t, 2> ray_id{-1, -1};
  // Corners of `face` (bit k: face(face)[k]) lying exactly on ray 0 and ray 1, as decided
  // during propagation: two of them mean the ray runs along that edge.
  std::array<std::uint8_t, 2> ray_vertices{0, 0};
  // The mesh vertex each boundary ray starts at (its base point is exactly that vertex), or −1.
  std::array<int, 2> ray_start{-1, -1};
  // Point-source mode: the interior vertices its geodesics pass through (bend at) since the
  // point.
  std::int32_t bends = 0;
};


struct WindowStats {
  long windows_created = 0;
  long splits = 0;          // windows that reached a vertex inside their cone (and so split)
  long pseudo_sources = 0;  // pseudo-sources emitted (vertices of S included)
  long spherical_splits = 0;  // splits at spherical vertices (where windows start to overlap)
  long faces_visited = 0;   // window-in-face steps
  std::size_t peak_windows = 0;  // largest number of windows waiting to be propagated
};

// The point-source mode (thesis 3.2, Fig. 3.4: the butterfly search): every geodesic leaving
// `point` (inside `face`, or inside one of its edges: `on_edge`) in a direction of the cone from `left` clockwise to
// `right` (tangent vectors of `face`, the cone narrower than π), followed as quasi-geodesics
// through interior vertices (docs/algorithm.md §1) and ended at the boundary. Its windows are
// vertex windows with σ = 0 at the point; in each the geodesics are straight lines from the
// (unfolded) point, so a later stage can ask which of them cross an edge or touch a point.
template <Kernel K>
struct PointSource {
  int face = -1;
  Vec3<K> point;
  Vec3<K> left, right;
  // When set, windows cross only into the faces marked here (a caller that needs geodesics
  // within a region only, such as the candidates within R, saves the rest of the mesh).
  const std::vector<char>* faces = nullptr;
  // When ≥ 0, vertices reached after this many bends are recorded as pseudo-sources but emit
  // no exit cone: the quasi-geodesics through more vertices are not followed. (Every vertex's
  // cone multiplies the windows, so an unbounded butterfly grows exponentially with its reach.)
  int max_bends = -1;
  // The halfedge of `face` holding `point` when it lies inside one of the face's edges rather
  // than strictly inside the face (an end of S or of U on the boundary); −1 otherwise. The
  // cone must open into the face; that edge is then not crossed (it meets the cone only at
  // the point, which the exact kernel could not afford to confirm).
  int on_edge = -1;
};

template <Kernel K>
struct PseudoSource {
  using FT = typename K::FT;
  int vertex = -1;
  FT sigma{0};
  int window = -1;  // the window that reached it (−1 for a vertex of S)
  VertexKind kind = VertexKind::flat;
  // Reached along an edge of another pseudo-source's cone: the path to it then runs through
  // that pseudo-source (`window` reached that one, not this vertex).
  bool along_edge = false;
};

template <Kernel K>
class WindowPropagation {
 public:
  using FT = typename K::FT;

  // Propagates from S to `side` (+1 = left of S's direction, −1 = right) up to distance
  // `delta`. S is a polyline of the mesh whose consecutive points share a face (as
  // trace_source_geodesic makes it) and which is a quasi-geodesic at its interior vertices.
  // `joints`: for a severed S (thesis 3.5), the indices of its points where two of its
  // geodesic segments meet, increasing; empty for a geodesic.
  WindowPropagation(const Mesh<K>& mesh, const Polyline<K>& source, int side, const FT& delta,
                    DegeneracyLog& log, WindowStats& stats, std::span<const std::size_t> joints = {});
  // Point-source mode: geodesics of the cone up to length `reach` (they end at the boundary
  // sooner on any mesh whose diameter is below it).
  WindowPropagation(const Mesh<K>& mesh, const PointSource<K>& source, const FT& reach, DegeneracyLog& log,
                    WindowStats& stats);

  const std::vector<Window<K>>& windows() const { return windows_; }
  std::span<const int> windows_in_face(int f) const {
    const auto at = static_cast<size_t>(f);
    return {face_windows_.data() + face_start_[at], static_cast<size_t>(face_start_[at + 1] - face_start_[at])};
  }
  const std::vector<PseudoSource<K>>& pseudo_sources() const { return pseudo_sources_; }
  // The joints of the source the windows were propagated from (empty for a geodesic or a
  // point source): later stages ask source_bends_at with them.
  const std::vector<std::size_t>& joints() const { return joints_; }
  // Window ids sorted by order key.
  std::vector<int> ordered() const;
  // The order keys of the spherical vertices reached (and of S's spherical vertices), sorted.
  // Windows overlap only beyond such a vertex, and the ones left of it with the ones right of
  // it: two windows can overlap only if one of these keys lies between theirs.
  const std::vector<std::vector<std::int32_t>>& spherical_split_keys() const { return spherical_keys_; }
  // The same for every non-flat vertex: windows of one source (segment line or pseudo-source)
  // with no such key between theirs unfold alike, so have one distance function.
  const std::vector<std::vector<std::int32_t>>& non_flat_keys() const { return non_flat_keys_; }

  // d(x, S) for a point x of face f (exact position in f's plane) on the chosen side: the
  // smallest distance over the windows covering x; nullopt when none does (x is farther
  // than about δ, or on the other side). Exact under the exact kernel.
  std::optional<FT> distance(int face, const Vec3<K>& x) const;
  std::optional<FT> distance(const SurfacePoint<K>& p) const;
  // Whether window w covers x (closed).
  bool covers(const Window<K>& w, const Vec3<K>& x) const;
  FT window_distance(const Window<K>& w, const Vec3<K>& x) const;

 private:
  struct Impl;
  friend struct Impl;
  const Mesh<K>* mesh_;
  std::vector<Window<K>> windows_;
  void index_by_face();
  std::vector<int> face_start_;    // windows_in_face(f) is face_windows_[face_start_[f], face_start_[f + 1])
  std::vector<int> face_windows_;
  std::vector<PseudoSource<K>> pseudo_sources_;
  std::vector<std::size_t> joints_;
  std::vector<std::vector<std::int32_t>> spherical_keys_;
  std::vector<std::vector<std::int32_t>> non_flat_keys_;
};

// Whether source S turns at its interior point j, so that its two segments there lie on two
// lines: at a non-flat interior vertex, or at one of the `joints` of a severed S.
// Straight runs of S (the stretches between such points) share one source line.
template <Kernel K>
bool source_bends_at(const Mesh<K>& mesh, const Polyline<K>& S, std::span<const std::size_t> joints, size_t j) {
  if (j == 0 || j + 1 >= S.points.size()) return false;
  const SurfacePoint<K>& X = S.points[j];
  if (X.kind == PointKind::vertex && !mesh.is_boundary_vertex(X.vertex) && mesh.kind(X.vertex) != VertexKind::flat)
    return true;
  return std::binary_search(joints.begin(), joints.end(), j);
}

template <Kernel K>
WindowPropagation<K> propagate_from_source(const Mesh<K>& mesh, const Polyline<K>& source, int side,
                                           const typename K::FT& delta, DegeneracyLog& log,
                                           WindowStats& stats, std::span<const std::size_t> joints = {}) {
  return WindowPropagation<K>(mesh, source, side, delta, log, stats, joints);
}

}  // namespace straightstrip
