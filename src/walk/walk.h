// The straightest-geodesic walk: the source geodesic S (thesis 3.1; docs/algorithm.md §2), with
// Polthier & Schmies' rule at vertices ("Straightest geodesics on polyhedral surfaces",
// 1998: leave a vertex so that the angles on the left and on the right are equal, θl = θr
// = Θ(v)/2) and straight unfolding across edges (angles to the edge are preserved).
//
// The user's point is snapped to the nearest point of M (exactly: nearest points on
// triangles are rational in the input), the direction projected into the tangent plane of
// the face it points into, and the walk goes both ways until it reaches the boundary. Edge
// crossings, vertex hits and the exit direction at a vertex are all decided by K::sign, so
// under the exact kernel a walk that meets a vertex meets it exactly, and says so to the
// degeneracy log.
#pragma once

#include "kernel/degeneracy.h"
#include "kernel/input_number.h"
#include "mesh/mesh.h"
#include "mesh/surface_point.h"

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

namespace straightstrip {

// What the walk records (degeneracy.h).
namespace DegeneracyKind {
// The snapped user point is a mesh vertex: the walk starts at the vertex.
inline constexpr DegeneracyKindValue user_point_on_vertex{0, "user_point_on_vertex"};
// The snapped user point lies on an edge.
inline constexpr DegeneracyKindValue user_point_on_edge{1, "user_point_on_edge"};
// A walk meets a vertex exactly.
inline constexpr DegeneracyKindValue walk_through_vertex{2, "walk_through_vertex"};
// A walk leaves a vertex along one of its edges.
inline constexpr DegeneracyKindValue walk_along_edge{3, "walk_along_edge"};
}  // namespace DegeneracyKind

// The walk cannot produce a source geodesic for these inputs (it crosses itself, or it
// does not reach the boundary within the step bound). The message says where.
class WalkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The walk met itself: two passes of the curve share a point of one face (or a vertex). The
// crossing point is the intersection of the two passes' segments there, and `walked` holds
// the curve as far as it got (from the end of the backward half through the user point to
// the end of the forward half, whichever halves were walked), in double, for messages and
// for the direction search (direction_search.h).
class SelfCrossing : public WalkError {
 public:
  SelfCrossing(const std::string& what, int in_face, const std::array<double, 3>& at,
               std::array<std::array<double, 3>, 2> first, std::array<std::array<double, 3>, 2> second)
      : WalkError(what), face(in_face), crossing(at), first_pass(first), second_pass(second) {}
  int face;                                          // the face of the crossing (-1 at a vertex)
  std::array<double, 3> crossing;                    // the point both passes go through
  std::array<std::array<double, 3>, 2> first_pass;   // the segment laid first in that face
  std::array<std::array<double, 3>, 2> second_pass;  // the segment that met it
  std::vector<std::array<double, 3>> walked;
};

// How a walk leaves an interior non-flat vertex it meets: by Polthier–Schmies' straightest
// rule, or along the edge of the quasi-geodesic exit cone (docs/algorithm.md §1) that turns it
// most to the right or to the left (candidates that must bend towards S).
enum class VertexRule { straightest, rightmost, leftmost };

struct WalkOptions {
  // Faces entered, summed over both halves, before the walk is declared endless;
  // 0 means 16·faces + 64 (a geodesic that does not cross itself enters a face rarely more
  // than a few times; one that winds forever is caught here).
  long max_steps = 0;
  VertexRule at_vertices = VertexRule::straightest;  // walk_to_boundary only; S is straightest
  // walk_to_boundary only: when ≥ 0, the walk ends on reaching this vertex (one leg of a
  // quasi-geodesic that bends there).
  int stop_vertex = -1;
};

struct WalkStats {
  long steps = 0;
  long edge_crossings = 0;
  long vertices_crossed = 0;

  // Every field once, as f(name, member pointer): the walk file's "stats" (docs/format.md).
  template <class F>
  static void fields(F&& f) {
    f("steps", &WalkStats::steps);
    f("edge_crossings", &WalkStats::edge_crossings);
    f("vertices_crossed", &WalkStats::vertices_crossed);
  }
};

template <Kernel K>
struct SnappedPoint {
  SurfacePoint<K> point;
  double distance = 0;  // from the user's point to M, in mesh units
};

// The point of M nearest to p (the lowest face id on ties), classified as on a vertex, on an
// edge or inside a face.
template <Kernel K>
SnappedPoint<K> snap_to_mesh(const Mesh<K>& mesh, const std::array<InputNumber, 3>& p,
                             DegeneracyLog& log);

// A ray leaving a vertex into one face's corner (closed): `direction` is a tangent vector of
// `face`, of any length.
template <Kernel K>
struct Ray {
  int face = -1;
  Vec3<K> direction;
};

// Polthier–Schmies: the curve arrives at interior vertex v along the ray `back` (pointing
// from v back along the curve); returns the ray that leaves v with equal angles Θ(v)/2 on
// both sides. Flat vertices continue straight.
template <Kernel K>
Ray<K> straightest_exit(const Mesh<K>& mesh, int v, const Ray<K>& back, DegeneracyLog& log);

template <Kernel K>
struct SourceGeodesic {
  Polyline<K> curve;             // from the boundary, through the user point, to the boundary
  std::size_t user_index = 0;    // index of the (snapped) user point in curve.points
  double snap_distance = 0;
  std::array<double, 3> direction{};  // the unit tangent actually used, in double
  int start_face = -1;
  WalkStats stats;
};

// Throws InputError for a direction that vanishes in the tangent plane (or points into no
// face at a vertex) and WalkError for a walk that crosses itself or never ends.
template <Kernel K>
SourceGeodesic<K> trace_source_geodesic(const Mesh<K>& mesh, const std::array<InputNumber, 3>& point,
                                        const std::array<InputNumber, 3>& direction,
                                        DegeneracyLog& log, const WalkOptions& options = {});

// Walks straightest from `start` along `direction` (a tangent vector of `face`, a face holding
// `start`, pointing into it) until the boundary. The polyline begins with `start`. Used for
// the boundary completion of the upper bound and for tracing candidate directions. Throws
// WalkError as trace_source_geodesic does.
template <Kernel K>
Polyline<K> walk_to_boundary(const Mesh<K>& mesh, const SurfacePoint<K>& start, int face, const Vec3<K>& direction,
                             DegeneracyLog& log, const WalkOptions& options = {});

}  // namespace straightstrip
