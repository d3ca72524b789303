#include "candidates/candidates.h"

#include "mesh/incidence.h"
#include "walk/walk.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <queue>

namespace straightstrip {
namespace {

template <Kernel K>
Sign orient(const Mesh<K>& mesh, int f, const Vec3<K>& a, const Vec3<K>& b, const Vec3<K>& c) {
  const Vec3<K>& n = mesh.normal(f);
  return K::sign(orientation_value<K>(a, b, c, n), (b - a).approx_norm() * (c - a).approx_norm() * n.approx_norm());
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
  const auto a = mesh.point(t[0]).to_double(), b = mesh.point(t[1]).to_double(), c = mesh.point(t[2]).to_double();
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

template <Kernel K>
bool polylines_cross(const Mesh<K>& mesh, const Polyline<K>& a, const Polyline<K>& b, bool same, long shared_a,
                     long shared_b) {
  auto at_shared = [](long i, long shared) { return shared >= 0 && (i == shared || i + 1 == shared); };
  const auto by_face = segments_by_face(mesh, b);
  for (size_t i = 0; i + 1 < a.points.size(); ++i) {
    for (int f : common_faces(mesh, a.points[i], a.points[i + 1])) {
      const auto it = by_face.find(f);
      if (it == by_face.end()) continue;
      const Vec3<K>& p = a.points[i].xyz;
      const Vec3<K>& q = a.points[i + 1].xyz;
      for (int j : it->second) {
        if (same && std::abs(static_cast<long>(j) - static_cast<long>(i)) <= 1) continue;
        if (at_shared(static_cast<long>(i), shared_a) && at_shared(j, shared_b)) continue;
        const Vec3<K>& r = b.points[static_cast<size_t>(j)].xyz;
        const Vec3<K>& s = b.points[static_cast<size_t>(j) + 1].xyz;
        const Sign o1 = orient(mesh, f, p, q, r), o2 = orient(mesh, f, p, q, s);
        if (o1 == Sign::zero || o2 == Sign::zero || o1 == o2) continue;
        const Sign o3 = orient(mesh, f, r, s, p), o4 = orient(mesh, f, r, s, q);
        if (o3 == Sign::zero || o4 == Sign::zero || o3 == o4) continue;
        return true;
      }
    }
  }
  return false;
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
    for (int v : t) poly.push_back(ch.map(mesh.point(v).to_double()));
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
      const P2 ea = ch.map(mesh.point(mesh.source(h)).to_double()), eb = ch.map(mesh.point(mesh.target(h)).to_double());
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

template <Kernel K>
std::optional<Candidate<K>> best_candidate(const Mesh<K>& mesh, const Polyline<K>& S, const WindowPropagation<K>& W,
                                           const typename K::FT& delta, const UpperBound<K>& U, int side,
                                           DegeneracyLog& log, CandidateStats& stats,
                                           const CandidateOptions& options) {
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
  auto forward = [&](double a, double b) { return std::fmod(b - a + 2 * loop_length, loop_length); };
  // A neighbour spans the side as U does: its ends lie on the boundary arc between S's ends
  // that holds U's ends, in U's order, and outside U's ends (a curve from U's end to a nearby
  // boundary point would cut a corner off instead of bounding a strip).
  const auto s0 = loop_position(S.points.front()), s1 = loop_position(S.points.back());
  std::optional<double> ue0, ue1;
  if (!U.polylines.empty()) {
    ue0 = loop_position(U.polylines.front().front().point);
    ue1 = loop_position(U.polylines.back().back().point);
  }
  auto spans = [&](const Polyline<K>& c) {
    if (!s0 || !s1 || !ue0 || !ue1) return true;  // not decidable here: the checker decides
    const auto n0 = loop_position(c.points.front()), n1 = loop_position(c.points.back());
    if (!n0 || !n1) return false;
    const bool arc_a = forward(*s0, *ue0) <= forward(*s0, *s1) && forward(*s0, *ue1) <= forward(*s0, *s1);
    const double from = arc_a ? *s0 : *s1, to = arc_a ? *s1 : *s0;
    if (forward(from, *n0) > forward(from, to) || forward(from, *n1) > forward(from, to)) return false;
    const bool u_order = forward(from, *ue0) < forward(from, *ue1);
    if ((forward(from, *n0) < forward(from, *n1)) != u_order) return false;
    // And it brackets U: the boundary between an end of U and the neighbour's end on that
    // side lies beyond U, farther than δ from S, so it must not fall inside the strip.
    // (Positions are loop index + edge parameter in double: 1e-9 of an edge is rounding.)
    const double first_u = std::min(forward(from, *ue0), forward(from, *ue1));
    const double last_u = std::max(forward(from, *ue0), forward(from, *ue1));
    const double first_n = std::min(forward(from, *n0), forward(from, *n1));
    const double last_n = std::max(forward(from, *n0), forward(from, *n1));
    return first_n <= first_u + 1e-9 && last_n >= last_u - 1e-9;
  };
  // Not shown to lie outside R: some window of S holds y within δ, or none holds y at all.
  // (Uncovered points near the boundary lie beyond S's end perpendiculars, where U is
  // completed along the boundary and the boundary bounds the width: thesis Fig. 3.1.)
  auto in_region = [&](const SurfacePoint<K>& y) {
    bool covered = false;
    for (int f : incident_faces(mesh, y)) {
      for (int id : W.windows_in_face(f)) {
        const Window<K>& w = W.windows()[static_cast<size_t>(id)];
        if (!W.covers(w, y.xyz)) continue;
        covered = true;
        if (K::sign(W.window_distance(w, y.xyz) - delta, K::to_double(delta)) != Sign::positive) return true;
      }
    }
    if (covered) return false;
    // Uncovered: accepted only within δ (in space, a lower bound of the distance on M) of
    // the mesh boundary, where it belongs to the completion region.
    const auto yd = y.xyz.to_double();
    const double dd = K::to_double(delta);
    for (int e : boundary_edges) {
      const auto a = mesh.point(mesh.source(e)).to_double(), b = mesh.point(mesh.target(e)).to_double();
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
  for (const auto& comp : U.polylines) {
    Polyline<K> p;
    for (const auto& q : comp) p.points.push_back(q.point);
    components.push_back(std::move(p));
  }
  std::optional<Candidate<K>> best;
  auto validate = [&](const Polyline<K>& ahead, const Polyline<K>& behind, const std::string& origin,
                           int skip_component, int skip_index) {
    Candidate<K> c;
    c.origin = origin;
    for (auto it = behind.points.rbegin(); it != behind.points.rend(); ++it) c.curve.points.push_back(*it);
    for (size_t i = 1; i < ahead.points.size(); ++i) c.curve.points.push_back(ahead.points[i]);
    const size_t touch = behind.points.size() - 1;  // index of `at` in the candidate
    if (!spans(c.curve)) {
      ++stats.outside_region;
      return;
    }
    for (size_t i = 0; i < c.curve.points.size(); ++i)
      if (i != touch && !in_region(c.curve.points[i])) {
        ++stats.outside_region;
        return;
      }
    if (polylines_cross(mesh, c.curve, S)) {
      ++stats.crossing_source;
      return;
    }
    if (polylines_cross(mesh, c.curve, c.curve, true)) {
      ++stats.crossing_self;
      return;
    }
    // Crossing U: the segments meeting at the touching point are not tested against U's at its
    // corner (they share that point: a test would compare it with itself).
    for (size_t k = 0; k < components.size(); ++k) {
      const bool touched = static_cast<int>(k) == skip_component;
      if (polylines_cross(mesh, c.curve, components[k], false, touched ? static_cast<long>(touch) : -1L,
                          touched ? static_cast<long>(skip_index) : -1L)) {
        ++stats.crossing_bound;
        return;
      }
    }
    ++stats.valid;
    c.area = area_between(mesh, S, c.curve, side);
    if (!best || c.area > best->area) best = std::move(c);
  };
  auto consider_once = [&](const SurfacePoint<K>& at, int face, const V& d, const std::string& origin0,
                      int skip_component, int skip_index, int ways, int variant) {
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
      return;
    } catch (const UndecidableSign&) {
      ++stats.rejected_walk;
      return;
    }
    try {
      validate(ahead, behind, origin, skip_component, skip_index);
    } catch (const UndecidableSign&) {
      // An exact tie the kernel cannot afford to prove: the candidate is not taken.
      log.record({DegeneracyKind::candidate_tangent, {}, {face},
                  "a candidate touches S or U exactly where the exact kernel cannot prove it: not taken"});
      ++stats.rejected_walk;
    }
  };
  // `ways`: 0 both ways from `at`; +1 only ahead (`at` starts N), −1 only behind (`at` ends it).
  // Each direction twice: straightest through the vertices it meets, and bending towards S
  // at each of them along the edge of its exit cone (the candidate ahead of `at` runs along
  // U with S on its right, the one behind against it).
  auto consider = [&](const SurfacePoint<K>& at, int face, const V& d, const std::string& origin,
                      int skip_component, int skip_index, int ways = 0) {
    for (int variant = 0; variant < 2; ++variant) consider_once(at, face, d, origin, skip_component, skip_index, ways, variant);
  };

  // Butterflies at convex corners (thesis Fig. 3.4). Targets for bitangents: the corners, then
  // U's ends on the boundary.
  std::vector<SurfacePoint<K>> targets;
  for (const auto& c : U.convex_corners) targets.push_back(c.point);
  for (const auto& comp : U.polylines) {
    targets.push_back(comp.front().point);
    targets.push_back(comp.back().point);
  }
  // Longer than any geodesic across the mesh that does not wind: the butterfly's reach.
  const FT reach = K::from_input(*parse_decimal(round_trip_text(4 * mesh.diagonal() + 1)));
  for (size_t k = 0; k < U.convex_corners.size(); ++k) {
    const ConvexCorner<K>& c = U.convex_corners[k];
    if (c.point.kind != PointKind::face) continue;  // on an edge or vertex: logged by the tracer
    const double li = c.incoming.approx_norm(), lo = c.outgoing.approx_norm();
    if (li == 0 || lo == 0) continue;
    // Directions from U's incoming to its outgoing direction (scaled to about one length):
    // exact rational combinations, so the walks start exactly.
    const V in = K::from_input(*parse_decimal(round_trip_text(1 / li))) * c.incoming;
    const V out = K::from_input(*parse_decimal(round_trip_text(1 / lo))) * c.outgoing;
    const int n = std::max(0, options.directions_per_corner);
    for (int j = 0; j <= n + 1; ++j) {
      const FT t = K::from_input(*parse_decimal(round_trip_text(static_cast<double>(j) / (n + 1))));
      const V d = (FT(1) - t) * in + t * out;
      consider(c.point, c.face, d, "corner " + std::to_string(k) + ", direction " + std::to_string(j), c.component,
               c.index);
    }
    // Bitangents: the geodesics of the butterfly that also pass through another convex corner
    // or an end of U, where validity changes (a neighbour touching U twice). The point-source
    // windows of each half of the butterfly find them: a window holding the other point
    // unfolds c beside it, and the direction from c's image to the point, carried back
    // through the window's ancestry by the hinge maps, is the direction at c.
    if (!options.bitangents) continue;
    for (int half = 0; half < 2; ++half) {
      // The cone from U's incoming direction counter-clockwise to its outgoing one: clockwise
      // from `out` to `in` (and its opposite for the other half).
      const PointSource<K> ps{c.face, c.point.xyz, half == 0 ? out : V(-out), half == 0 ? in : V(-in)};
      WindowStats ws;
      DegeneracyLog quiet;
      std::optional<WindowPropagation<K>> B;
      try {
        B.emplace(mesh, ps, reach, quiet, ws);
      } catch (const std::exception&) {  // a refused exact tie or a degenerate cone: no bitangents here
        continue;
      }
      stats.butterfly_windows += ws.windows_created;
      // The direction at c of a straight geodesic of window w to x (a point of w's face).
      auto back_to_c = [&](const Window<K>& w, const V& x) {
        V d = x - w.source_point;
        for (const Window<K>* y = &w; y->origin == WindowOrigin::through_edge;
             y = &B->windows()[static_cast<size_t>(y->parent)])
          d = mesh.unfold_across(y->halfedge, d);
        return half == 1 ? V(-d) : d;
      };
      // Through the interior vertices the butterfly reaches straight from c: the curves that
      // bend there (quasi-geodesics), nearest first, at most `vertices_per_corner`.
      {
        std::vector<std::pair<double, const PseudoSource<K>*>> reached;
        for (const PseudoSource<K>& q : B->pseudo_sources()) {
          if (q.window < 0 || B->windows()[static_cast<size_t>(q.window)].pseudo_source >= 0) continue;
          reached.emplace_back(K::to_double(q.sigma), &q);
        }
        std::sort(reached.begin(), reached.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        if (reached.size() > static_cast<size_t>(options.vertices_per_corner))
          reached.resize(static_cast<size_t>(options.vertices_per_corner));
        for (const auto& [sigma, q] : reached) {
          const Window<K>& w = B->windows()[static_cast<size_t>(q->window)];
          consider(c.point, c.face, back_to_c(w, mesh.point(q->vertex)),
                   "corner " + std::to_string(k) + " through vertex " + std::to_string(q->vertex), c.component, c.index);
        }
      }
      for (size_t m = 0; m < targets.size(); ++m) {
        if (m == k) continue;
        const SurfacePoint<K>& T = targets[m];
        for (int f : incident_faces(mesh, T)) {
          for (int id : B->windows_in_face(f)) {
            const Window<K>& w = B->windows()[static_cast<size_t>(id)];
            if (w.pseudo_source >= 0) continue;  // through a vertex first: not a straight geodesic from c
            bool holds = false;
            try {
              holds = B->covers(w, T.xyz);
            } catch (const UndecidableSign&) {
            }
            if (!holds) continue;
            consider(c.point, c.face, back_to_c(w, T.xyz), "corner " + std::to_string(k) + " through target " + std::to_string(m),
                     c.component, c.index);
          }
        }
      }
    }
  }
  // At U's ends on the mesh boundary (a curve can touch U there): directions from U's own,
  // turned towards R (on U's right) until the boundary edge.
  for (size_t k = 0; k < U.components.size(); ++k) {
    const auto& comp = U.components[k];
    for (int end = 0; end < 2; ++end) {
      const UpperBoundPiece<K>& piece = end == 0 ? comp.front() : comp.back();
      const PieceEnd how = end == 0 ? piece.end_a : piece.end_b;
      const int h = end == 0 ? piece.edge_a : piece.edge_b;
      if (how != PieceEnd::mesh_boundary || h < 0 || Mesh<K>::face_of(h) != piece.face) continue;
      const UpperBoundPoint<K>& E = end == 0 ? U.polylines[k].front() : U.polylines[k].back();
      if (E.point.kind != PointKind::edge) continue;
      // Along U (for N oriented along U: leaving E at U's start, arriving at its end).
      const V along = piece.b - piece.a;
      const V& n = mesh.normal(piece.face);
      // The boundary edge's direction on R's side (right of `along`).
      V edge = mesh.edge_vector(h);
      if (K::sign(dot<K>(cross<K>(along, edge), n), along.approx_norm() * edge.approx_norm() * n.approx_norm()) ==
          Sign::positive)
        edge = -edge;
      if (end == 1) edge = -edge;  // arriving at E: N comes from inside, against the edge's side
      const double la = along.approx_norm(), le = edge.approx_norm();
      if (la == 0 || le == 0) continue;
      const V a = K::from_input(*parse_decimal(round_trip_text(1 / la))) * along;
      const V e = K::from_input(*parse_decimal(round_trip_text(1 / le))) * edge;
      const int m = std::max(0, options.directions_per_corner);
      for (int j = 0; j <= m; ++j) {  // not the edge itself
        const FT t = K::from_input(*parse_decimal(round_trip_text(static_cast<double>(j) / (m + 1))));
        const V d = (FT(1) - t) * a + t * e;
        SurfacePoint<K> at = E.point;
        at.face = piece.face;
        consider(at, piece.face, d, "end " + std::to_string(end) + " of U's component " + std::to_string(k) +
                                        ", direction " + std::to_string(j),
                 static_cast<int>(k), end == 0 ? 0 : static_cast<int>(U.polylines[k].size()) - 1, end == 0 ? +1 : -1);
      }
    }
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
        const double len = (comp[j].b - comp[j].a).approx_norm();
        if (len > best_len) best_len = len, longest = j;
        ++j;
      }
      const auto& piece = comp[longest];
      if (best_len > 0) {
        SurfacePoint<K> mid;
        mid.kind = PointKind::face;
        mid.face = piece.face;
        mid.xyz = FT(1) / FT(2) * (piece.a + piece.b);
        const auto& tri = mesh.face(piece.face);
        const FT inv = FT(1) / K::from_rational(mesh.normal_norm2(piece.face));
        for (int q = 0; q < 3; ++q)
          mid.bary[static_cast<size_t>(q)] =
              orientation_value<K>(mesh.point(tri[(q + 1) % 3]), mesh.point(tri[(q + 2) % 3]), mid.xyz,
                                   mesh.normal(piece.face)) * inv;
        consider(mid, piece.face, V(piece.b - piece.a), "straight run " + std::to_string(k) + "." + std::to_string(i),
                 -1, -1);
      }
      i = j;
    }
  }
  return best;
}

#define STRAIGHTSTRIP_INSTANTIATE_CANDIDATES(K)                                                               \
  template bool polylines_cross<K>(const Mesh<K>&, const Polyline<K>&, const Polyline<K>&, bool, long, long);  \
  template double area_between<K>(const Mesh<K>&, const Polyline<K>&, const Polyline<K>&, int);                \
  template std::optional<Candidate<K>> best_candidate<K>(const Mesh<K>&, const Polyline<K>&,                 \
                                                         const WindowPropagation<K>&, const typename K::FT&,  \
                                                         const UpperBound<K>&, int, DegeneracyLog&,           \
                                                         CandidateStats&, const CandidateOptions&);
STRAIGHTSTRIP_INSTANTIATE_CANDIDATES(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_CANDIDATES(ExactKernel)

}  // namespace straightstrip
