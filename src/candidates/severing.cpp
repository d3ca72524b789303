// Severing (thesis 3.5; docs/algorithm.md §5): the first crossing of a candidate with S on
// each side of its touching point, inside a face, along an edge S runs on, or at a vertex of S,
// and the part of S a severed piece cuts off.
#include "candidates/severing.h"

#include "candidates/crossings.h"
#include "kernel/predicates.h"
#include "mesh/incidence.h"

#include <algorithm>

namespace straightstrip::search {
namespace {

// The parameter t of a crossing along a candidate's segment lies in [0, 1]: the scale of the
// difference of two such parameters (the double kernel's tolerance is relative to it).
constexpr double kSegmentParameterScale = 1.0;

}  // namespace

template <Kernel K>
SourcePassages source_passages(const Mesh<K>& mesh, const Polyline<K>& S) {
  SourcePassages out;
  const long n = static_cast<long>(S.points.size());
  for (long j = 1; j + 1 < n; ++j)
    if (S.points[static_cast<size_t>(j)].kind == PointKind::vertex) out.vertex_point[S.points[static_cast<size_t>(j)].vertex] = j;
  for (long j = 0; j + 1 < n; ++j) {
    const auto faces = common_faces(mesh, S.points[static_cast<size_t>(j)], S.points[static_cast<size_t>(j) + 1]);
    if (faces.size() != 2) continue;
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * faces[0] + i, t = mesh.twin(h);
      if (t >= 0 && Mesh<K>::face_of(t) == faces[1]) out.edge_segment[mesh.edge_key(h)] = j;
    }
  }
  return out;
}

// Whether a curve through interior vertex v, from neighbour point a to neighbour point b,
// crosses the curve through v from s0 to s1 (rather than touching it or running along it):
// a and b lie strictly on opposite sides, the sides being the two arcs of the cyclic order of
// directions round v between s1 and s0. The order is the star's faces counter-clockwise, and
// within one face the orientation of two directions; a direction along an edge belongs to the
// face that edge starts (counter-clockwise).
template <Kernel K>
bool crosses_at_vertex(const Mesh<K>& mesh, int v, const SurfacePoint<K>& a, const SurfacePoint<K>& b,
                       const SurfacePoint<K>& s0, const SurfacePoint<K>& s1) {
  if (mesh.is_boundary_vertex(v)) return false;
  std::vector<int> star;  // outgoing halfedges of v, counter-clockwise
  for (int h = mesh.vertex_halfedge(v);;) {
    star.push_back(h);
    h = mesh.topology().ccw_around_source(h);
    if (h < 0 || h == star.front()) break;
  }
  const int n = static_cast<int>(star.size());
  struct Place {
    int face_rank = -1;
    bool on_start_edge = false;  // along the star edge starting face_rank
    Vec3<K> dir;
  };
  auto place = [&](const SurfacePoint<K>& x) {
    Place P;
    P.dir = x.xyz - mesh.point(v);
    int w = -1;
    if (x.kind == PointKind::vertex) w = x.vertex;
    if (x.kind == PointKind::edge && (mesh.source(x.halfedge) == v || mesh.target(x.halfedge) == v))
      w = mesh.source(x.halfedge) == v ? mesh.target(x.halfedge) : mesh.source(x.halfedge);
    for (int r = 0; r < n; ++r) {
      if (w >= 0 && mesh.target(star[static_cast<size_t>(r)]) == w) {
        P.face_rank = r;
        P.on_start_edge = true;
        return P;
      }
    }
    const std::vector<int> faces = incident_faces(mesh, x);
    for (int r = 0; r < n && P.face_rank < 0; ++r)
      if (std::find(faces.begin(), faces.end(), Mesh<K>::face_of(star[static_cast<size_t>(r)])) != faces.end()) P.face_rank = r;
    return P;
  };
  const Place A = place(a), B = place(b), S0 = place(s0), S1 = place(s1);
  if (A.face_rank < 0 || B.face_rank < 0 || S0.face_rank < 0 || S1.face_rank < 0) return false;
  // The sign of the turn from direction x to direction y in face r (positive: y is
  // counter-clockwise of x); zero for one ray.
  auto turn = [&](const Place& x, const Place& y) {
    if (x.on_start_edge && y.on_start_edge) return Sign::zero;
    if (x.on_start_edge) return Sign::positive;
    if (y.on_start_edge) return Sign::negative;
    const Vec3<K>& nf = mesh.normal(Mesh<K>::face_of(star[static_cast<size_t>(x.face_rank)]));
    return turn_sign<K>(x.dir, y.dir, nf);
  };
  // Position counter-clockwise from s1: the face rank from s1's, a direction in s1's face
  // clockwise of s1 coming last; −1 for s1's own ray.
  auto rank_from_s1 = [&](const Place& x) {
    int r = ((x.face_rank - S1.face_rank) % n + n) % n;
    if (r == 0) {
      const Sign t = turn(S1, x);
      if (t == Sign::zero) return -1;
      if (t == Sign::negative) r = n;
    }
    return r;
  };
  // Strictly counter-clockwise of s1 and clockwise of s0: on S's left at v. nullopt: on S.
  auto left = [&](const Place& x) -> std::optional<bool> {
    const int rx = rank_from_s1(x), r0 = rank_from_s1(S0);
    if (rx < 0) return std::nullopt;
    if (rx != r0) return rx < r0;
    const Sign t = turn(x, S0);
    if (t == Sign::zero) return std::nullopt;
    return t == Sign::positive;
  };
  const auto la = left(A), lb = left(B);
  return la && lb && *la != *lb;
}

