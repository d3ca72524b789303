// Which faces hold a point of the mesh (docs/format.md's three shapes): the face itself, the one
// or two faces of an edge, or every face round a vertex. Curves of the pipeline are
// polylines whose consecutive points share a face; these say which.
#pragma once

#include "mesh/mesh.h"
#include "mesh/surface_point.h"

#include <algorithm>
#include <array>
#include <initializer_list>
#include <vector>

namespace straightstrip {

// The faces of one point, in the order incident_faces lists them. Curves ask this of every
// pair of consecutive points, so it lives on the stack: a vertex's fan spills to the heap only
// past kInline faces.
class FaceList {
 public:
  static constexpr size_t kInline = 12;
  FaceList() = default;
  FaceList(std::initializer_list<int> faces) {
    for (int f : faces) push_back(f);
  }
  void push_back(int f) {
    if (size_ < kInline) inline_[size_] = f;
    else {
      if (size_ == kInline) spill_.assign(inline_.begin(), inline_.end());
      spill_.push_back(f);
    }
    ++size_;
  }
  const int* begin() const { return size_ > kInline ? spill_.data() : inline_.data(); }
  const int* end() const { return begin() + size_; }
  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  int operator[](size_t i) const { return begin()[i]; }
  int front() const { return *begin(); }
  bool contains(int f) const { return std::find(begin(), end(), f) != end(); }
  operator std::vector<int>() const { return {begin(), end()}; }  // for callers that keep the list
  friend bool operator==(const FaceList& a, const FaceList& b) { return std::equal(a.begin(), a.end(), b.begin(), b.end()); }

 private:
  std::array<int, kInline> inline_{};
  std::vector<int> spill_;
  size_t size_ = 0;
};

template <Kernel K>
FaceList incident_faces(const Mesh<K>& mesh, const SurfacePoint<K>& p) {
  if (p.kind == PointKind::face) return {p.face};
  if (p.kind == PointKind::edge) {
    FaceList r{Mesh<K>::face_of(p.halfedge)};
    if (mesh.twin(p.halfedge) >= 0) r.push_back(Mesh<K>::face_of(mesh.twin(p.halfedge)));
    return r;
  }
  FaceList r;
  const int start = mesh.vertex_halfedge(p.vertex);
  for (int h = start;;) {
    r.push_back(Mesh<K>::face_of(h));
    h = mesh.topology().ccw_around_source(h);
    if (h < 0 || h == start) break;
  }
  return r;
}

// Does face f hold point p (is f among incident_faces(p))? A vertex's faces are those it is a
// corner of, since every vertex is one fan (mesh/topology.h).
template <Kernel K>
bool face_holds(const Mesh<K>& mesh, int f, const SurfacePoint<K>& p) {
  if (p.kind == PointKind::face) return p.face == f;
  if (p.kind == PointKind::edge)
    return Mesh<K>::face_of(p.halfedge) == f || (mesh.twin(p.halfedge) >= 0 && Mesh<K>::face_of(mesh.twin(p.halfedge)) == f);
  const auto& corners = mesh.face(f);
  return corners[0] == p.vertex || corners[1] == p.vertex || corners[2] == p.vertex;
}

// The faces holding both points (one, or two when the segment between them runs along an
// edge), in p's order; empty when they share none.
template <Kernel K>
FaceList common_faces(const Mesh<K>& mesh, const SurfacePoint<K>& p, const SurfacePoint<K>& q) {
  FaceList common;
  for (int f : incident_faces(mesh, p))
    if (face_holds(mesh, f, q)) common.push_back(f);
  return common;
}

// x, a point of face f, as a point inside f with its barycentric coordinates over f's corners
// (exact orientations), whatever its true shape.
template <Kernel K>
SurfacePoint<K> point_of_face(const Mesh<K>& mesh, int f, const Vec3<K>& x) {
  SurfacePoint<K> p;
  p.kind = PointKind::face;
  p.face = f;
  p.xyz = x;
  const auto& tri = mesh.face(f);
  const typename K::FT inv = typename K::FT(1) / K::from_rational(mesh.normal_norm2(f));
  for (int q = 0; q < 3; ++q)
    p.bary[static_cast<size_t>(q)] =
        orientation_value<K>(mesh.point(tri[(q + 1) % 3]), mesh.point(tri[(q + 2) % 3]), x, mesh.normal(f)) * inv;
  return p;
}

// x, a point of face f, in its docs/format.md shape: a vertex of f or a point of one of its edges
// when its barycentric coordinates say so, else a point inside f. Consecutive points of a
// curve share every face they both touch only when each has its true shape: a point on an
// edge labelled as inside one face shares nothing with the face across the edge, and a
// face-by-face area then leaks through it. A zero the kernel cannot afford to prove
// (UndecidableSign) leaves the point inside f.
template <Kernel K>
SurfacePoint<K> locate_in_face(const Mesh<K>& mesh, int f, const Vec3<K>& x) {
  SurfacePoint<K> p = point_of_face(mesh, f, x);
  const auto& tri = mesh.face(f);
  try {
    int zeros = 0, zero_corner = -1, other_corner = -1;
    for (int q = 0; q < 3; ++q) {
      if (K::sign(p.bary[static_cast<size_t>(q)], 1.0) == Sign::zero) {
        ++zeros;
        zero_corner = q;
      } else {
        other_corner = q;
      }
    }
    if (zeros == 2) {
      p.kind = PointKind::vertex;
      p.vertex = tri[static_cast<size_t>(other_corner)];
      p.xyz = mesh.point(p.vertex);
    } else if (zeros == 1) {
      // Corner q's coordinate is zero on the opposite edge, from corner q+1 to corner q+2,
      // where x = (1 − t)·corner(q+1) + t·corner(q+2) with t corner q+2's coordinate.
      p.kind = PointKind::edge;
      p.halfedge = mesh.halfedge_between(f, tri[static_cast<size_t>((zero_corner + 1) % 3)],
                                         tri[static_cast<size_t>((zero_corner + 2) % 3)]);
      p.t = p.bary[static_cast<size_t>((zero_corner + 2) % 3)];
    }
  } catch (const UndecidableSign&) {
  }
  return p;
}

}  // namespace straightstrip
