// The mesh M with exact geometry (docs/algorithm.md §0; thesis 2.3 and ch. 4 on unfoldings).
//
// Mesh<K> is a validated disk (topology.h) plus, for kernel K, everything the geodesic
// stages ask of the polyhedral metric: vertex positions, face normals, the exact per-halfedge
// unfolding map, corner angles as exact unit complexes, and each vertex's total angle Θ(v)
// with its classification (spherical Θ < 2π, flat Θ = 2π, saddle Θ > 2π; exactly, under the
// exact kernel).
//
// Unfolding without coordinates. Laying two faces into one plane is an isometry, so rather
// than building 2D charts (whose coordinates chain square roots face after face) a tangent
// direction D of face f is carried across halfedge h = (a→b) into the twin face g by
//     D' = (D·u/|u|²) u + ((D×u)·n_f) / (|u|² |n_f| |n_g|) · (u × n_g),     u = b − a,
// which keeps the component along the edge and turns the perpendicular one about it (a vector
// pointing back into f comes out pointing away from g, as the unfolded f lies there). The only
// radical is 1/(|n_f||n_g|), a per-halfedge constant computed once from the input rationals
// (`unfold_factor`); on a planar mesh it is rational, so walks on flat meshes stay in Q.
#pragma once

// The two kernels are not this header's: they stay included only while the candidate search,
// the output and the command line get them from here (mesh_instantiations.h is their place).
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "kernel/kernel.h"
#include "kernel/turn.h"
#include "kernel/vector.h"
#include "mesh/raw_mesh.h"
#include "mesh/topology.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace straightstrip {

enum class VertexKind { boundary, spherical, flat, saddle };
std::string_view to_string(VertexKind kind);

struct MeshLoadOptions {
  ValidationOptions validation;
};

template <Kernel K>
class Mesh {
 public:
  using FT = typename K::FT;
  using Rational = typename K::Rational;
  using Point = Vec3<K>;

  Mesh(RawMesh raw, Topology topology);

  // Reads, validates and builds; throws InputError. `notes` receives remarks such as
  // triangulated polygons.
  static Mesh load(const std::string& path, const MeshLoadOptions& options = {},
                   std::vector<std::string>* notes = nullptr);

  const RawMesh& raw() const { return raw_; }
  const Topology& topology() const { return topology_; }
  int num_vertices() const { return topology_.num_vertices(); }
  int num_faces() const { return topology_.num_faces(); }

  // --- connectivity (see Topology) ---
  int source(int h) const { return topology_.source(h); }
  int target(int h) const { return topology_.target(h); }
  int twin(int h) const { return topology_.twin[h]; }
  // The undirected edge of halfedge h, named by the smaller of its two halfedges.
  int edge_key(int h) const {
    const int t = twin(h);
    return t >= 0 ? std::min(h, t) : h;
  }
  static int face_of(int h) { return Topology::face_of(h); }
  static int next(int h) { return Topology::next(h); }
  static int prev(int h) { return Topology::prev(h); }
  int vertex_halfedge(int v) const { return topology_.vertex_halfedge[v]; }
  bool is_boundary_vertex(int v) const { return topology_.is_boundary_vertex(v); }
  const std::array<int, 3>& face(int f) const { return topology_.faces[f]; }
  // The halfedge of face f that starts at vertex v; -1 if v is not a corner of f.
  int halfedge_from(int f, int v) const;
  // The halfedge of face f from a to b, or -1.
  int halfedge_between(int f, int a, int b) const;

  // --- geometry ---
  const Point& point(int v) const { return points_[v]; }
  const std::array<Rational, 3>& rational_point(int v) const { return rational_points_[v]; }
  // The nearest doubles to vertex v's input coordinates, for drawing and double-only
  // estimates (an exact kernel's to_double would round the rationals again on every call).
  std::array<double, 3> point_xyz(int v) const {
    const auto& p = raw_.points[v];
    return {p[0].nearest, p[1].nearest, p[2].nearest};
  }
  const Point& normal(int f) const { return normals_[f]; }              // (p1−p0)×(p2−p0)
  const Rational& normal_norm2(int f) const { return normal_norm2_[f]; }  // |n_f|² = 4·area²
  const Rational& length2(int h) const { return length2_[h]; }          // |target − source|²
  Point edge_vector(int h) const { return point(target(h)) - point(source(h)); }
  // 1 / (|n_f| |n_g|) for interior halfedge h of f with twin in g (see the file comment).
  const FT& unfold_factor(int h) const;
  // The hinge isometry about interior halfedge h: a tangent vector of face(h) as a tangent
  // vector of the twin face once the two are unfolded into one plane. A direction leaving
  // face(h) through h becomes the same geodesic's direction in the twin face. Preserves
  // |D| exactly.
  Point unfold_across(int h, const Point& direction) const;
  // The same isometry for positions: x of face(h)'s plane in the twin face's plane (it fixes
  // the edge's points).
  Point carry_point(int h, const Point& x) const;
  // Whether interior halfedge h joins two faces of one plane (normals of one direction, decided
  // on the input rationals): its isometry is then the identity.
  bool coplanar_hinge(int h) const;

  // The interior angle of face(h) at source(h), from edge h counter-clockwise to the
  // reversed edge prev(h), as an exact unit complex.
  const Turn<K>& corner(int h) const;
  // Θ(v): the sum of v's corner angles (boundary vertices too).
  const Turn<K>& total_turn(int v) const;
  VertexKind kind(int v) const;
  // Whether v's faces all have one normal direction: flat, decided on the input rationals
  // alone (kind() asks it before summing angles).
  bool coplanar_star(int v) const;
  double total_angle(int v) const { return total_turn(v).approx_radians(); }
  double area() const { return area_; }
  // The bounding box's diagonal, in double: the scale of positions (tolerance scales, reach
  // bounds).
  double diagonal() const { return diagonal_; }
  // 1 / |x| for x a Rational squared length, with the kernel's shared radicals.
  FT inverse_length(const Rational& length2) const;

 private:
  RawMesh raw_;
  Topology topology_;
  std::vector<Point> points_;
  std::vector<std::array<Rational, 3>> rational_points_;
  std::vector<Point> normals_;
  std::vector<std::array<Rational, 3>> rational_normals_;
  std::vector<Rational> normal_norm2_;
  std::vector<Rational> length2_;
  // Computed on first use: a radical costs tens of microseconds under the exact kernel,
  // and a walk or a window front touches a small part of a large mesh.
  mutable std::vector<FT> unfold_factor_;
  mutable std::vector<char> have_unfold_factor_;
  mutable std::vector<signed char> coplanar_hinge_;  // −1: not yet decided
  mutable std::vector<Turn<K>> corners_;
  mutable std::vector<char> have_corner_;
  mutable std::vector<Turn<K>> total_turns_;
  mutable std::vector<char> have_total_turn_;
  mutable std::vector<VertexKind> kinds_;
  mutable std::vector<char> have_kind_;
  double area_ = 0;
  double diagonal_ = 0;
};

}  // namespace straightstrip