template <Kernel K>
std::optional<SourceCrossing<K>> first_source_crossing(const Mesh<K>& mesh, const Polyline<K>& c, size_t from,
                                                       int step, const Polyline<K>& S,
                                                       const std::map<int, std::vector<int>>& by_face,
                                                       const SourcePassages& passages, int side) {
  using FT = typename K::FT;
  const long n = static_cast<long>(c.points.size());
  for (long i = step > 0 ? static_cast<long>(from) : static_cast<long>(from) - 1; i >= 0 && i + 1 < n; i += step) {
    const Vec3<K>& p = c.points[static_cast<size_t>(i)].xyz;
    const Vec3<K>& q = c.points[static_cast<size_t>(i) + 1].xyz;
    std::optional<SourceCrossing<K>> first;
    FT first_t{0};
    for (int f : common_faces(mesh, c.points[static_cast<size_t>(i)], c.points[static_cast<size_t>(i) + 1])) {
      const auto it = by_face.find(f);
      if (it == by_face.end()) continue;
      const Vec3<K>& nf = mesh.normal(f);
      for (int j : it->second) {
        const Vec3<K>& r = S.points[static_cast<size_t>(j)].xyz;
        const Vec3<K>& s = S.points[static_cast<size_t>(j) + 1].xyz;
        if (!cross_properly(mesh, f, c.points[static_cast<size_t>(i)], c.points[static_cast<size_t>(i) + 1],
                            S.points[static_cast<size_t>(j)], S.points[static_cast<size_t>(j) + 1]))
          continue;
        const FT v3 = orientation_value<K>(r, s, p, nf), v4 = orientation_value<K>(r, s, q, nf);
        const FT t = v3 / (v3 - v4);  // along c's segment from p
        // The first crossing going out: the smallest t walking p → q, the largest walking back.
        if (first) {
          const Sign later = K::sign(t - first_t, kSegmentParameterScale);
          if ((step > 0 && later != Sign::negative) || (step < 0 && later != Sign::positive)) continue;
        }
        first = SourceCrossing<K>{static_cast<size_t>(i), j, j, point_of_face(mesh, f, p + t * (q - p))};
        first_t = t;
      }
    }
    if (first) return first;
    // The segment's far end, if c passes there from one side of S to the other.
    const long k = step > 0 ? i + 1 : i;
    if (k == 0 || k + 1 >= n) continue;
    const SurfacePoint<K>& x = c.points[static_cast<size_t>(k)];
    const SurfacePoint<K>& before = c.points[static_cast<size_t>(k) - 1];
    const SurfacePoint<K>& after = c.points[static_cast<size_t>(k) + 1];
    if (x.kind == PointKind::edge) {
      // c crosses the edge here (a straightest walk passes an edge point from one face to
      // the other); S runs along it if one of S's segments joins two points of the edge.
      const auto it = passages.edge_segment.find(mesh.edge_key(x.halfedge));
      if (it == passages.edge_segment.end()) continue;
      const long j = it->second;
      const Vec3<K>& r = S.points[static_cast<size_t>(j)].xyz;
      const Vec3<K>& s = S.points[static_cast<size_t>(j) + 1].xyz;
      const Vec3<K> xr = x.xyz - r, sx = s - x.xyz;
      if (K::sign(dot<K>(xr, sx), xr.approx_norm() * sx.approx_norm()) != Sign::positive) continue;
      if (common_faces(mesh, before, x) == common_faces(mesh, x, after)) continue;
      return SourceCrossing<K>{static_cast<size_t>(i), j, j, x};
    }
    if (x.kind == PointKind::vertex) {
      const auto it = passages.vertex_point.find(x.vertex);
      if (it == passages.vertex_point.end()) continue;
      const long j = it->second;
      if (!crosses_at_vertex(mesh, x.vertex, before, after, S.points[static_cast<size_t>(j) - 1],
                             S.points[static_cast<size_t>(j) + 1]))
        continue;
      // The vertex is S's point j: it ends S's segment j − 1 and starts segment j. The tiling's
      // chain keeps S up to the segment holding the cut nearer S's start, and from the one after
      // the segment holding the cut nearer S's end; c runs with S on side +1, against it on −1.
      const bool nearer_start = (step < 0) == (side > 0);
      return SourceCrossing<K>{static_cast<size_t>(i), nearer_start ? j - 1 : j, j, x};
    }
  }
  return std::nullopt;
}

