#include "candidates/candidates.h"

#include "candidates/degeneracy_kinds.h"

#include "mesh/incidence.h"
#include "walk/walk.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <new>
#include <numbers>
#include <queue>

namespace straightstrip {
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
  const Vec3<K>& a = A.xyz;
  const Vec3<K>& b = B.xyz;
  const Vec3<K>& c = C.xyz;
  const Vec3<K>& n = mesh.normal(f);
  return K::sign(orientation_value<K>(a, b, c, n), (b - a).approx_norm() * (c - a).approx_norm() * n.approx_norm());
}

// Whether segments pq and rs of face f cross at a point inside both (exact orientations).
template <Kernel K>
bool cross_properly(const Mesh<K>& mesh, int f, const SurfacePoint<K>& p, const SurfacePoint<K>& q,
                    const SurfacePoint<K>& r, const SurfacePoint<K>& s) {
  const Sign o1 = orient(mesh, f, p, q, r), o2 = orient(mesh, f, p, q, s);
  if (o1 == Sign::zero || o2 == Sign::zero || o1 == o2) return false;
  const Sign o3 = orient(mesh, f, r, s, p), o4 = orient(mesh, f, r, s, q);
  return o3 != Sign::zero && o4 != Sign::zero && o3 != o4;
}

// Segment i of a polyline and the faces holding it.
template <Kernel K>
std::map<int, std::vector<int>> segments_by_face(const Mesh<K>& mesh, const Polyline<K>& p) {
  std::map<int, std::vector<int>> out;
  for (size_t i = 0; i + 1 < p.points.size(); ++i)
    for (int f : common_faces(mesh, p.points[i], p.points[i + 1])) out[f].push_back(static_cast<int>(i));
  return out;
}

// --- the reference area, in double -------------------------------------------------------------
struct P2 {
  double x, y;
};
double cross2(P2 a, P2 b) { return a.x * b.y - a.y * b.x; }

// Face f's chart: its first corner at the origin, the first edge along x.
struct Chart {
  std::array<double, 3> o, ex, ey;
  P2 map(const std::array<double, 3>& p) const {
    const double d[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
    return {d[0] * ex[0] + d[1] * ex[1] + d[2] * ex[2], d[0] * ey[0] + d[1] * ey[1] + d[2] * ey[2]};
  }
};
template <Kernel K>
Chart chart_of(const Mesh<K>& mesh, int f) {
  const auto& t = mesh.face(f);
  const auto a = mesh.point_xyz(t[0]), b = mesh.point_xyz(t[1]), c = mesh.point_xyz(t[2]);
  std::array<double, 3> ex{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double l = std::sqrt(ex[0] * ex[0] + ex[1] * ex[1] + ex[2] * ex[2]);
  for (double& v : ex) v /= l;
  std::array<double, 3> w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double dw = w[0] * ex[0] + w[1] * ex[1] + w[2] * ex[2];
  std::array<double, 3> ey{w[0] - dw * ex[0], w[1] - dw * ex[1], w[2] - dw * ex[2]};
  const double m = std::sqrt(ey[0] * ey[0] + ey[1] * ey[1] + ey[2] * ey[2]);
  for (double& v : ey) v /= m;
  return {a, ex, ey};
}

// Keeps the part of polygon `poly` left of the directed line a→b.
std::vector<P2> clip_left(const std::vector<P2>& poly, P2 a, P2 b) {
  std::vector<P2> out;
  const P2 d{b.x - a.x, b.y - a.y};
  auto side = [&](P2 p) { return cross2(d, {p.x - a.x, p.y - a.y}); };
  for (size_t i = 0; i < poly.size(); ++i) {
    const P2 p = poly[i], q = poly[(i + 1) % poly.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) {
      const double t = sp / (sp - sq);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  return out;
}
double polygon_area(const std::vector<P2>& poly) {
  double a = 0;
  for (size_t i = 0; i < poly.size(); ++i) a += cross2(poly[i], poly[(i + 1) % poly.size()]);
  return std::abs(a) / 2;
}

}  // namespace

namespace {

// polylines_cross with b's segments already indexed by face (a candidate is tested against S
// and U many times: their index is built once).
template <Kernel K>
bool polylines_cross_indexed(const Mesh<K>& mesh, const Polyline<K>& a, const Polyline<K>& b,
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
        if (cross_properly(mesh, f, p, q, r, s)) return true;
      }
    }
  }
  return false;
}

// Severing (thesis 3.5): where candidate c first crosses S, going out from its point `from`
// towards its end (step +1) or its start (step −1): c's segment (its far end is the cut),
// S's segment holding the cut (`s_segment`, as Candidate::on_source and the tiling's chain
// read it), the S point whose segments the cut touches (`s_point`, for the crossing tests),
// and the crossing point. S crosses c inside a face, or where S runs along an edge that c
// crosses, or at a vertex of S that c passes through from one side of S to the other.
template <Kernel K>
struct SourceCrossing {
  size_t segment = 0;
  long s_segment = -1;
  long s_point = -1;
  SurfacePoint<K> point;
};

// Where S passes through vertices and runs along edges (a segment whose two points share two
// faces lies along the edge between them), for the crossings of severing that are not inside
// a face.
struct SourcePassages {
  std::map<int, long> vertex_point;  // interior vertex of S -> its index in S
  std::map<int, long> edge_segment;  // Mesh::edge_key of an edge S runs along -> S's segment
};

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
    return K::sign(dot<K>(cross<K>(x.dir, y.dir), nf), x.dir.approx_norm() * y.dir.approx_norm() * nf.approx_norm());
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
          const Sign later = K::sign(t - first_t, 1.0);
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

}  // namespace

template <Kernel K>
bool polylines_cross(const Mesh<K>& mesh, const Polyline<K>& a, const Polyline<K>& b, bool same,
                     const std::vector<std::array<long, 2>>& shared) {
  return polylines_cross_indexed(mesh, a, b, segments_by_face(mesh, b), same, shared);
}

// Flood fill over faces from S's side: faces not touched by S or N count whole, faces they
// pass through are clipped by their segments (S keeps the side, N keeps its right, the side
// towards S). An edge is crossed by the fill only where its middle lies in the region.
template <Kernel K>
double area_between(const Mesh<K>& mesh, const Polyline<K>& S, const Polyline<K>& N, int side) {
  struct Cut {
    std::array<double, 3> a, b;  // a directed segment; the region lies on its left
  };
  std::vector<std::vector<Cut>> cuts(static_cast<size_t>(mesh.num_faces()));
  auto add = [&](const Polyline<K>& c, bool keep_left) {
    for (size_t i = 0; i + 1 < c.points.size(); ++i) {
      const auto a = c.points[i].xyz.to_double(), b = c.points[i + 1].xyz.to_double();
      for (int f : common_faces(mesh, c.points[i], c.points[i + 1]))
        cuts[static_cast<size_t>(f)].push_back(keep_left ? Cut{a, b} : Cut{b, a});
    }
  };
  add(S, side > 0);
  add(N, false);
  auto piece = [&](int f, const Chart& ch) {
    const auto& t = mesh.face(f);
    std::vector<P2> poly;
    for (int v : t) poly.push_back(ch.map(mesh.point_xyz(v)));
    for (const Cut& c : cuts[static_cast<size_t>(f)]) {
      const P2 a = ch.map(c.a), b = ch.map(c.b);
      if (std::hypot(b.x - a.x, b.y - a.y) < 1e-15) continue;
      poly = clip_left(poly, a, b);
      if (poly.empty()) break;
    }
    return poly;
  };
  std::vector<char> seen(static_cast<size_t>(mesh.num_faces()), 0);
  std::queue<int> todo;
  for (size_t i = 0; i + 1 < S.points.size(); ++i)
    for (int f : common_faces(mesh, S.points[i], S.points[i + 1]))
      if (!seen[static_cast<size_t>(f)]) seen[static_cast<size_t>(f)] = 1, todo.push(f);
  double area = 0;
  while (!todo.empty()) {
    const int f = todo.front();
    todo.pop();
    const Chart ch = chart_of(mesh, f);
    const std::vector<P2> poly = piece(f, ch);
    area += polygon_area(poly);
    if (poly.empty()) continue;
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * f + i;
      const int g = mesh.twin(h);
      if (g < 0 || seen[static_cast<size_t>(Mesh<K>::face_of(g))]) continue;
      // Does some stretch of the edge lie in the piece? (Clip the edge by the cuts.)
      const P2 ea = ch.map(mesh.point_xyz(mesh.source(h))), eb = ch.map(mesh.point_xyz(mesh.target(h)));
      double lo = 0, hi = 1;
      for (const Cut& c : cuts[static_cast<size_t>(f)]) {
        const P2 p = ch.map(c.a), q = ch.map(c.b);
        const P2 d{q.x - p.x, q.y - p.y};
        const double sa = cross2(d, {ea.x - p.x, ea.y - p.y}), sb = cross2(d, {eb.x - p.x, eb.y - p.y});
        if (sa < 0 && sb < 0) hi = -1;
        else if (sa < 0) lo = std::max(lo, sa / (sa - sb));
        else if (sb < 0) hi = std::min(hi, sa / (sa - sb));
      }
      if (hi - lo <= 1e-9) continue;
      seen[static_cast<size_t>(Mesh<K>::face_of(g))] = 1;
      todo.push(Mesh<K>::face_of(g));
    }
  }
  return area;
}

