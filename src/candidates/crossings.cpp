// Crossings between mesh polylines (thesis 3.2, Fig. 3.4): proper crossings inside a common
// face by exact orientations; collinear triples the mesh makes so are zeros without arithmetic.
#include "candidates/crossings.h"

#include "kernel/predicates.h"
#include "mesh/incidence.h"

#include <cstdlib>

namespace straightstrip {
namespace search {
namespace {

// Whether points a, b, c of face f lie on one line of f by construction: two are one vertex,
// or all three lie on one edge of f (a vertex of the edge, or a point on it). Such triples
// are common where curves pass the mesh's vertices and run along or cross the edges another
// curve runs along; their orientation is an exact zero the exact kernel would otherwise
// decide only in its square-root field, at many times the cost of a nonzero sign.
template <Kernel K>
bool collinear_by_construction(const Mesh<K>& mesh, int f, const SurfacePoint<K>& a, const SurfacePoint<K>& b,
                               const SurfacePoint<K>& c) {
  auto same = [](const SurfacePoint<K>& x, const SurfacePoint<K>& y) {
    if (x.kind == PointKind::vertex && y.kind == PointKind::vertex) return x.vertex == y.vertex;
    return same_point(x.xyz, y.xyz);
  };
  if (same(a, b) || same(b, c) || same(a, c)) return true;
  const auto& t = mesh.face(f);
  for (int e = 0; e < 3; ++e) {
    const int u = t[e], w = t[(e + 1) % 3];
    auto on_edge = [&](const SurfacePoint<K>& x) {
      if (x.kind == PointKind::vertex) return x.vertex == u || x.vertex == w;
      if (x.kind != PointKind::edge) return false;
      const int s = mesh.source(x.halfedge), d = mesh.target(x.halfedge);
      return (s == u && d == w) || (s == w && d == u);
    };
    if (on_edge(a) && on_edge(b) && on_edge(c)) return true;
  }
  return false;
}

template <Kernel K>
Sign orient(const Mesh<K>& mesh, int f, const SurfacePoint<K>& A, const SurfacePoint<K>& B, const SurfacePoint<K>& C) {
  if (collinear_by_construction(mesh, f, A, B, C)) return Sign::zero;
  return orientation<K>(A.xyz, B.xyz, C.xyz, mesh.normal(f));
}

}  // namespace

template <Kernel K>
bool cross_properly(const Mesh<K>& mesh, int f, const SurfacePoint<K>& p, const SurfacePoint<K>& q,
                    const SurfacePoint<K>& r, const SurfacePoint<K>& s) {
  const Sign o1 = orient(mesh, f, p, q, r), o2 = orient(mesh, f, p, q, s);
  if (o1 == Sign::zero || o2 == Sign::zero || o1 == o2) return false;
  const Sign o3 = orient(mesh, f, r, s, p), o4 = orient(mesh, f, r, s, q);
  return o3 != Sign::zero && o4 != Sign::zero && o3 != o4;
}

template <Kernel K>
std::map<int, std::vector<int>> segments_by_face(const Mesh<K>& mesh, const Polyline<K>& p) {
  std::map<int, std::vector<int>> out;
  for (size_t i = 0; i + 1 < p.points.size(); ++i)
    for (int f : common_faces(mesh, p.points[i], p.points[i + 1])) out[f].push_back(static_cast<int>(i));
  return out;
}

template <Kernel K>
std::optional<CrossingPlace> first_crossing(const Mesh<K>& mesh, const Polyline<K>& a, const Polyline<K>& b,
                                            const std::map<int, std::vector<int>>& by_face, bool same,
                                            const std::vector<std::array<long, 2>>& shared) {
  auto at = [](long i, long point) { return i == point || i + 1 == point; };
  auto meet = [&](long i, long j) {
    for (const auto& s : shared)
      if (at(i, s[0]) && at(j, s[1])) return true;
    return false;
  };
  for (size_t i = 0; i + 1 < a.points.size(); ++i) {
    for (int f : common_faces(mesh, a.points[i], a.points[i + 1])) {
      const auto it = by_face.find(f);
      if (it == by_face.end()) continue;
      const SurfacePoint<K>& p = a.points[i];
      const SurfacePoint<K>& q = a.points[i + 1];
      for (int j : it->second) {
        if (same && std::abs(static_cast<long>(j) - static_cast<long>(i)) <= 1) continue;
        if (meet(static_cast<long>(i), j)) continue;
        const SurfacePoint<K>& r = b.points[static_cast<size_t>(j)];
        const SurfacePoint<K>& s = b.points[static_cast<size_t>(j) + 1];
        if (cross_properly(mesh, f, p, q, r, s)) return CrossingPlace{static_cast<long>(i), f};
      }
    }
  }
  return std::nullopt;
}

#define STRAIGHTSTRIP_INSTANTIATE_CROSSINGS(K)                                                                      \
  template bool cross_properly<K>(const Mesh<K>&, int, const SurfacePoint<K>&, const SurfacePoint<K>&,             \
                                  const SurfacePoint<K>&, const SurfacePoint<K>&);                                 \
  template std::map<int, std::vector<int>> segments_by_face<K>(const Mesh<K>&, const Polyline<K>&);               \
  template std::optional<CrossingPlace> first_crossing<K>(const Mesh<K>&, const Polyline<K>&, const Polyline<K>&, \
                                                          const std::map<int, std::vector<int>>&, bool,           \
                                                          const std::vector<std::array<long, 2>>&);
STRAIGHTSTRIP_INSTANTIATE_CROSSINGS(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_CROSSINGS(ExactKernel)
#undef STRAIGHTSTRIP_INSTANTIATE_CROSSINGS

}  // namespace search

template <Kernel K>
bool polylines_cross(const Mesh<K>& mesh, const Polyline<K>& a, const Polyline<K>& b, bool same,
                     const std::vector<std::array<long, 2>>& shared) {
  return search::first_crossing(mesh, a, b, search::segments_by_face(mesh, b), same, shared).has_value();
}

template bool polylines_cross<DoubleKernel>(const Mesh<DoubleKernel>&, const Polyline<DoubleKernel>&,
                                            const Polyline<DoubleKernel>&, bool,
                                            const std::vector<std::array<long, 2>>&);
template bool polylines_cross<ExactKernel>(const Mesh<ExactKernel>&, const Polyline<ExactKernel>&,
                                           const Polyline<ExactKernel>&, bool, const std::vector<std::array<long, 2>>&);

}  // namespace straightstrip