template <Kernel K>
std::array<size_t, 2> cut_off_range(const Polyline<K>& S, const Candidate<K>& c, int side) {
  // S from the segment holding the piece's end nearer S's start to the one holding its end
  // nearer S's end (the piece runs along U: with S for side +1, against it for side −1).
  const long first_end = side > 0 ? c.on_source[0] : c.on_source[1];
  const long last_end = side > 0 ? c.on_source[1] : c.on_source[0];
  size_t from = first_end >= 0 ? static_cast<size_t>(first_end) : 0;
  size_t to = last_end >= 0 ? static_cast<size_t>(last_end) + 1 : S.points.size() - 1;
  // A piece cut at a vertex of S ends at S's point, not inside a segment: the cut-off part
  // of S starts or stops there (the segment beyond lies outside the region).
  const SurfacePoint<K>& start_end = side > 0 ? c.curve.points.front() : c.curve.points.back();
  const SurfacePoint<K>& finish_end = side > 0 ? c.curve.points.back() : c.curve.points.front();
  auto at_vertex = [](const SurfacePoint<K>& x, const SurfacePoint<K>& y) {
    return x.kind == PointKind::vertex && y.kind == PointKind::vertex && x.vertex == y.vertex;
  };
  if (first_end >= 0 && at_vertex(start_end, S.points[from + 1])) ++from;
  if (last_end >= 0 && at_vertex(finish_end, S.points[to - 1]) && to - 1 > from) --to;
  return {from, to};
}

template <Kernel K>
Polyline<K> cut_off_source(const Polyline<K>& S, const Candidate<K>& c, int side) {
  const auto [from, to] = cut_off_range(S, c, side);
  Polyline<K> cut_off;
  cut_off.points.assign(S.points.begin() + static_cast<long>(from), S.points.begin() + static_cast<long>(to) + 1);
  return cut_off;
}

#define STRAIGHTSTRIP_INSTANTIATE_SEVERING(K)                                                                      \
  template SourcePassages source_passages<K>(const Mesh<K>&, const Polyline<K>&);                                 \
  template bool crosses_at_vertex<K>(const Mesh<K>&, int, const SurfacePoint<K>&, const SurfacePoint<K>&,         \
                                     const SurfacePoint<K>&, const SurfacePoint<K>&);                             \
  template std::optional<SourceCrossing<K>> first_source_crossing<K>(                                              \
      const Mesh<K>&, const Polyline<K>&, size_t, int, const Polyline<K>&, const std::map<int, std::vector<int>>&, \
      const SourcePassages&, int);                                                                                  \
  template std::array<size_t, 2> cut_off_range<K>(const Polyline<K>&, const Candidate<K>&, int);                 \
  template Polyline<K> cut_off_source<K>(const Polyline<K>&, const Candidate<K>&, int);
STRAIGHTSTRIP_INSTANTIATE_SEVERING(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_SEVERING(ExactKernel)
#undef STRAIGHTSTRIP_INSTANTIATE_SEVERING

}  // namespace straightstrip::search