// Double kernel only: consecutive points of a candidate closer than this (relative to the
// mesh's diagonal) mean a curve grazing a vertex. It is ten times DoubleKernel::kRelativeZero,
// the resolution of the walk's side tests, and below the checker's "one location" η (1e-9 of
// the diagonal) times ten, so a curve the checker would call repeated is refused here first.
constexpr double kGrazingDistance = 1e-8;

// Areas are sums in double over the faces between two curves (both kernels: the area is a
// measurement, not a decision). One curve reached from two apexes (a bitangent from either
// end), or two candidates of equal area, differ only by that rounding, some 1e-15 relative
// over a few thousand faces; a candidate must beat the best so far by more than this to
// replace it, so ties go to the earlier candidate under both kernels alike.
constexpr double kAreaTie = 1e-12;

template <Kernel K>
std::optional<Candidate<K>> best_candidate(const Mesh<K>& mesh, const Polyline<K>& S, const WindowPropagation<K>& W,
                                           const typename K::FT& delta, const UpperBound<K>& U, int side,
                                           DegeneracyLog& log, CandidateStats& stats,
                                           const CandidateOptions& options, ButterflyCache<K>* cache) {
  std::vector<int> boundary_edges;
  for (int h = 0; h < 3 * mesh.num_faces(); ++h)
    if (mesh.twin(h) < 0) boundary_edges.push_back(h);
  // Positions along the boundary loop (loop index + edge parameter, in double) of curve ends.
  const auto& loop = mesh.topology().boundary_loop;
  std::vector<int> loop_index(static_cast<size_t>(3 * mesh.num_faces()), -1);
  for (size_t i = 0; i < loop.size(); ++i) loop_index[static_cast<size_t>(loop[i])] = static_cast<int>(i);
  const double loop_length = static_cast<double>(loop.size());
  auto loop_position = [&](const SurfacePoint<K>& p) -> std::optional<double> {
    if (p.kind == PointKind::edge && mesh.twin(p.halfedge) < 0)
      return loop_index[static_cast<size_t>(p.halfedge)] + K::to_double(p.t);
    if (p.kind == PointKind::vertex && mesh.is_boundary_vertex(p.vertex))
      return static_cast<double>(loop_index[static_cast<size_t>(mesh.vertex_halfedge(p.vertex))]);
    return std::nullopt;
  };
  // Along the loop from a to b; a point a rounding before a (a neighbour ending at S's end,
  // reached by a walk in double) counts as at a, not a whole loop ahead.
  auto forward = [&](double a, double b) {
    const double f = std::fmod(b - a + 2 * loop_length, loop_length);
    return f > loop_length - 1e-9 ? 0.0 : f;
  };
  // A neighbour spans the side as U does: its ends lie on the boundary arc between S's ends
  // that holds U's ends, in U's order, and outside U's ends (a curve from U's end to a nearby
  // boundary point would cut a corner off instead of bounding a strip).
  const auto s0 = loop_position(S.points.front()), s1 = loop_position(S.points.back());
  std::optional<double> ue0, ue1;
  if (!U.polylines.empty()) {
    ue0 = loop_position(U.polylines.front().front().point);
    ue1 = loop_position(U.polylines.back().back().point);
  }
  // A severed candidate's end on S (`on_source`) is not on the boundary: only its other end
  // is placed, beyond U's end on its own side.
  // The boundary arc between S's ends that holds U's ends, from `from`, and U's ends on it
  // (one frame per search: it depends on S and U only). Positions are loop index + edge
  // parameter in double: 1e-9 of an edge is rounding, as where a neighbour shares S's end.
  struct SpanFrame {
    double from = 0, span = 0, u0 = 0, u1 = 0;  // u0, u1: U's first and last end, from `from`
    bool u_order = false;                       // U's first end comes first from `from`
  };
  std::optional<SpanFrame> frame;
  if (s0 && s1 && ue0 && ue1) {
    const bool arc_a = forward(*s0, *ue0) <= forward(*s0, *s1) && forward(*s0, *ue1) <= forward(*s0, *s1);
    SpanFrame F;
    F.from = arc_a ? *s0 : *s1;
    F.span = forward(F.from, arc_a ? *s1 : *s0) + 1e-9;
    F.u0 = forward(F.from, *ue0);
    F.u1 = forward(F.from, *ue1);
    F.u_order = F.u0 < F.u1;
    frame = F;
  }
  // Each end on the boundary lies on that arc, beyond U's end on its side: the boundary
  // between an end of U and the neighbour's end there lies beyond U, farther than δ from S,
  // so it must not fall inside the strip. An unsevered neighbour's ends also come in U's
  // order; a severed one's end on S (`on_source`) is not placed.
  auto spans = [&](const Polyline<K>& c, const std::array<long, 2>& on_source) {
    if (!s0 || !s1) return true;  // not decidable here: the checker decides
    // U's ends off the boundary: U closes on itself (round a pocket that a severed chain
    // nearly encloses), so only a piece with both ends on S can bound the next strip.
    if (!frame) return on_source[0] >= 0 && on_source[1] >= 0;
    const SpanFrame& F = *frame;
    std::array<double, 2> at{0, 0};
    for (int e = 0; e < 2; ++e) {
      if (on_source[static_cast<size_t>(e)] >= 0) continue;
      const auto n = loop_position(e == 0 ? c.points.front() : c.points.back());
      if (!n) return false;
      at[static_cast<size_t>(e)] = forward(F.from, *n);
      if (at[static_cast<size_t>(e)] > F.span) return false;
    }
    if (on_source[0] < 0 && on_source[1] < 0 && (at[0] < at[1]) != F.u_order) return false;
    for (int e = 0; e < 2; ++e) {
      if (on_source[static_cast<size_t>(e)] >= 0) continue;
      const double u = e == 0 ? F.u0 : F.u1;
      const bool towards_from = (e == 0) == F.u_order;  // beyond U's end means towards `from`
      if (towards_from ? at[static_cast<size_t>(e)] > u + 1e-9 : at[static_cast<size_t>(e)] < u - 1e-9) return false;
    }
    return true;
  };
  // Not shown to lie outside R: some window of S holds y within δ, or none holds y at all.
  // (Uncovered points near the boundary lie beyond S's end perpendiculars, where U is
  // completed along the boundary and the boundary bounds the width: thesis Fig. 3.1.)
  // R also holds the points within δ of S's ends beyond their perpendiculars (the caps, where
  // S meets the boundary obliquely): point-source windows from each end over the cone from
  // the end's perpendicular on R's side to the boundary edge, reaching δ.
  // S's end (0: start, 1: end) inside a boundary edge: its face, the direction walking from
  // it along S, the boundary edge's direction on R's side (side +1: R is left of S) and the
  // turn from the one to the other (+1 counter-clockwise); nullopt for an end at a vertex.
  struct SourceEnd {
    SurfacePoint<K> point;
    int face = -1;
    Vec3<K> dir, edge;
    int turn = 0;
  };
  auto source_end = [&](int end) -> std::optional<SourceEnd> {
    if (S.points.size() < 2) return std::nullopt;
    const SurfacePoint<K>& P = end == 0 ? S.points.front() : S.points.back();
    const SurfacePoint<K>& Q = end == 0 ? S.points[1] : S.points[S.points.size() - 2];
    if (P.kind != PointKind::edge || mesh.twin(P.halfedge) >= 0) return std::nullopt;
    SourceEnd e{P, Mesh<K>::face_of(P.halfedge), Q.xyz - P.xyz, mesh.edge_vector(P.halfedge), end == 0 ? side : -side};
    if (is_zero_vector<K>(e.dir)) return std::nullopt;
    e.point.face = e.face;
    const Vec3<K>& n = mesh.normal(e.face);
    const double scale = e.dir.approx_norm() * e.edge.approx_norm() * n.approx_norm();
    if ((K::sign(dot<K>(cross<K>(e.dir, e.edge), n), scale) == Sign::positive) != (e.turn > 0)) e.edge = -e.edge;
    return e;
  };
  std::vector<WindowPropagation<K>> caps;
  for (int end = 0; end < 2; ++end) {
    const auto e = source_end(end);
    if (!e) continue;
    const int f = e->face, turn = e->turn;
    const Vec3<K>& dir = e->dir;
    const Vec3<K>& edge = e->edge;
    Vec3<K> perp = cross<K>(mesh.normal(f), dir);  // dir turned a quarter counter-clockwise
    if (turn < 0) perp = -perp;
    // A cap only where the boundary edge lies beyond the perpendicular.
    if (K::sign(dot<K>(edge, dir), dir.approx_norm() * edge.approx_norm()) != Sign::negative) continue;
    // From perp to edge, turning away from dir: clockwise when turn > 0.
    const PointSource<K> ps{f, e->point.xyz, turn > 0 ? perp : edge, turn > 0 ? edge : perp, nullptr, -1,
                            e->point.halfedge};
    WindowStats ws;
    DegeneracyLog quiet;
    try {
      caps.emplace_back(mesh, ps, delta, quiet, ws);
    } catch (const std::bad_alloc&) {
      throw;  // out of memory is no degenerate cone: it must not drop a cap unsaid
    } catch (const std::exception&) {  // a degenerate cone (edge along the perpendicular): no cap
    }
  }
  // `beyond`, when given and y is not in R: (d − δ)/δ in double at y by the nearest window
  // covering it (left as it was when none does), for the failure message.
  auto in_region = [&](const SurfacePoint<K>& y, double* beyond = nullptr) {
    bool covered = false;
    double nearest = -1;
    auto held = [&](const WindowPropagation<K>& P) {
      for (int f : incident_faces(mesh, y)) {
        for (int id : P.windows_in_face(f)) {
          const Window<K>& w = P.windows()[static_cast<size_t>(id)];
          if (!P.covers(w, y.xyz)) continue;
          covered = true;
          const typename K::FT d = P.window_distance(w, y.xyz);
          if (K::sign(d - delta, K::to_double(delta)) != Sign::positive) return true;
          if (beyond) {
            const double dd = K::to_double(d);
            if (nearest < 0 || dd < nearest) nearest = dd;
          }
        }
      }
      return false;
    };
    if (held(W)) return true;
    for (const auto& cap : caps)
      if (held(cap)) return true;
    if (covered) {
      if (beyond) *beyond = std::max(0.0, (nearest - K::to_double(delta)) / K::to_double(delta));
      return false;
    }
    // Uncovered: accepted only within δ (in space, a lower bound of the distance on M) of
    // the mesh boundary, where it belongs to the completion region.
    const auto yd = y.xyz.to_double();
    const double dd = K::to_double(delta);
    for (int e : boundary_edges) {
      const auto a = mesh.point_xyz(mesh.source(e)), b = mesh.point_xyz(mesh.target(e));
      const double ab[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ay[3] = {yd[0] - a[0], yd[1] - a[1], yd[2] - a[2]};
      const double l2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
      const double t = l2 > 0 ? std::clamp((ab[0] * ay[0] + ab[1] * ay[1] + ab[2] * ay[2]) / l2, 0.0, 1.0) : 0.0;
      const double q[3] = {ay[0] - t * ab[0], ay[1] - t * ab[1], ay[2] - t * ab[2]};
      if (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] <= dd * dd) return true;
    }
    return false;
  };
  using FT = typename K::FT;
  using V = Vec3<K>;
  std::vector<Polyline<K>> components;  // U as one polyline per component
  std::vector<std::map<int, std::vector<int>>> components_by_face;
  for (const auto& comp : U.polylines) {
    Polyline<K> p;
    for (const auto& q : comp) p.points.push_back(q.point);
    components_by_face.push_back(segments_by_face(mesh, p));
    components.push_back(std::move(p));
  }
  const std::map<int, std::vector<int>> s_by_face = segments_by_face(mesh, S);
  const SourcePassages s_passages = source_passages(mesh, S);
  std::optional<Candidate<K>> best;
  // Valid candidates whose area ties the best's under kAreaTie, the best being kept (it came
  // first): reported once per search as an equal_area_tie (thesis appendix A).
  struct Tie {
    long count = 0;
    std::string first_origin;
  } tie;
  // Two curves through the same vertices, edges and faces in the same order, tying in area,
  // are one curve found twice (a bitangent reached from either of its apexes), not a tie.
  auto same_element = [&mesh](const SurfacePoint<K>& p, const SurfacePoint<K>& q) {
    if (p.kind != q.kind) return false;
    switch (p.kind) {
      case PointKind::vertex: return p.vertex == q.vertex;
      case PointKind::edge: return mesh.edge_key(p.halfedge) == mesh.edge_key(q.halfedge);
      default: return p.face == q.face;
    }
  };
  auto same_elements = [&](const Polyline<K>& a, const Polyline<K>& b) {
    if (a.points.size() != b.points.size()) return false;
    for (size_t i = 0; i < a.points.size(); ++i)
      if (!same_element(a.points[i], b.points[i])) return false;
    return true;
  };
  // Areas carried within butterfly windows (thesis 3.3, Fig. 3.5). Two candidates through one
  // apex whose halves run in the same window of its butterfly (the same edges crossed, from
  // the apex to the same boundary edge: straight lines in the window's unfolding) enclose
  // areas that differ by the triangles between their ends and the apex unfolded into the
  // window's face (the boundary edge closes each triangle). The first candidate of a window
  // pair is summed face by face (the reference); the next ones in it are carried from it in
  // constant time, and a candidate in another window pair becomes the new reference.
  struct AreaCarry {
    // The apex group's butterflies, each with the half of N it holds: +1 the half leaving the
    // apex (N's direction is the walk's), −1 the half arriving at it.
    std::vector<std::pair<const WindowPropagation<K>*, int>> halves;
    bool has_reference = false;
    double reference_area = 0;
    std::vector<int> reference_windows;
    std::vector<std::array<double, 3>> reference_ends;
  };
  AreaCarry* area_carry = nullptr;
  // The window of butterfly B holding the walked half (from the apex out to a boundary edge)
  // as one of its straight geodesics, or null.
  auto terminal_window = [&](const WindowPropagation<K>& B,
                             const std::vector<const SurfacePoint<K>*>& half) -> const Window<K>* {
    if (half.size() < 2) return nullptr;
    std::vector<int> crossed;
    for (size_t i = 1; i + 1 < half.size(); ++i) {
      if (half[i]->kind != PointKind::edge) return nullptr;  // through a vertex: not one window's
      crossed.push_back(mesh.edge_key(half[i]->halfedge));
    }
    const SurfacePoint<K>& e = *half.back();
    if (e.kind != PointKind::edge || mesh.twin(e.halfedge) >= 0) return nullptr;
    for (int id : B.windows_in_face(Mesh<K>::face_of(e.halfedge))) {
      const Window<K>& w = B.windows()[static_cast<size_t>(id)];
      if (w.bends != 0 || w.pseudo_source >= 0) continue;
      std::vector<int> path;
      const Window<K>* y = &w;
      for (; y->origin == WindowOrigin::through_edge; y = &B.windows()[static_cast<size_t>(y->parent)])
        path.push_back(mesh.edge_key(y->halfedge));
      if (y->origin != WindowOrigin::point_sector) continue;
      std::reverse(path.begin(), path.end());
      if (path != crossed) continue;
      bool holds = false;
      try {
        holds = B.covers(w, e.xyz);
      } catch (const UndecidableSign&) {
      }
      if (holds) return &w;
    }
    return nullptr;
  };
  auto measure_area = [&](const Candidate<K>& c, size_t touch) {
    if (!area_carry || touch >= c.curve.points.size()) {
      ++stats.areas_summed;
      return area_between(mesh, S, c.curve, side);
    }
    AreaCarry& carry = *area_carry;
    std::vector<int> windows;
    std::vector<std::array<double, 3>> ends, apex_images, normals;
    for (const auto& [B, dir] : carry.halves) {
      if (!B) break;
      std::vector<const SurfacePoint<K>*> half;
      if (dir > 0) {
        for (size_t i = touch; i < c.curve.points.size(); ++i) half.push_back(&c.curve.points[i]);
      } else {
        for (size_t i = touch + 1; i-- > 0;) half.push_back(&c.curve.points[i]);
      }
      const Window<K>* w = terminal_window(*B, half);
      if (!w) break;
      windows.push_back(w->id);
      ends.push_back(half.back()->xyz.to_double());
      apex_images.push_back(w->source_point.to_double());
      auto n = mesh.normal(w->face).to_double();
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double& x : n) x /= len;
      normals.push_back(n);
    }
    const bool in_windows = windows.size() == carry.halves.size();
    if (in_windows && carry.has_reference && windows == carry.reference_windows) {
      double area = carry.reference_area;
      for (size_t h = 0; h < windows.size(); ++h) {
        const auto& a = apex_images[h];
        const auto& e1 = carry.reference_ends[h];
        const auto& e2 = ends[h];
        const double u[3] = {e1[0] - a[0], e1[1] - a[1], e1[2] - a[2]}, v[3] = {e2[0] - a[0], e2[1] - a[1], e2[2] - a[2]};
        const double cr[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        const double triangle = 0.5 * (cr[0] * normals[h][0] + cr[1] * normals[h][1] + cr[2] * normals[h][2]);
        area += carry.halves[h].second > 0 ? triangle : -triangle;
      }
      ++stats.areas_carried;
      if (options.verify_carried_areas) {
        const double summed = area_between(mesh, S, c.curve, side);
        stats.carried_area_error = std::max(stats.carried_area_error, std::abs(area - summed) / std::max(summed, 1e-300));
      }
      return area;
    }
    ++stats.areas_summed;
    const double area = area_between(mesh, S, c.curve, side);
    if (in_windows) {
      carry.has_reference = true;
      carry.reference_area = area;
      carry.reference_windows = windows;
      carry.reference_ends = ends;
    }
    return area;
  };
  // `touch`: the index of the point where the candidate touches U (SIZE_MAX: none is a point
  // of its polyline), U's component and point there (−1: none). `end`: a second point the
  // candidate shares by construction, with U (an end of U) or with S (an end of S).
  struct SharedEnd {
    size_t index = static_cast<size_t>(-1);  // in the candidate
    int component = -1, u_index = -1;        // on U, or −1
    long s_index = -1;                       // on S, or −1
  };
  // The region between S and a valid N lies in R, whose area on one side is δ·length(S) on a
  // developable surface, plus end caps of at most πδ²/2 each, and differs from that by a
  // factor 1 + O(κδ) on a curved one. A face-by-face sum above twice that bound has escaped
  // the region between the curves (the flood fill in double leaks where N runs within
  // rounding of S, e.g. out of S's end along S): that candidate is refused, not trusted.
  const double region_area_bound = 2 * (K::to_double(delta) * S.length() + std::numbers::pi * K::to_double(delta) * K::to_double(delta));
  auto validate_curve = [&](Candidate<K> c, size_t touch, int skip_component, int skip_index,
                            SharedEnd end = {}) {
    // Under the double kernel, a curve grazing a vertex closer than its tolerance has edge
    // points that round to one location (the checker reports them as repeated points): such
    // a curve is a vertex passage the double kernel cannot decide, and is not taken. (The
    // exact kernel puts such a curve through the vertex or decides which side it passes.)
    if constexpr (!K::is_exact) {
      const double apart = kGrazingDistance * mesh.diagonal();
      for (size_t i = 0; i + 1 < c.curve.points.size(); ++i)
        if ((c.curve.points[i + 1].xyz - c.curve.points[i].xyz).approx_norm() <= apart) {
          ++stats.rejected_walk;
          return -1.0;
        }
    }
    std::vector<std::array<long, 2>> on_s;  // (index in the candidate, a point of S's segment there)
    if (end.s_index >= 0) on_s.push_back({static_cast<long>(end.index), end.s_index});
    if (options.sever) {
      if (touch >= c.curve.points.size()) return -1.0;
      const auto ahead = first_source_crossing(mesh, c.curve, touch, +1, S, s_by_face, s_passages, side);
      const auto behind = first_source_crossing(mesh, c.curve, touch, -1, S, s_by_face, s_passages, side);
      if (!ahead && !behind) return -1.0;  // not severed: the search without severing saw it
      ++stats.cut_at_source;
      const size_t lo = behind ? behind->segment + 1 : 0;
      const size_t hi = ahead ? ahead->segment : c.curve.points.size() - 1;  // kept: lo..hi
      Polyline<K> kept;
      if (behind) kept.points.push_back(behind->point);
      for (size_t i = lo; i <= hi; ++i) kept.points.push_back(c.curve.points[i]);
      if (ahead) kept.points.push_back(ahead->point);
      const size_t shift = behind ? 1 : 0;
      touch = touch - lo + shift;
      on_s.clear();
      if (end.index != static_cast<size_t>(-1)) {
        if (end.index < lo || end.index > hi) {
          end = SharedEnd{};
        } else {
          end.index = end.index - lo + shift;
          if (end.s_index >= 0) on_s.push_back({static_cast<long>(end.index), end.s_index});
        }
      }
      if (behind) {
        c.on_source[0] = behind->s_segment;
        on_s.push_back({0, behind->s_point});
      }
      if (ahead) {
        c.on_source[1] = ahead->s_segment;
        on_s.push_back({static_cast<long>(kept.points.size()) - 1, ahead->s_point});
      }
      c.curve = std::move(kept);
    }
    if (!spans(c.curve, c.on_source)) {
      ++stats.not_spanning;
      return -1.0;
    }
    const size_t last = c.curve.points.size() - 1;
    for (size_t i = 0; i < c.curve.points.size(); ++i) {
      if (i == touch || i == end.index || (i == 0 && c.on_source[0] >= 0) || (i == last && c.on_source[1] >= 0))
        continue;
      // How near the miss came, for the failure message, is read at the point found outside
      // R: measuring every point of every such candidate (exact window tests, for a
      // diagnostic) was 30 % of the 288-face hat's time under the exact kernel.
      double beyond = 0;
      if (!in_region(c.curve.points[i], &beyond)) {
        ++stats.outside_region;
        if (stats.least_excess < 0 || beyond < stats.least_excess) stats.least_excess = beyond;
        return -1.0;
      }
    }
    if (polylines_cross_indexed(mesh, c.curve, S, s_by_face, false, on_s)) {
      ++stats.crossing_source;
      return -1.0;
    }
    if (polylines_cross(mesh, c.curve, c.curve, true)) {
      ++stats.crossing_self;
      return -1.0;
    }
    // Crossing U: the segments meeting at the touching point are not tested against U's at its
    // corner (they share that point: a test would compare it with itself).
    for (size_t k = 0; k < components.size(); ++k) {
      std::vector<std::array<long, 2>> shared;
      if (static_cast<int>(k) == skip_component) shared.push_back({static_cast<long>(touch), skip_index});
      if (static_cast<int>(k) == end.component) shared.push_back({static_cast<long>(end.index), end.u_index});
      if (polylines_cross_indexed(mesh, c.curve, components[k], components_by_face[k], false, shared)) {
        ++stats.crossing_bound;
        return -1.0;
      }
    }
    ++stats.valid;
    if (c.on_source[0] >= 0 || c.on_source[1] >= 0) {
      // Between the severed piece and the part of S it cuts off: S from the segment holding
      // the piece's end nearer S's start to the one holding its end nearer S's end (the piece
      // runs along U: with S for side +1, against it for side −1).
      const long first_end = side > 0 ? c.on_source[0] : c.on_source[1];
      const long last_end = side > 0 ? c.on_source[1] : c.on_source[0];
      Polyline<K> cut_off;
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
      cut_off.points.assign(S.points.begin() + static_cast<long>(from), S.points.begin() + static_cast<long>(to) + 1);
      ++stats.areas_summed;
      c.area = area_between(mesh, cut_off, c.curve, side);
    } else {
      c.area = measure_area(c, touch);
    }
    if (!(c.area <= region_area_bound)) {
      --stats.valid;
      ++stats.area_escaped;
      return -1.0;
    }
    const double area = c.area;
    if (!best || c.area > best->area * (1 + kAreaTie)) {
      best = std::move(c);
      tie = {};
    } else if (c.area >= best->area * (1 - kAreaTie) && !same_elements(c.curve, best->curve)) {
      if (tie.count++ == 0) tie.first_origin = c.origin;
    }
    return area;
  };
  // A bitangent's target on the boundary (an end of U or of S): the walk towards it ends on
  // its boundary edge, at it (the direction was made to reach it through the window holding
  // it: exactly under the exact kernel, to rounding under the double kernel), so that end is
  // replaced by the target itself and counted as shared, not compared with itself.
  // A corner of U as the target (`through`): the curve passes through it, a point of U; it
  // is put into the curve there and counted as shared with U likewise, so that nothing asks
  // whether the curve meets U at it (an exact zero, and under the exact kernel one whose
  // proof runs through the whole chain of unfoldings: such candidates were refused).
  struct EndTarget {
    SurfacePoint<K> point;
    int component = -1, u_index = -1;  // on U
    long s_index = -1;                 // on S
    bool through = false;
  };
  // Puts the pass-through target into the curve: on the segment in its face whose ends lie on
  // either side of it along the segment (the curve's line holds it by construction). Returns
  // its index, or nullopt when no one segment does (it is then left out, as before).
  auto pass_through = [&](Polyline<K>& curve, const EndTarget& T) -> std::optional<size_t> {
    std::optional<size_t> at;
    for (size_t i = 0; i + 1 < curve.points.size(); ++i) {
      const auto faces = common_faces(mesh, curve.points[i], curve.points[i + 1]);
      if (std::find(faces.begin(), faces.end(), T.point.face) == faces.end()) continue;
      const V a = T.point.xyz - curve.points[i].xyz, b = curve.points[i + 1].xyz - T.point.xyz;
      if (K::sign(dot<K>(a, b), a.approx_norm() * b.approx_norm()) != Sign::positive) continue;
      if (at) return std::nullopt;
      at = i + 1;
    }
    if (at) curve.points.insert(curve.points.begin() + static_cast<long>(*at), T.point);
    return at;
  };
  // ... and counts it as the curve's point shared with U (`touch`, the apex's index, moves
  // past it).
  auto share_through = [&](Polyline<K>& curve, const EndTarget& T, size_t& touch, SharedEnd& end) {
    if (const auto via = pass_through(curve, T)) {
      if (*via <= touch) ++touch;
      end = {*via, T.component, T.u_index, -1};
    }
  };
  // Replaces the walk's last point by the target's when both lie on one boundary edge.
  auto snap_to = [&](Polyline<K>& walked, const EndTarget& T) {
    SurfacePoint<K>& last = walked.points.back();
    if (walked.points.size() < 2 || last.kind != PointKind::edge || T.point.kind != PointKind::edge ||
        last.halfedge != T.point.halfedge)
      return false;
    const int face = last.face;
    last = T.point;
    last.face = face;
    return true;
  };
  // `target_ahead`: the target ends the walk ahead of `at` (else the one behind).
  auto validate = [&](Polyline<K> ahead, Polyline<K> behind, const std::string& origin, int skip_component,
                      int skip_index, const EndTarget* target, bool target_ahead) {
    Candidate<K> c;
    c.origin = origin;
    SharedEnd end;
    const bool snapped = target && !target->through && snap_to(target_ahead ? ahead : behind, *target);
    for (auto it = behind.points.rbegin(); it != behind.points.rend(); ++it) c.curve.points.push_back(*it);
    for (size_t i = 1; i < ahead.points.size(); ++i) c.curve.points.push_back(ahead.points[i]);
    if (snapped) end = {target_ahead ? c.curve.points.size() - 1 : 0, target->component, target->u_index, target->s_index};
    size_t touch = behind.points.size() - 1;  // index of `at` in the candidate
    if (target && target->through) share_through(c.curve, *target, touch, end);
    return validate_curve(std::move(c), touch, skip_component, skip_index, end);
  };
  auto consider_once = [&](const SurfacePoint<K>& at, int face, const V& d, const std::string& origin0,
                           int skip_component, int skip_index, int ways, int variant, const EndTarget* target,
                           bool target_ahead) {
    ++stats.traced;
    const std::string origin = variant == 0 ? origin0 : origin0 + ", bending towards S at vertices";
    WalkOptions ahead_rule, behind_rule;
    if (variant == 1) {
      ahead_rule.at_vertices = VertexRule::rightmost;
      behind_rule.at_vertices = VertexRule::leftmost;
    }
    Polyline<K> ahead, behind;
    ahead.points.push_back(at);
    behind.points.push_back(at);
    try {
      if (ways >= 0) ahead = walk_to_boundary(mesh, at, face, d, log, ahead_rule);
      if (ways <= 0) behind = walk_to_boundary(mesh, at, face, V(-d), log, behind_rule);
    } catch (const WalkError&) {  // crosses itself, or leaves the mesh at once from U's end
      ++stats.rejected_walk;
      return -1.0;
    } catch (const UndecidableSign&) {
      ++stats.rejected_walk;
      return -1.0;
    }
    try {
      return validate(std::move(ahead), std::move(behind), origin, skip_component, skip_index, target, target_ahead);
    } catch (const UndecidableSign&) {
      // An exact tie the kernel cannot afford to prove: the candidate is not taken.
      log.record({DegeneracyKind::candidate_tangent, {}, {face},
                  "a candidate touches S or U exactly where the exact kernel cannot prove it: not taken"});
      ++stats.rejected_walk;
    }
    return -1.0;
  };
  // `ways`: 0 both ways from `at`; +1 only ahead (`at` starts N), −1 only behind (`at` ends it).
  // Each direction twice: straightest through the vertices it meets, and bending towards S
  // at each of them along the edge of its exit cone (the candidate ahead of `at` runs along
  // U with S on its right, the one behind against it).
  // Returns the larger area of the valid variants, −1 when neither is valid.
  auto consider = [&](const SurfacePoint<K>& at, int face, const V& d, const std::string& origin,
                      int skip_component, int skip_index, int ways = 0, const EndTarget* target = nullptr,
                      bool target_ahead = true) {
    double area = -1;
    for (int variant = 0; variant < 2; ++variant)
      area = std::max(area, consider_once(at, face, d, origin, skip_component, skip_index, ways, variant, target,
                                          target_ahead));
    return area;
  };
  // A quasi-geodesic of a butterfly that bends at interior vertices (within their exit
  // cones): `legs` from the apex outward, each a start (the apex, then each vertex), the face
  // and the walking direction there. Walked leg by leg (each to the next vertex, the last to
  // the boundary), and behind a corner apex straight on to the boundary; oriented as the
  // apex's candidates are (to_n).
  struct Leg {
    int vertex = -1;  // −1: the apex
    int face = -1;
    V dir;
    std::vector<int> path;  // the halfedges it enters faces through, from its start outward
  };
  // A leg that ends at a vertex, along its window's path: each edge crossing is where the line
  // meets the path's next edge (no side tests, so nothing to decide: the window put the
  // vertex on the line, and a walk would have to prove that exact zero).
  auto leg_along_path = [&](const SurfacePoint<K>& start, const Leg& leg, int end_vertex) {
    Polyline<K> out;
    out.points.push_back(start);
    V x = start.xyz, dir = leg.dir;
    int f = leg.face;
    for (int entry : leg.path) {
      const int e = mesh.twin(entry);
      if (e < 0 || Mesh<K>::face_of(e) != f) throw WalkError("a butterfly window's path is not a chain of faces");
      const V a = mesh.point(mesh.source(e)), b = mesh.point(mesh.target(e));
      const V& n = mesh.normal(f);
      const FT sa = dot<K>(cross<K>(a - x, dir), n), sb = dot<K>(cross<K>(b - x, dir), n);
      SurfacePoint<K> q;
      q.kind = PointKind::edge;
      q.halfedge = e;
      q.t = sa / (sa - sb);
      q.face = Mesh<K>::face_of(entry);
      q.xyz = a + q.t * (b - a);
      out.points.push_back(q);
      dir = mesh.unfold_across(e, dir);
      f = q.face;
      x = q.xyz;
    }
    SurfacePoint<K> v;
    v.kind = PointKind::vertex;
    v.vertex = end_vertex;
    v.face = f;
    v.xyz = mesh.point(end_vertex);
    out.points.push_back(v);
    return out;
  };
  auto consider_bent = [&](const auto& A, const std::vector<Leg>& legs, const std::string& origin,
                           const EndTarget* target) {
    ++stats.traced;
    Polyline<K> walked;  // in walking order from the apex's far side
    size_t apex_index = 0;
    try {
      if (A.ways == 0) {
        const Polyline<K> behind = walk_to_boundary(mesh, A.point, A.face, V(-legs.front().dir), log);
        for (auto it = behind.points.rbegin(); it != behind.points.rend(); ++it) walked.points.push_back(*it);
        apex_index = walked.points.size() - 1;
      } else {
        walked.points.push_back(A.point);
      }
      for (size_t i = 0; i < legs.size(); ++i) {
        SurfacePoint<K> at = A.point;
        if (legs[i].vertex >= 0) {
          at = SurfacePoint<K>{};
          at.kind = PointKind::vertex;
          at.vertex = legs[i].vertex;
          at.xyz = mesh.point(legs[i].vertex);
        }
        at.face = legs[i].face;
        const Polyline<K> part = i + 1 < legs.size() ? leg_along_path(at, legs[i], legs[i + 1].vertex)
                                                     : walk_to_boundary(mesh, at, legs[i].face, legs[i].dir, log);
        for (size_t j = 1; j < part.points.size(); ++j) walked.points.push_back(part.points[j]);
      }
    } catch (const WalkError&) {
      ++stats.rejected_walk;
      return;
    } catch (const UndecidableSign&) {
      ++stats.rejected_walk;
      return;
    }
    // A mesh polyline's consecutive points share a face (FORMAT.md). Walks make them so; legs
    // built along window paths are checked (a vertex reached along a fan's edge broke it
    // before such chains were skipped).
    for (size_t i = 0; i + 1 < walked.points.size(); ++i)
      if (common_faces(mesh, walked.points[i], walked.points[i + 1]).empty()) {
        ++stats.rejected_walk;
        return;
      }
    const bool snapped = target && !target->through && snap_to(walked, *target);
    Candidate<K> c;
    c.origin = origin;
    size_t touch = apex_index;
    SharedEnd end;
    if (A.to_n > 0) {
      c.curve = std::move(walked);
      if (snapped) end = {c.curve.points.size() - 1, target->component, target->u_index, target->s_index};
    } else {
      c.curve.points.assign(walked.points.rbegin(), walked.points.rend());
      touch = c.curve.points.size() - 1 - apex_index;
      if (snapped) end = {0, target->component, target->u_index, target->s_index};
    }
    if (target && target->through) share_through(c.curve, *target, touch, end);
    try {
      validate_curve(std::move(c), A.component >= 0 ? touch : static_cast<size_t>(-1), A.component, A.index, end);
    } catch (const UndecidableSign&) {
      log.record({DegeneracyKind::candidate_tangent, {}, {A.face},
                  "a candidate touches S or U exactly where the exact kernel cannot prove it: not taken"});
      ++stats.rejected_walk;
    }
  };

  // Butterflies (thesis Fig. 3.4). An apex is a point a neighbour can pass through or end at,
  // with the cone of walking directions it may leave in:
  //  - a convex corner of U, both halves of its double cone (N passes through it);
  //  - an end of U on the boundary, from U's direction turned towards R to the boundary edge
  //    (N starts or ends there, touching U at its end: where the surface spreads geodesics
  //    apart, as in a saddle valley, a geodesic tangent to U inside leaves R, and the best
  //    neighbour touches U only at its ends);
  //  - an end of S, from S's direction turned towards R to the boundary edge (N shares S's
  //    end: on a hemisphere the only non-crossing great arcs share their poles, thesis
  //    Fig. 2.2).
  // A bitangent is the geodesic from an apex through another apex (a target): where validity
  // changes as the direction turns. The point-source windows of the apex's cone find them: a
  // window holding the target unfolds the apex beside it, and the direction from the apex's
  // image to the target, carried back through the window's ancestry by the hinge maps, is
  // the direction at the apex.
  struct Apex {
    SurfacePoint<K> point;
    int face = -1;
    V u, v;            // the cone's edges (walking directions in `face`)
    int to_n = +1;     // N's direction is to_n × the walking direction
    int ways = 0;      // consider()'s: 0 through, +1 N starts here, −1 N ends here
    int component = -1, index = -1;  // on U, for the crossing test (−1: not on U)
    bool corner = false;
    int group = 0;     // the point's: a corner's two halves share it
    bool target = true;  // a target for the others' bitangents (a corner's first half only)
    std::string name;
  };
  std::vector<Apex> apexes;
  auto unit = [](const V& x) { return K::from_input(*parse_decimal(round_trip_text(1 / x.nearest_norm()))) * x; };
  // Strictly inside the cone between u and v: a ray along a boundary edge or along S itself is
  // not a candidate, and the window engine wants its apex's cone open.
  auto open_cone = [&](const V& u, const V& v) {
    const FT t = FT(1) / FT(1024);
    return std::pair<V, V>{(FT(1) - t) * u + t * v, t * u + (FT(1) - t) * v};
  };
  for (size_t k = 0; k < U.convex_corners.size(); ++k) {
    const ConvexCorner<K>& c = U.convex_corners[k];
    if (c.point.kind != PointKind::face) continue;  // on an edge or vertex: logged by the tracer
    if (is_zero_vector<K>(c.incoming) || is_zero_vector<K>(c.outgoing)) continue;
    const V in = unit(c.incoming), out = unit(c.outgoing);
    for (int half = 0; half < 2; ++half)
      apexes.push_back({c.point, c.face, half == 0 ? in : V(-in), half == 0 ? out : V(-out), half == 0 ? +1 : -1, 0,
                        c.component, c.index, true, static_cast<int>(k), half == 0, "corner " + std::to_string(k)});
  }
  // U's ends on the boundary: the cone between U's direction and the boundary edge on R's side.
  for (size_t k = 0; k < U.components.size(); ++k) {
    const auto& comp = U.components[k];
    for (int end = 0; end < 2; ++end) {
      const UpperBoundPiece<K>& piece = end == 0 ? comp.front() : comp.back();
      const PieceEnd how = end == 0 ? piece.end_a : piece.end_b;
      const int h = end == 0 ? piece.edge_a : piece.edge_b;
      if (how != PieceEnd::mesh_boundary || h < 0 || Mesh<K>::face_of(h) != piece.face) continue;
      const UpperBoundPoint<K>& E = end == 0 ? U.polylines[k].front() : U.polylines[k].back();
      if (E.point.kind != PointKind::edge) continue;
      V along = piece.b - piece.a;
      if (is_zero_vector<K>(along)) continue;
      const V& n = mesh.normal(piece.face);
      V edge = mesh.edge_vector(h);
      if (K::sign(dot<K>(cross<K>(along, edge), n), along.approx_norm() * edge.approx_norm() * n.approx_norm()) ==
          Sign::positive)
        edge = -edge;  // on R's side: right of U's direction
      if (end == 1) along = -along;  // walking from U's last point back into the mesh
      const auto [u, v] = open_cone(unit(along), unit(edge));
      SurfacePoint<K> at = E.point;
      at.face = piece.face;
      apexes.push_back({at, piece.face, u, v, end == 0 ? +1 : -1, end == 0 ? +1 : -1, static_cast<int>(k),
                        end == 0 ? 0 : static_cast<int>(U.polylines[k].size()) - 1, false,
                        static_cast<int>(apexes.size()) + 1000000, true, "end " + std::to_string(end) + " of U's component " + std::to_string(k)});
    }
  }
  // S's ends on the boundary edges: the cone between S's direction and the boundary edge on
  // R's side (side +1: R is left of S).
  for (int end = 0; end < 2; ++end) {
    const auto e = source_end(end);
    if (!e) continue;
    const auto [u, v] = open_cone(unit(e->dir), unit(e->edge));
    apexes.push_back({e->point, e->face, u, v, end == 0 ? +1 : -1, end == 0 ? +1 : -1, -1, -1, false,
                      static_cast<int>(apexes.size()) + 1000000, true, std::string(end == 0 ? "S's start" : "S's end")});
  }
  // The butterfly's reach: a bitangent joins two points of R's closure (on U or S's ends) by
  // a geodesic inside R, which follows S; twice S's length and 4δ more is beyond any that
  // does not wind back along the strip (and never beyond 4 diagonals of the mesh).
  double s_length = 0;
  for (size_t i = 0; i + 1 < S.points.size(); ++i) s_length += (S.points[i + 1].xyz - S.points[i].xyz).nearest_norm();
  const FT reach = K::from_input(*parse_decimal(
      round_trip_text(std::min(4 * mesh.diagonal(), 2 * s_length + 4 * K::to_double(delta)) + 1e-3 * mesh.diagonal())));
  // The butterflies propagate only over the faces that can hold a candidate: those R reaches
  // (windows of S or of its end caps), those U and S pass through, and one ring of faces
  // round them (U's completion runs beyond the windows).
  std::vector<char> near_region(static_cast<size_t>(mesh.num_faces()), 0);
  {
    auto mark = [&](const SurfacePoint<K>& p) {
      for (int f : incident_faces(mesh, p)) near_region[static_cast<size_t>(f)] = 1;
    };
    for (int f = 0; f < mesh.num_faces(); ++f) {
      bool r = !W.windows_in_face(f).empty();
      for (const auto& cap : caps) r = r || !cap.windows_in_face(f).empty();
      if (r) near_region[static_cast<size_t>(f)] = 1;
    }
    for (const auto& comp : U.polylines)
      for (const auto& q : comp) mark(q.point);
    for (const auto& q : S.points) mark(q);
    std::vector<char> ring = near_region;
    for (int f = 0; f < mesh.num_faces(); ++f) {
      if (!near_region[static_cast<size_t>(f)]) continue;
      for (int v : mesh.face(f)) {
        SurfacePoint<K> at;
        at.kind = PointKind::vertex;
        at.vertex = v;
        at.face = f;
        for (int g : incident_faces(mesh, at)) ring[static_cast<size_t>(g)] = 1;
      }
    }
    near_region = std::move(ring);
  }
  auto sign_of_turn = [&](int f, const V& a, const V& b) {
    const V& n = mesh.normal(f);
    return K::sign(dot<K>(cross<K>(a, b), n), a.approx_norm() * b.approx_norm() * n.approx_norm());
  };
  // Each apex's butterfly, kept until its group (a corner's two halves) is sampled, or in
  // `cache` for the next search.
  std::vector<std::optional<WindowPropagation<K>>> own_fly;
  const bool reuse = cache && cache->filled;
  if (reuse && cache->fly.size() != apexes.size())
    throw std::logic_error("candidate search: a butterfly cache made for another upper bound");
  std::vector<std::optional<WindowPropagation<K>>>& fly = cache ? cache->fly : own_fly;
  if (!reuse) fly.assign(apexes.size(), std::nullopt);
  auto bitangents_from = [&](size_t k) {
    const Apex& A = apexes[k];
    const std::optional<WindowPropagation<K>>& B = fly[k];
    // N's direction at the apex of a straight geodesic of window w to x (a point of w's face).
    auto back_to_apex = [&](const Window<K>& w, const V& x) {
      V d = x - w.source_point;
      for (const Window<K>* y = &w; y->origin == WindowOrigin::through_edge;
           y = &B->windows()[static_cast<size_t>(y->parent)])
        d = mesh.unfold_across(y->halfedge, d);
      return A.to_n < 0 ? V(-d) : d;
    };
    // Through the interior vertices the butterfly reaches straight from a corner: the curves
    // that bend there (quasi-geodesics), nearest first, at most `vertices_per_corner`.
    if (A.corner) {
      std::vector<std::pair<double, const PseudoSource<K>*>> reached;
      for (const PseudoSource<K>& q : B->pseudo_sources()) {
        if (q.window < 0 || B->windows()[static_cast<size_t>(q.window)].pseudo_source >= 0) continue;
        reached.emplace_back(K::to_double(q.sigma), &q);
      }
      std::sort(reached.begin(), reached.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      if (reached.size() > static_cast<size_t>(options.vertices_per_corner))
        reached.resize(static_cast<size_t>(options.vertices_per_corner));
      for (const auto& [sigma, q] : reached) {
        const Window<K>& w = B->windows()[static_cast<size_t>(q->window)];
        consider(A.point, A.face, back_to_apex(w, mesh.point(q->vertex)), A.name + " through vertex " + std::to_string(q->vertex),
                 A.component, A.index, A.ways);
      }
    }
    if (!options.bitangents) return;
    for (size_t m = 0; m < apexes.size(); ++m) {
      const SurfacePoint<K>& T = apexes[m].point;
      if (!apexes[m].target || apexes[m].group == A.group) continue;
      // A target on the boundary (an end of U or of S) ends the curve.
      std::optional<EndTarget> end;
      if (!apexes[m].corner) {
        end = EndTarget{T, apexes[m].component, apexes[m].index, -1};
        if (apexes[m].component < 0) end->s_index = apexes[m].to_n > 0 ? 0 : static_cast<long>(S.points.size()) - 1;
      } else {
        end = EndTarget{T, apexes[m].component, apexes[m].index, -1, true};
      }
      for (int f : incident_faces(mesh, T)) {
        for (int id : B->windows_in_face(f)) {
          const Window<K>& w = B->windows()[static_cast<size_t>(id)];
          bool holds = false;
          try {
            holds = B->covers(w, T.xyz);
          } catch (const UndecidableSign&) {
          }
          if (!holds) continue;
          if (w.pseudo_source < 0) {
            consider(A.point, A.face, back_to_apex(w, T.xyz), A.name + " through " + apexes[m].name, A.component,
                     A.index, A.ways, end ? &*end : nullptr, A.to_n > 0);
          } else {
            // Through vertices first: the quasi-geodesic from the apex bending at each vertex
            // (within its exit cone) on the way to the target. Each fan's parent is the
            // window that reached its vertex.
            std::vector<Leg> legs;
            const Window<K>* cur = &w;
            V toward = T.xyz;
            for (;;) {
              V d = toward - cur->source_point;
              const Window<K>* y = cur;
              std::vector<int> path;
              for (; y->origin == WindowOrigin::through_edge; y = &B->windows()[static_cast<size_t>(y->parent)]) {
                d = mesh.unfold_across(y->halfedge, d);
                path.push_back(y->halfedge);
              }
              std::reverse(path.begin(), path.end());
              legs.push_back({y->origin == WindowOrigin::fan_sector ? y->pseudo_source : -1, y->face, d, std::move(path)});
              if (y->origin != WindowOrigin::fan_sector || y->parent < 0) break;
              // A vertex reached along a fan's edge (from that fan's own vertex, not straight
              // through the parent's face) would need a leg along the edge: not built.
              if (B->pseudo_sources()[static_cast<size_t>(y->source_event)].along_edge) {
                legs.back().vertex = -2;
                break;
              }
              toward = mesh.point(y->pseudo_source);
              cur = &B->windows()[static_cast<size_t>(y->parent)];
            }
            if (legs.back().vertex != -1) continue;  // did not trace back to the apex
            std::reverse(legs.begin(), legs.end());
            std::string via;
            for (size_t i = 1; i < legs.size(); ++i) {
              if (i > 1) via.push_back(',');
              via.append(std::to_string(legs[i].vertex));
            }
            consider_bent(A, legs, A.name + " through vertices " + via + " to " + apexes[m].name, end ? &*end : nullptr);
          }
        }
      }
    }
  };
  // Sampled directions at an apex (a corner once, for its double cone): the cone's two edges
  // and `directions_per_corner` evenly between them. Their areas are carried from one to the
  // next within a butterfly window (see AreaCarry).
  auto sample_apex = [&](const Apex& A, AreaCarry& carry) {
    area_carry = &carry;
    const int n = std::max(0, options.directions_per_corner);
    auto at_t = [&](double t, const std::string& name) {
      const FT e = K::from_input(*parse_decimal(round_trip_text(t)));
      const V w = (FT(1) - e) * A.u + e * A.v;
      return consider(A.point, A.face, A.to_n > 0 ? w : V(-w), A.name + ", " + name, A.component, A.index, A.ways);
    };
    std::vector<double> area(static_cast<size_t>(n) + 2, -1);
    for (int j = 0; j <= n + 1; ++j)
      area[static_cast<size_t>(j)] = at_t(static_cast<double>(j) / (n + 1), "direction " + std::to_string(j));
    // Then zoom in on the best sample: the area changes monotonically as the curve turns about
    // the apex only between the directions where it stops being valid or sweeps across a mesh
    // vertex (where its continuation jumps), and the best candidate of the cone is the limit
    // at one of those, which the samples only bracket. Halve the spacing round the best
    // direction so far, `refinement_steps` times.
    // The best sample and each zoom step's move are decided with the tie rule of `best`
    // (kAreaTie): areas equal but for rounding, as on a plateau of the area, keep the earlier
    // direction, so that both kernels zoom the same way.
    size_t top = 0;
    for (size_t j = 1; j < area.size(); ++j)
      if (area[j] > area[top] * (1 + kAreaTie) && area[j] >= 0) top = j;
    if (area[top] < 0) {
      area_carry = nullptr;
      return;
    }
    double t_best = static_cast<double>(top) / (n + 1), a_best = area[top];
    for (int step = 0, spacing = 2; step < options.refinement_steps; ++step, spacing *= 2) {
      const double h = 1.0 / (n + 1) / spacing;
      double t_next = t_best, a_next = a_best;
      for (const double t : {t_best - h, t_best + h}) {
        if (t < 0 || t > 1) continue;
        const double a = at_t(t, "direction " + round_trip_text(t * (n + 1)));
        if (a > a_next * (1 + kAreaTie)) t_next = t, a_next = a;
      }
      t_best = t_next, a_best = a_next;
    }
    area_carry = nullptr;
  };
  for (size_t k = 0; k < apexes.size(); ++k) {
    const Apex& A = apexes[k];
    // The cone from `left` clockwise to `right`.
    const bool ccw = sign_of_turn(A.face, A.u, A.v) == Sign::positive;
    const int on_edge = A.point.kind == PointKind::edge
                            ? (Mesh<K>::face_of(A.point.halfedge) == A.face ? A.point.halfedge : mesh.twin(A.point.halfedge))
                            : -1;
    const PointSource<K> ps{A.face,       A.point.xyz,        ccw ? A.v : A.u, ccw ? A.u : A.v,
                            &near_region, options.max_bends, on_edge};
    WindowStats ws;
    DegeneracyLog quiet;
    try {
      if (!reuse) {
        fly[k].emplace(mesh, ps, reach, quiet, ws);
        stats.butterfly_windows += ws.windows_created;
      }
      if (fly[k]) bitangents_from(k);
    } catch (const std::bad_alloc&) {
      throw;  // out of memory is no refused tie: it must not drop a butterfly unsaid
    } catch (const std::exception&) {  // a refused exact tie or a degenerate cone: no bitangents here
    }
    if (k + 1 < apexes.size() && apexes[k + 1].group == A.group) continue;
    // The group is complete: sample its first apex, carrying areas in its butterflies.
    size_t first = k;
    while (first > 0 && apexes[first - 1].group == A.group) --first;
    AreaCarry carry;
    for (size_t j = first; j <= k; ++j) carry.halves.emplace_back(fly[j] ? &*fly[j] : nullptr, apexes[j].to_n);
    sample_apex(apexes[first], carry);
    if (!cache)
      for (size_t j = first; j <= k; ++j) fly[j].reset();
  }
  // Along straight runs of U (developable regions): one candidate per run of straight pieces.
  for (size_t k = 0; k < U.components.size(); ++k) {
    const auto& comp = U.components[k];
    size_t i = 0;
    while (i < comp.size()) {
      if (comp[i].chord || comp[i].completion) {
        ++i;
        continue;
      }
      size_t j = i, longest = i;
      double best_len = -1;
      while (j < comp.size() && !comp[j].chord && !comp[j].completion && (j == i || comp[j].end_a != PieceEnd::envelope)) {
        const double len = (comp[j].b - comp[j].a).nearest_norm();
        if (len > best_len) best_len = len, longest = j;
        ++j;
      }
      const auto& piece = comp[longest];
      if (best_len > 0) {
        const SurfacePoint<K> mid = locate_in_face(mesh, piece.face, V(FT(1) / FT(2) * (piece.a + piece.b)));
        consider(mid, piece.face, V(piece.b - piece.a), "straight run " + std::to_string(k) + "." + std::to_string(i),
                 -1, -1);
      }
      i = j;
    }
  }
  if (cache) cache->filled = true;
  if (best && tie.count > 0) {
    DegeneracyEvent e{DegeneracyKind::equal_area_tie, {}, {}, {}};
    for (const SurfacePoint<K>* end : {&best->curve.points.front(), &best->curve.points.back()})
      if (end->kind == PointKind::vertex) {
        e.vertices.push_back(end->vertex);
      } else {
        e.faces.push_back(end->face);
      }
    e.decision = "kept " + best->origin + " (found first) over " + std::to_string(tie.count) +
                 " other curve(s) of equal area, the first " + tie.first_origin;
    log.record(std::move(e));
  }
  return best;
}

#define STRAIGHTSTRIP_INSTANTIATE_CANDIDATES(K)                                                               \
  template bool polylines_cross<K>(const Mesh<K>&, const Polyline<K>&, const Polyline<K>&, bool,             \
                                   const std::vector<std::array<long, 2>>&);                                \
  template double area_between<K>(const Mesh<K>&, const Polyline<K>&, const Polyline<K>&, int);                \
  template std::optional<Candidate<K>> best_candidate<K>(const Mesh<K>&, const Polyline<K>&,                 \
                                                         const WindowPropagation<K>&, const typename K::FT&,  \
                                                         const UpperBound<K>&, int, DegeneracyLog&,           \
                                                         CandidateStats&, const CandidateOptions&,           \
                                                         ButterflyCache<K>*);
STRAIGHTSTRIP_INSTANTIATE_CANDIDATES(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_CANDIDATES(ExactKernel)

}  // namespace straightstrip
