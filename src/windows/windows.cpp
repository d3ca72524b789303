#include "windows/windows.h"

#include "kernel/predicates.h"
#include "mesh/incidence.h"
#include "tiling/memory_budget.h"

#include "windows/windows_instantiations.h"

#include <algorithm>
#include <map>
#include <unordered_map>
#include <tuple>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace straightstrip {
namespace {

// More windows than this is a runaway propagation (a bug or an absurd δ), not a result.
constexpr long kMaxWindows = 50'000'000;

}  // namespace

template <Kernel K>
struct WindowPropagation<K>::Impl {
  using FT = typename K::FT;
  using V = Vec3<K>;
  using Key = std::vector<std::int32_t>;

  // A vertex reached by a window (or by a pseudo-source fan along one of its edges),
  // waiting to emit its pseudo-source.
  struct VertexEvent {
    int vertex;
    int face;   // a face holding the incoming direction
    V incoming; // direction of arrival, tangent to `face`
    FT sigma;
    int window;
    Key order;
    std::pair<int, std::int64_t> ray_base{0, -1};  // see vertex_ray
    bool along_edge = false;  // reached along a pseudo-source cone's edge (PseudoSource::along_edge)
  };
  struct Emitted {
    int face;
    V incoming;
    FT sigma;
    std::pair<int, std::int64_t> ray_base;
  };
  // A ray leaving vertex c inside the corner of face(halfedge) at c (halfedge starts at c).
  struct FanRay {
    int halfedge;
    V direction;
    bool along_first = false;   // exactly along halfedge (c→x)
    bool along_second = false;  // exactly along the corner's other edge (c→y)
  };

  WindowPropagation<K>& out;
  const Mesh<K>& mesh;
  int side;
  FT delta;
  double delta_d;
  DegeneracyLog& log;
  WindowStats& stats;
  std::vector<int> pending;  // ≥ 0: window id; < 0: −1 − vertex event index
  std::vector<VertexEvent> events;
  std::unordered_map<int, std::vector<Emitted>> emitted;  // by vertex: the pseudo-sources it gave
  const std::vector<SurfacePoint<K>>* source = nullptr;
  const Polyline<K>* source_curve = nullptr;  // S itself (with out.joints_, for source_bends_at)
  std::vector<int> source_vertices;  // the mesh vertices S passes through, sorted
  const std::vector<char>* region = nullptr;  // point-source mode: the faces windows may enter
  int max_bends = -1;                          // point-source mode: see PointSource
  bool orders_windows = true;                  // false in point-source mode: see child_key
  int point_edge = -1;                         // point-source mode: PointSource::on_edge
  std::int64_t outer_rays[2] = {-1, -1};

  Impl(WindowPropagation<K>& o, const Mesh<K>& m, int s, const FT& d, DegeneracyLog& l, WindowStats& st)
      : out(o), mesh(m), side(s), delta(d), delta_d(K::to_double(d)), log(l), stats(st) {}

  // --- signs -----------------------------------------------------------------------------
  template <class F>
  static Sign sg(const FT& v, F&& scale) {
    if constexpr (K::is_exact) {
      return K::sign(v, 0.0);
    } else {
      return K::sign(v, scale());
    }
  }
  FT orient(int f, const V& r, const V& y) const { return dot<K>(cross<K>(r, y), mesh.normal(f)); }
  Sign orient_sign(int f, const V& r, const V& y) const { return turn_sign<K>(r, y, mesh.normal(f)); }
  V point_on(int h, const FT& t) const {
    const V& a = mesh.point(mesh.source(h));
    return a + t * (mesh.point(mesh.target(h)) - a);
  }

  // --- window geometry --------------------------------------------------------------------
  // The constraints "x is in w" as values that are ≥ 0 inside: right of ray 0, left of ray 1,
  // and (linear) in front of the source line.
  static int constraint_count(const Window<K>& w) { return w.kind == WindowKind::linear ? 3 : 2; }
  FT constraint(const Window<K>& w, int i, const V& x) const {
    if (i == 2) return dot<K>(x - w.source_point, w.axis);
    const FT o = orient(w.face, w.dir[i], x - w.base[i]);
    return i == 0 ? FT(-o) : o;
  }
  double constraint_scale(const Window<K>& w, int i, const V& x) const {
    if (i == 2) return (x - w.source_point).approx_norm() * w.axis.approx_norm();
    return w.dir[i].approx_norm() * (x - w.base[i]).approx_norm() * mesh.normal(w.face).approx_norm();
  }
  // Constraint i's sign at x when the coordinates' double enclosures decide it (exact kernel:
  // no exact value is made; docs/exactness.md §3.2).
  std::optional<Sign> enclosed_constraint_sign(const Window<K>& w, int i, const V& x) const {
    if constexpr (K::is_exact) {
      const Enclosure3 ex = enclose<K>(x);
      if (i == 2) {
        const auto s = dot(ex - enclose<K>(w.source_point), enclose<K>(w.axis)).sign();
        return s ? std::optional<Sign>(static_cast<Sign>(*s)) : std::nullopt;
      }
      const auto s = enclosed_turn_sign(enclose<K>(w.dir[i]), ex - enclose<K>(w.base[i]), enclose<K>(mesh.normal(w.face)));
      if (s) return i == 0 ? -*s : *s;
    }
    return std::nullopt;
  }
  // The constraints of w at x, each value made only when it is asked for: its sign, when the
  // enclosures do not decide it, or the value itself (where a boundary crosses an edge).
  struct ConstraintsAt {
    const Impl& impl;
    const Window<K>& w;
    const V& x;
    mutable std::optional<FT> g[3];
    int count() const { return constraint_count(w); }
    const FT& value(int i) const {
      if (!g[i]) g[i] = impl.constraint(w, i, x);
      return *g[i];
    }
    Sign sign(int i) const {
      if (const auto s = impl.enclosed_constraint_sign(w, i, x)) return *s;
      return sg(value(i), [&] { return impl.constraint_scale(w, i, x); });
    }
    std::optional<Sign> sign_if_apart(int i) const {
      if (const auto s = impl.enclosed_constraint_sign(w, i, x)) return s;
      return K::sign_if_apart(value(i), impl.constraint_scale(w, i, x));
    }
  };
  ConstraintsAt constraints(const Window<K>& w, const V& x) const { return ConstraintsAt{*this, w, x, {}}; }
  // Signs of the constraints at x.
  // A ray's own base point is on the ray by construction (an exact zero the exact kernel
  // would otherwise prove in its square-root field): that sign is taken, not computed.
  int constraint_signs(const Window<K>& w, const V& x, Sign s[3]) const {
    const ConstraintsAt g = constraints(w, x);
    const int n = g.count();
    for (int i = 0; i < n; ++i) s[i] = i < 2 && same_point(x, w.base[i]) ? Sign::zero : g.sign(i);
    return n;
  }
  // A strip of S and a mesh vertex that is an end of its own segment (S passes through the
  // vertex): the vertex lies on S's line by construction. Its distance from the line is
  // exactly zero, which the exact kernel could not afford to prove when the segment's other
  // end came from a long chain of unfoldings.
  // So is it, in a window propagated from that strip, for any vertex S reaches straight from
  // the segment (S's points between them are edge crossings) when the window crossed the
  // same edges as S on the way and then only edges ending at the vertex: unfolding across
  // an edge keeps the edge's end points where they are, so the window's image of S's line
  // is S's own, and the vertex's image is the vertex.
  bool own_vertex(const Window<K>& w, int vertex) const {
    if (w.kind != WindowKind::linear || !source || w.segment < 0) return false;
    if (!std::binary_search(source_vertices.begin(), source_vertices.end(), vertex)) return false;
    std::vector<int> path;  // edges crossed from the strip outwards
    const Window<K>* y = &w;
    while (y->origin == WindowOrigin::through_edge) {
      path.push_back(mesh.edge_key(y->halfedge));
      if (y->parent < 0) return false;
      y = &out.windows_[static_cast<size_t>(y->parent)];
    }
    if (y->origin != WindowOrigin::source_segment || y->segment != w.segment) return false;
    std::reverse(path.begin(), path.end());
    const auto& P = *source;
    const long n = static_cast<long>(P.size());
    for (const long step : {1L, -1L}) {
      size_t crossed = 0;
      for (long j = step > 0 ? w.segment + 1 : w.segment; j >= 0 && j < n; j += step) {
        const SurfacePoint<K>& X = P[static_cast<size_t>(j)];
        if (X.kind == PointKind::vertex) {
          if (X.vertex != vertex) break;
          for (size_t k = crossed; k < path.size(); ++k)
            if (mesh.source(path[k]) != vertex && mesh.target(path[k]) != vertex) return false;
          return true;
        }
        if (X.kind != PointKind::edge) continue;  // the user's point inside a face
        if (crossed >= path.size() || path[crossed] != mesh.edge_key(X.halfedge)) break;
        ++crossed;
      }
    }
    return false;
  }
  // The side of S's line a vertex of w's face lies on (g[2]'s sign).
  Sign line_side(const Window<K>& w, int vertex) const {
    if (own_vertex(w, vertex)) return Sign::zero;
    return constraints(w, mesh.point(vertex)).sign(2);
  }
  // Outside by one constraint is outside, whatever the others say: the constraints apart from
  // zero are asked first, so that an exact zero in another (a point on S's line, g[2]) need
  // not be proved, or refused, for a point another constraint already puts outside.
  bool covers(const Window<K>& w, const V& x) const {
    const ConstraintsAt g = constraints(w, x);
    const int n = g.count();
    bool near_zero[3] = {false, false, false};
    for (int i = 0; i < n; ++i) {
      if (i < 2 && same_point(x, w.base[i])) continue;  // on its own ray: zero, not outside
      const std::optional<Sign> s = g.sign_if_apart(i);
      if (!s) near_zero[i] = true;
      else if (*s == Sign::negative) return false;
    }
    for (int i = 0; i < n; ++i)
      if (near_zero[i] && g.sign(i) == Sign::negative) return false;
    return true;
  }
  FT distance_in(const Window<K>& w, const V& x) const {
    if (w.kind == WindowKind::linear) return dot<K>(x - w.source_point, w.axis) * w.inv_norm;
    const V r = x - w.source_point;
    return w.sigma + K::sqrt(dot<K>(r, r));
  }
  // Is d(x) ≤ δ in window w? Vertex windows compare squares: no root for a decision.
  bool within_delta(const Window<K>& w, const V& x) const {
    if (w.kind == WindowKind::linear) {
      const FT v = dot<K>(x - w.source_point, w.axis) * w.inv_norm - delta;
      return sg(v, [&] { return delta_d + (x - w.source_point).approx_norm(); }) != Sign::positive;
    }
    const FT room = delta - w.sigma;
    if (sg(room, [&] { return delta_d + std::abs(K::to_double(w.sigma)); }) == Sign::negative) return false;
    const V r = x - w.source_point;
    const FT v = dot<K>(r, r) - room * room;
    return sg(v, [&] { return r.approx_norm() * r.approx_norm() + delta_d * delta_d; }) != Sign::positive;
  }
  // Is the smallest distance on the segment [p, q] of w's face ≤ δ?
  bool segment_within_delta(const Window<K>& w, const V& p, const V& q) const {
    if (within_delta(w, p) || within_delta(w, q)) return true;
    if (w.kind == WindowKind::linear) return false;  // linear along the segment: ends suffice
    const V pq = q - p;
    const FT num = dot<K>(w.source_point - p, pq), den = dot<K>(pq, pq);
    const double sc = (w.source_point - p).approx_norm() * pq.approx_norm() + pq.approx_norm() * pq.approx_norm();
    if (sg(num, [&] { return sc; }) != Sign::positive || sg(num - den, [&] { return sc; }) != Sign::negative)
      return false;
    return within_delta(w, p + (num / den) * pq);
  }

  // The part [lo, hi] of edge e (a halfedge of w's face) inside w; nullopt when empty or a
  // single point.
  // `skip` masks constraints already accounted for by the caller, who may also narrow the
  // edge to [lo, hi] beforehand.
  // Where each end of a clipped interval comes from: a constraint 0, 1, 2 of the window, the
  // end of the edge (kEdgeEnd), or the S point j (kSourcePoint − j) for the caller's bound.
  static constexpr int kEdgeEnd = -1;
  static constexpr int kSourcePoint = -10;
  struct Clipped {
    FT lo, hi;
    int lo_from = kEdgeEnd, hi_from = kEdgeEnd;
  };
  std::optional<Clipped> clip(const Window<K>& w, int e, FT lo = FT(0), FT hi = FT(1), bool lo_set = false,
                              bool hi_set = false, unsigned skip = 0, int given_from = kEdgeEnd) const {
    int lo_from = lo_set ? given_from : kEdgeEnd, hi_from = hi_set ? given_from : kEdgeEnd;
    const V& u = mesh.point(mesh.source(e));
    const V& x = mesh.point(mesh.target(e));
    const ConstraintsAt gu = constraints(w, u), gx = constraints(w, x);
    const int n = gu.count();
    // An exact tie here is a vertex exactly on a window's boundary, or two boundaries
    // crossing the edge at one point, which the exact kernel could not prove: say which.
    auto at = [&](auto&& what, auto&& decide) {
      try {
        return decide();
      } catch (const UndecidableSign& tie) {
        throw UndecidableSign(std::string(tie.what()) + " (" + what() + ", window " + std::to_string(w.id) + " in face " +
                              std::to_string(w.face) + ", edge " + std::to_string(mesh.source(e)) + "–" +
                              std::to_string(mesh.target(e)) + ")");
      }
    };
    for (int i = 0; i < n; ++i) {
      if (skip & (1u << i)) continue;
      auto on_boundary = [&](int v) {
        return [&, v] { return "is vertex " + std::to_string(v) + " on boundary " + std::to_string(i); };
      };
      auto sign_at = [&](int v, const ConstraintsAt& g) {
        if (i == 2 && own_vertex(w, v)) return Sign::zero;
        return at(on_boundary(v), [&] { return g.sign(i); });
      };
      const Sign su = sign_at(mesh.source(e), gu);
      const Sign sx = sign_at(mesh.target(e), gx);
      // The edge lies along a boundary ray: beyond it the window holds that ray only (a window
      // of width zero, whose arc about a pseudo-source would be a single point), and the
      // window on the ray's other side holds the far face.
      if (i < 2 && su == Sign::zero && sx == Sign::zero) return std::nullopt;
      if (su != Sign::negative && sx != Sign::negative) continue;
      if (su == Sign::negative && sx == Sign::negative) return std::nullopt;
      // A constraint line exactly through an end point crosses the edge there: say so
      // rationally (the quotient would be an exact 0 or 1 that only a costly exact-zero test
      // could recognise later).
      const FT t = su == Sign::zero ? FT(0) : sx == Sign::zero ? FT(1) : FT(gu.value(i) / (gu.value(i) - gx.value(i)));
      auto against = [&](int other) {
        return [&, other] {
          return "where boundaries " + std::to_string(i) + " and " + std::to_string(other) + " cross the edge";
        };
      };
      if (su == Sign::negative) {
        if (!lo_set || at(against(lo_from), [&] { return sg(t - lo, [] { return 1.0; }); }) == Sign::positive)
          lo = t, lo_from = i;
        lo_set = true;
      } else {
        if (!hi_set || at(against(hi_from), [&] { return sg(t - hi, [] { return 1.0; }); }) == Sign::negative)
          hi = t, hi_from = i;
        hi_set = true;
      }
    }
    if (at([&] { return "whether boundaries " + std::to_string(lo_from) + " and " + std::to_string(hi_from) + " leave a part of the edge"; },
           [&] { return sg(hi - lo, [] { return 1.0; }); }) != Sign::positive)
      return std::nullopt;
    return Clipped{lo, hi, lo_from, hi_from};
  }

  // --- ray identities ---------------------------------------------------------------------------
  // Boundary rays that are one line get one id (see Window::ray_id). Keys: (tag, a, b, c).
  using RayKey = std::tuple<int, long, long, int>;
  std::map<RayKey, std::int64_t> ray_ids;
  std::int64_t ray_id(const RayKey& key) {
    auto it = ray_ids.find(key);
    if (it != ray_ids.end()) return it->second;
    const std::int64_t id = static_cast<std::int64_t>(ray_ids.size());
    ray_ids.emplace(key, id);
    return id;
  }
  std::int64_t fresh_ray() { return ray_id({9, static_cast<long>(ray_ids.size()), 0, 0}); }
  bool non_flat_interior(int v) const { return !mesh.is_boundary_vertex(v) && mesh.kind(v) != VertexKind::flat; }
  // The perpendicular to S at its point j, as a boundary of segment `segment`'s strip: one line
  // for both segments unless S bends there (a non-flat vertex, or a joint of a severed S).
  std::int64_t perpendicular_ray(int j, int segment) {
    const bool bends = source_bends_at(mesh, *source_curve, out.joints_, static_cast<size_t>(j));
    return ray_id({2, j, bends ? segment : -1, 0});
  }
  // A ray from vertex x, beside it on side `lr` (0 left of x, 1 right), given where the
  // window's split there started (`base_tag` 0: a window id, 1: a ray id).
  std::int64_t vertex_ray(int x, int base_tag, std::int64_t base, int lr) {
    if (!non_flat_interior(x)) lr = 2;  // flat: both sides continue on one line
    return ray_id({3 + base_tag, x, static_cast<long>(base), lr});
  }

  // --- window creation --------------------------------------------------------------------
  int add(Window<K> w) {
    if (static_cast<long>(out.windows_.size()) >= kMaxWindows) {
      throw std::runtime_error("window propagation exceeded " + std::to_string(kMaxWindows) +
                               " windows: δ is far too large for this mesh, or the propagation runs away");
    }
    w.id = static_cast<int>(out.windows_.size());
    out.windows_.push_back(std::move(w));
    ++stats.windows_created;
    pending.push_back(out.windows_.back().id);
    stats.peak_windows = std::max(stats.peak_windows, pending.size());
    return out.windows_.back().id;
  }

  // Whether vertex x of w's face lies exactly on w's ray r, as decided when w's face was
  // processed (the stored window's bits: process() works on a copy).
  bool on_ray(const Window<K>& w, int r, int x) const {
    const auto& tri = mesh.face(w.face);
    for (int k = 0; k < 3; ++k)
      if (tri[k] == x) return (out.windows_[static_cast<size_t>(w.id)].ray_vertices[static_cast<size_t>(r)] >> k) & 1u;
    return false;
  }
  // The window that w's part [lo, hi] of edge e (of w's face) becomes in the twin face.
  void through_edge(const Window<K>& w, int e, const Clipped& piece, Key order) {
    const FT& lo = piece.lo;
    const FT& hi = piece.hi;
    const int k = mesh.twin(e);
    if (region && !(*region)[static_cast<size_t>(Mesh<K>::face_of(k))]) return;
    Window<K> c;
    c.bends = w.bends;
    // The child's ray 0 starts at the interval's hi end (seen from the twin, parameters run
    // backwards), ray 1 at its lo end.
    auto end_vertex = [&](const FT& t) {
      if (sg(t, [] { return 1.0; }) == Sign::zero) return mesh.source(e);
      if (sg(t - FT(1), [] { return 1.0; }) == Sign::zero) return mesh.target(e);
      return -1;
    };
    // `ray`: w's ray on the same side as the end (0 at hi, 1 at lo).
    auto id_for = [&](int from, int x, int lr, int ray) -> std::int64_t {
      if (x >= 0 && non_flat_interior(x)) {
        // A ray that starts at x (beyond x, crossing the edges of x's star) goes on as one
        // line, whether the clip names the ray or the edge's end (the same point): with a new
        // id per face of the star, one geodesic had several, and a window and the fan sector
        // beside it compared that line with itself (an exact tie).
        if (w.ray_start[static_cast<size_t>(ray)] == x) return w.ray_id[static_cast<size_t>(ray)];
        // A ray through x ends the interval at the edge's end, where the clip names the edge,
        // not the ray: it is still the ray (the vertex was found on it, Window::ray_vertices),
        // whose two sides beyond x are the lines the pseudo-source's fan at x has too.
        if (from == kEdgeEnd && on_ray(w, ray, x)) from = ray;
        // Exactly at a non-flat vertex: the two sides go on as different lines.
        return from == 0 || from == 1 ? vertex_ray(x, 1, w.ray_id[from], lr) : vertex_ray(x, 0, w.id, lr);
      }
      if (from == 0 || from == 1) return w.ray_id[from];
      if (from <= kSourcePoint) return perpendicular_ray(kSourcePoint - from, w.segment);
      if (x >= 0) return vertex_ray(x, 0, w.id, 2);
      return fresh_ray();
    };
    const int x_hi = end_vertex(hi), x_lo = end_vertex(lo);
    c.ray_id[0] = id_for(piece.hi_from, x_hi, 1, 0);
    c.ray_id[1] = id_for(piece.lo_from, x_lo, 0, 1);
    c.ray_start = {x_hi, x_lo};
    c.dominated = w.dominated;
    c.parent = w.id;
    c.kind = w.kind;
    c.origin = WindowOrigin::through_edge;
    c.face = Mesh<K>::face_of(k);
    c.halfedge = k;
    c.b0 = FT(1) - hi;
    c.b1 = FT(1) - lo;
    c.source_point = mesh.carry_point(e, w.source_point);
    c.inv_norm = w.inv_norm;
    c.sigma = w.sigma;
    c.pseudo_source = w.pseudo_source;
    c.source_event = w.source_event;
    c.segment = w.segment;
    c.base[0] = point_on(k, c.b0);
    c.base[1] = point_on(k, c.b1);
    if (w.kind == WindowKind::linear) {
      c.axis = mesh.unfold_across(e, w.axis);
      c.dir[0] = c.axis;
      c.dir[1] = c.axis;
    } else {
      c.dir[0] = c.base[0] - c.source_point;
      c.dir[1] = c.base[1] - c.source_point;
    }
    c.order = std::move(order);
    add(std::move(c));
  }

  // A child's key: its parent's with its rank appended. A point source's windows go unkeyed
  // (orders_windows): no stage orders a butterfly's windows, and keys grow with the depth of
  // the propagation, so copying them into every window would cost more than the windows.
  Key child_key(const Key& parent, int rank) const {
    if (!orders_windows) return {};
    Key k = parent;
    k.push_back(rank);
    return k;
  }

  // A vertex x of w's face inside w's closed cone (exactly on a ray: logged). Returns
  // whether it is a spherical split (the windows on its two sides overlap beyond it).
  bool reach_vertex(const Window<K>& w, int x, const Sign s[3], Key order) {
    if (s[0] == Sign::zero || s[1] == Sign::zero) {
      log.record({DegeneracyKind::window_edge_through_vertex, {x}, {w.face},
                  "a window boundary passes exactly through the vertex: taken as reached (closed window)"});
    }
    if (mesh.is_boundary_vertex(x)) return false;
    if (!within_delta(w, mesh.point(x))) return false;
    ++stats.splits;
    if (mesh.kind(x) == VertexKind::flat) return false;  // the split halves continue straight
    note_vertex(order, mesh.kind(x));
    V incoming = w.kind == WindowKind::linear ? w.axis : V(mesh.point(x) - w.source_point);
    // Exactly on ray 0: the neighbour on the left has it on its ray 1 and emits it; emitting
    // from both would lay the same cone twice.
    // (S's two end perpendiculars have no neighbour beyond them.)
    if (s[0] == Sign::zero && s[1] != Sign::zero && w.ray_id[0] != outer_rays[0] && w.ray_id[0] != outer_rays[1])
      return mesh.kind(x) == VertexKind::spherical;
    VertexEvent ev{x, w.face, incoming, distance_in(w, mesh.point(x)), w.id, std::move(order)};
    if (s[0] == Sign::zero || s[1] == Sign::zero) ev.ray_base = {1, w.ray_id[s[0] == Sign::zero ? 0 : 1]};
    else ev.ray_base = {0, w.id};
    queue_event(std::move(ev));
    return mesh.kind(x) == VertexKind::spherical;
  }
  // A spherical vertex reached (its event's key): beyond it the windows on its two sides
  // overlap (WindowPropagation::spherical_split_keys).
  // A non-flat vertex reached (its event's key): beyond it the windows on its two sides
  // unfold differently, and beyond a spherical one they overlap
  // (WindowPropagation::non_flat_keys, spherical_split_keys).
  void note_vertex(const Key& key, VertexKind kind) {
    if (kind == VertexKind::flat || kind == VertexKind::boundary) return;
    if (orders_windows) out.non_flat_keys_.push_back(key);
    if (kind != VertexKind::spherical) return;
    ++stats.spherical_splits;
    if (orders_windows) out.spherical_keys_.push_back(key);
  }

  void queue_event(VertexEvent ev) {
    // The same pseudo-source reached twice (by the two windows that share a boundary ray
    // through it): emit it once. A vertex reached twice from one earlier pseudo-source, at
    // two distances (butterflies bending at a vertex reached along two paths), arrives along
    // one direction: the direction test is an exact zero, which the square-root field proved
    // at up to seconds a time on the hat, while the distances are apart and say so at once.
    // So both are first asked only what is cheap to tell.
    auto apart = [](const FT& v, double scale) {
      const std::optional<Sign> s = K::sign_if_apart(v, scale);
      return s && *s != Sign::zero;
    };
    // Reached along one boundary ray from either of its sides (one ray id: one line, e.g. a
    // cone's edge along a mesh edge and a strip's perpendicular up that edge), the vertex may
    // be reached in the two faces beside the ray: one arrival when the distances agree.
    auto one_ray = [&](const Emitted& e) {
      return e.ray_base.first == 1 && ev.ray_base.first == 1 && e.ray_base.second >= 0 &&
             e.ray_base.second == ev.ray_base.second;
    };
    for (const Emitted& e : emitted[ev.vertex]) {
      const bool along_one_ray = one_ray(e);
      if (e.face != ev.face && !along_one_ray) continue;
      const FT dsigma = e.sigma - ev.sigma;
      const double sigma_scale = delta_d + std::abs(K::to_double(ev.sigma));
      if (apart(dsigma, sigma_scale)) continue;  // the common case: not even the turn is made
      if (along_one_ray) {
        if (sg(dsigma, [&] { return sigma_scale; }) != Sign::zero) continue;
        return;
      }
      const FT turn = orient(ev.face, e.incoming, ev.incoming);
      const double turn_scale = e.incoming.approx_norm() * ev.incoming.approx_norm() * mesh.normal(ev.face).approx_norm();
      if (apart(turn, turn_scale)) continue;
      if (sg(turn, [&] { return turn_scale; }) != Sign::zero) continue;
      if (sg(dot<K>(e.incoming, ev.incoming), [&] { return e.incoming.approx_norm() * ev.incoming.approx_norm(); }) !=
          Sign::positive)
        continue;
      if (sg(dsigma, [&] { return sigma_scale; }) != Sign::zero) continue;
      return;
    }
    emitted[ev.vertex].push_back({ev.face, ev.incoming, ev.sigma, ev.ray_base});
    events.push_back(std::move(ev));
    pending.push_back(-static_cast<int>(events.size()));
  }

  // --- rays round a vertex ------------------------------------------------------------------
  // Carries direction d (tangent to face f, at f's corner c) round c, counter-clockwise
  // (turn = +1) or clockwise (−1) by hinge maps, until a face's closed corner holds it.
  FanRay carry_round(int c, int f, V d, int turn) const {
    int k = mesh.halfedge_from(f, c);
    const int limit = 2 * mesh.num_faces() + 4;
    for (int steps = 0; steps < limit; ++steps) {
      const int g = Mesh<K>::face_of(k);
      const V e1 = mesh.edge_vector(k);
      const V e2 = mesh.point(mesh.source(Mesh<K>::prev(k))) - mesh.point(c);
      const Sign s1 = orient_sign(g, e1, d), s2 = orient_sign(g, d, e2);
      if (s1 != Sign::negative && s2 != Sign::negative) return FanRay{k, d, s1 == Sign::zero, s2 == Sign::zero};
      if (turn > 0) {
        const int p = Mesh<K>::prev(k);
        d = mesh.unfold_across(p, d);
        k = mesh.twin(p);
      } else {
        d = mesh.unfold_across(k, d);
        k = Mesh<K>::next(mesh.twin(k));
      }
      if (k < 0) break;
    }
    throw std::logic_error("window propagation: no face round vertex " + std::to_string(c) + " holds a carried ray");
  }

  // Emits the pseudo-source at c with distance sigma: sector windows in the faces round c
  // from ray `from` counter-clockwise to ray `to`, and the vertices at the far ends of the
  // edges strictly inside that cone (reached along those edges).
  // Bit k of face g's corners for vertex v (0 when v is not one, or v < 0).
  unsigned corner_bit(int g, int v) const {
    const auto& tri = mesh.face(g);
    for (int k = 0; k < 3; ++k)
      if (v >= 0 && tri[k] == v) return 1u << k;
    return 0;
  }
  void emit_fan(int c, const FT& sigma, const FanRay& from, const FanRay& to, int parent, const Key& order,
                int source_vertex_index, std::int64_t left_ray, std::int64_t right_ray) {
    ++stats.pseudo_sources;
    out.pseudo_sources_.push_back({c, sigma, parent, mesh.kind(c)});
    const int event = static_cast<int>(out.pseudo_sources_.size()) - 1;
    if (max_bends >= 0 && parent >= 0 && out.windows_[parent].bends >= max_bends) return;
    const std::int32_t bends = parent >= 0 ? out.windows_[parent].bends + 1 : 0;
    if (from.along_first || from.along_second || to.along_first || to.along_second) {
      log.record({DegeneracyKind::window_edge_through_vertex, {c}, {Mesh<K>::face_of(from.halfedge)},
                  "a pseudo-source cone boundary runs exactly along a mesh edge: the edge's far vertex is reached"});
    }
    struct Piece {
      int k;
      V from, to;
      int reached;  // vertex reached along the piece's counter-clockwise edge, or −1
    };
    std::vector<Piece> pieces;
    const int g_to = Mesh<K>::face_of(to.halfedge);
    int k = from.halfedge;
    V start = from.direction;
    int edge_vertex_before = from.along_first ? mesh.target(k) : -1;
    const int limit = 2 * mesh.num_faces() + 4;
    for (int steps = 0;; ++steps) {
      if (steps > limit) throw UnsupportedVertex("window propagation: a pseudo-source cone wraps round vertex " + std::to_string(c));
      const int g = Mesh<K>::face_of(k);
      const V e2 = mesh.point(mesh.source(Mesh<K>::prev(k))) - mesh.point(c);
      bool last = false;
      if (g == g_to) {
        if (steps > 0) {
          last = true;
        } else {
          const Sign o = orient_sign(g, start, to.direction);
          if (o == Sign::zero) {
            log.record({DegeneracyKind::zero_width_window, {c}, {g},
                        "the pseudo-source cone has width zero: no window emitted"});
            --stats.pseudo_sources;
            out.pseudo_sources_.pop_back();
            return;
          }
          last = o == Sign::positive;
        }
      }
      if (last) {
        pieces.push_back({k, start, to.direction, to.along_second ? mesh.source(Mesh<K>::prev(k)) : -1});
        break;
      }
      const int y = mesh.source(Mesh<K>::prev(k));
      pieces.push_back({k, start, e2, y});
      const int p = Mesh<K>::prev(k);
      k = mesh.twin(p);
      if (k < 0) throw std::logic_error("window propagation: a pseudo-source fan reached the boundary at vertex " + std::to_string(c));
      start = mesh.edge_vector(k);
    }
    // Order: left to right seen from c looking out, that is clockwise: reverse the list.
    int rank = 0;
    const int np = static_cast<int>(pieces.size());
    std::vector<int> made;
    std::int64_t edge_ray = left_ray;  // the ray between the last window made and the next
    auto reach_along = [&](int x, int face, int rank_x) {
      if (x < 0 || mesh.is_boundary_vertex(x)) return;
      const V r = mesh.point(x) - mesh.point(c);
      const FT room = delta - sigma;
      if (sg(room, [&] { return delta_d; }) == Sign::negative) return;
      if (sg(dot<K>(r, r) - room * room, [&] { return r.approx_norm() * r.approx_norm() + delta_d * delta_d; }) ==
          Sign::positive)
        return;
      ++stats.splits;
      if (mesh.kind(x) == VertexKind::flat) return;
      VertexEvent ev{x, face, r, sigma + K::sqrt(dot<K>(r, r)), parent, child_key(order, rank_x)};
      ev.ray_base = {1, edge_ray};
      ev.along_edge = true;
      queue_event(std::move(ev));
      note_vertex(child_key(order, rank_x), mesh.kind(x));
    };
    const bool dominated = (parent >= 0 && out.windows_[parent].dominated) || mesh.kind(c) == VertexKind::spherical;
    for (int i = np - 1; i >= 0; --i) {
      const Piece& pc = pieces[i];
      reach_along(pc.reached, Mesh<K>::face_of(pc.k), rank++);
      const int g = Mesh<K>::face_of(pc.k);
      if (orient_sign(g, pc.from, pc.to) != Sign::positive) {  // zero width (a ray along an edge)
        ++rank;
        continue;
      }
      Window<K> w;
      w.parent = parent;
      w.kind = WindowKind::vertex;
      w.origin = WindowOrigin::fan_sector;
      w.bends = bends;
      w.face = g;
      w.halfedge = -1;
      w.base[0] = mesh.point(c);
      w.base[1] = mesh.point(c);
      w.dir[0] = pc.to;
      w.dir[1] = pc.from;
      w.source_point = mesh.point(c);
      w.sigma = sigma;
      w.pseudo_source = c;
      w.source_event = event;
      w.segment = parent >= 0 ? out.windows_[parent].segment : source_vertex_index;
      w.order = child_key(order, rank++);
      w.ray_start = {c, c};
      // Corners of g on the rays, known by construction (Window::ray_vertices): c on both, and
      // the far end of the edge a ray runs along (the fan's pieces meet on edges out of c).
      // A window beyond that end then gives the line through it the ray id that the fan of
      // that vertex gives it too (through_edge's id_for), so that no stage compares the line
      // with itself: an exact zero the exact kernel could not always prove (the 300-face
      // terrain's upper bound met one, README "Robustness").
      const int along_from = i > 0 ? pieces[static_cast<size_t>(i) - 1].reached : edge_vertex_before;
      w.ray_vertices[0] = static_cast<std::uint8_t>(corner_bit(g, c) | corner_bit(g, pc.reached));
      w.ray_vertices[1] = static_cast<std::uint8_t>(corner_bit(g, c) | corner_bit(g, along_from));
      w.ray_id[0] = edge_ray;
      w.ray_id[1] = i == 0 ? right_ray : fresh_ray();
      edge_ray = w.ray_id[1];
      w.dominated = dominated;
      made.push_back(add(std::move(w)));
    }
    reach_along(edge_vertex_before, Mesh<K>::face_of(from.halfedge), rank++);
  }

  void emit_pseudo_source(const VertexEvent& ev) {
    const size_t index = out.pseudo_sources_.size();  // the one emit_fan records first
    emit(ev);
    out.pseudo_sources_[index].along_edge = ev.along_edge;
  }
  void emit(const VertexEvent& ev) {
    const VertexKind kind = mesh.kind(ev.vertex);
    const FanRay ccw = carry_round(ev.vertex, ev.face, ev.incoming, +1);
    const FanRay cw = carry_round(ev.vertex, ev.face, ev.incoming, -1);
    // In angle φ from the backward ray, counter-clockwise: ccw is at π, cw at Θ − π.
    if (kind == VertexKind::saddle) {
      emit_fan(ev.vertex, ev.sigma, ccw, cw, ev.window, ev.order, -1,
               vertex_ray(ev.vertex, ev.ray_base.first, ev.ray_base.second, 0),
               vertex_ray(ev.vertex, ev.ray_base.first, ev.ray_base.second, 1));
    } else {
      if (compare(mesh.total_turn(ev.vertex), Turn<K>::half()) != Sign::positive) {
        throw UnsupportedVertex("window propagation: spherical vertex " + std::to_string(ev.vertex) +
                                " has total angle at most π, which this implementation does not handle (a spike: smooth the mesh there)");
      }
      emit_fan(ev.vertex, ev.sigma, cw, ccw, ev.window, ev.order, -1, fresh_ray(), fresh_ray());
    }
  }

  // --- one window in its face ---------------------------------------------------------------
  void process(int id) {
    ++stats.faces_visited;
    const Window<K> w = out.windows_[id];  // copy: add() may reallocate
    const int f = w.face;
    struct Item {
      bool is_vertex;
      int element;  // halfedge of f, or vertex
      int chain = 0;  // clockwise index round f, to break ties
    };
    // The part of edge e inside w (nullopt: none, or e lies on S's line and carries nothing).
    auto edge_piece = [&](int e) -> std::optional<Clipped> {
      if (w.origin == WindowOrigin::source_segment) {
        const Sign a = line_side(w, mesh.source(e)), b = line_side(w, mesh.target(e));
        if (a == Sign::zero && b == Sign::zero) return std::nullopt;
        std::optional<Clipped> piece;
        if (through_source_point(w, e, piece)) return piece;
      }
      return clip(w, e);
    };
    std::optional<Clipped> pieces[3];
    std::vector<Item> items;
    if (w.origin == WindowOrigin::through_edge) {
      const int h = w.halfedge;
      // Clockwise from source(h): prev(h), its source c, next(h).
      items = {{false, Mesh<K>::prev(h), 0}, {true, mesh.source(Mesh<K>::prev(h)), 0}, {false, Mesh<K>::next(h), 0}};
    } else if (w.origin == WindowOrigin::fan_sector) {
      items = {{false, Mesh<K>::next(mesh.halfedge_from(f, w.pseudo_source)), 0}};
    } else if (w.origin == WindowOrigin::point_sector) {
      // Clockwise round f from where ray 0 leaves it: seen from a point inside, the face's
      // boundary turns monotonically, so this is left to right across the cone.
      const auto& tri = mesh.face(f);
      int start = -1;
      bool at_vertex = false;
      for (int k = 0; k < 3 && start < 0; ++k) {
        const V a = mesh.point(tri[k]) - w.source_point, b = mesh.point(tri[(k + 1) % 3]) - w.source_point;
        const Sign sa = orient_sign(f, a, w.dir[0]), sb = orient_sign(f, w.dir[0], b);
        if (sa != Sign::negative && sb == Sign::positive) {
          start = k;
          at_vertex = sa == Sign::zero;
        }
      }
      if (start < 0) throw std::logic_error("window propagation: a point source's ray leaves its face nowhere");
      std::vector<Item> cycle;  // clockwise from edge `start`: edge k, vertex k, edge k − 1, ...
      for (int i = 0; i < 3; ++i) {
        const int k = ((start - i) % 3 + 3) % 3;
        cycle.push_back({false, 3 * f + k, 0});
        cycle.push_back({true, tri[k], 0});
      }
      if (at_vertex) std::rotate(cycle.begin(), cycle.begin() + 1, cycle.end());
      if (point_edge >= 0)  // the point's own edge: the cone meets it at the point only
        cycle.erase(std::remove_if(cycle.begin(), cycle.end(),
                                   [&](const Item& it) { return !it.is_vertex && it.element == point_edge; }),
                    cycle.end());
      items = std::move(cycle);
    } else {
      // A strip of S: every edge and vertex of f, sorted left to right across the strip, i.e.
      // by the exact position along base0 → base1 of the vertex, or of the middle of the
      // edge's part inside the strip (the edge's own middle can lie beyond a vertex that the
      // part inside the strip precedes); ties in clockwise order round f.
      // Beside a joint (beside_joint), from the line's own point along its own direction.
      const auto seg = static_cast<size_t>(w.segment);
      const V along = beside_joint(seg) ? V(cross<K>(w.axis, mesh.normal(f))) : V(w.base[1] - w.base[0]);
      const V& from = beside_joint(seg) ? w.source_point : w.base[0];
      std::vector<FT> position;
      for (int i = 0; i < 3; ++i) {
        const int e = 3 * f + i;
        pieces[i] = edge_piece(e);
        const V mid = pieces[i] ? FT(1) / FT(2) * (point_on(e, pieces[i]->lo) + point_on(e, pieces[i]->hi))
                                : FT(1) / FT(2) * (mesh.point(mesh.source(e)) + mesh.point(mesh.target(e)));
        items.push_back({false, e, -2 * i});
        position.push_back(dot<K>(mid - from, along));
        items.push_back({true, mesh.source(e), -2 * i + 1});
        position.push_back(dot<K>(mesh.point(mesh.source(e)) - from, along));
      }
      std::vector<size_t> index{0, 1, 2, 3, 4, 5};
      const double scale = along.approx_norm() * (along.approx_norm() + 1.0);
      std::stable_sort(index.begin(), index.end(), [&](size_t a, size_t b) {
        const Sign c = sg(position[a] - position[b], [&] { return scale; });
        return c == Sign::zero ? items[a].chain < items[b].chain : c == Sign::negative;
      });
      std::vector<Item> sorted;
      for (size_t k : index) sorted.push_back(items[k]);
      items = std::move(sorted);
    }
    struct Child {
      int e;
      Clipped piece;
      Key order;
    };
    std::vector<Child> children;
    if (w.origin == WindowOrigin::through_edge) {
      // A ray starting exactly at an end of the entry edge passes through that corner.
      const int k = w.halfedge - 3 * f;
      if (sg(w.b0, [] { return 1.0; }) == Sign::zero) out.windows_[id].ray_vertices[0] |= static_cast<std::uint8_t>(1u << k);
      if (sg(w.b1 - FT(1), [] { return 1.0; }) == Sign::zero)
        out.windows_[id].ray_vertices[1] |= static_cast<std::uint8_t>(1u << ((k + 1) % 3));
    }
    int rank = 0;
    for (size_t item = 0; item < items.size(); ++item) {
      const Item& it = items[item];
      if (it.is_vertex) {
        Sign s[3] = {Sign::zero, Sign::zero, Sign::zero};
        int n;
        if (own_vertex(w, it.element)) {  // on S's line, at a base point: s[2] is zero by construction
          const ConstraintsAt g = constraints(w, mesh.point(it.element));
          for (int i = 0; i < 2; ++i) s[i] = g.sign(i);
          s[2] = Sign::zero;
          n = 3;
        } else {
          n = constraint_signs(w, mesh.point(it.element), s);
        }
        bool in = true;
        for (int i = 0; i < n; ++i) in = in && s[i] != Sign::negative;
        if (n == 3 && s[2] == Sign::zero) in = false;  // on S's own line: a vertex of S, done apart
        for (int r = 0; r < 2; ++r) {
          if (s[r] != Sign::zero) continue;
          for (int k = 0; k < 3; ++k)
            if (mesh.face(f)[k] == it.element) out.windows_[id].ray_vertices[r] |= static_cast<std::uint8_t>(1u << k);
        }
        if (in) reach_vertex(w, it.element, s, child_key(w.order, rank));
        ++rank;
        continue;
      }
      out.windows_[id].edge_rank[static_cast<size_t>(it.element - 3 * f)] = rank;
      const int e = it.element;
      // (An edge on S's line carries nothing to the far side.)
      const std::optional<Clipped> piece =
          w.origin == WindowOrigin::source_segment ? pieces[e - 3 * f] : edge_piece(e);
      if (piece && mesh.twin(e) >= 0 && segment_within_delta(w, point_on(e, piece->lo), point_on(e, piece->hi))) {
        children.push_back({e, *piece, child_key(w.order, rank)});
      }
      ++rank;
    }
    for (Child& c : children) through_edge(w, c.e, c.piece, std::move(c.order));
  }

  // A strip's edge through one of its own segment's end points X (an S point inside the
  // edge): there the front line and X's boundary ray both vanish, structurally. Their
  // crossing is X's known parameter, so it is not recomputed (under the exact kernel that
  // would be a costly exact-zero test on a long chain): the front half of the edge is kept
  // if X's ray lets it in, and then clipped by the other ray. Returns false when no S point
  // of the segment lies inside e.
  bool through_source_point(const Window<K>& w, int e, std::optional<Clipped>& piece) const {
    for (int end = 0; end < 2; ++end) {
      const SurfacePoint<K>& X = (*source)[static_cast<size_t>(w.segment + end)];
      if (X.kind != PointKind::edge) continue;
      FT tau;
      if (X.halfedge == e) {
        tau = X.t;
      } else if (mesh.twin(X.halfedge) == e) {
        tau = FT(1) - X.t;
      } else {
        continue;
      }
      // X = P (end 0) is the base of ray 0 for side +1, of ray 1 for side −1.
      const int ray = (end == 0) == (side > 0) ? 0 : 1;
      const V& u = mesh.point(mesh.source(e));
      const V& x = mesh.point(mesh.target(e));
      const bool front_at_u = constraints(w, u).sign(2) == Sign::positive;
      const V& far = front_at_u ? u : x;
      if (constraints(w, far).sign(ray) == Sign::negative) {
        piece.reset();
        return true;
      }
      const unsigned skip = (1u << ray) | (1u << 2);
      const int from = kSourcePoint - (w.segment + end);
      piece = front_at_u ? clip(w, e, FT(0), tau, false, true, skip, from) : clip(w, e, tau, FT(1), true, false, skip, from);
      return true;
    }
    return false;
  }

  // --- S --------------------------------------------------------------------------------------
  FaceList incident_faces(const SurfacePoint<K>& p) const { return straightstrip::incident_faces(mesh, p); }

  int segment_face(const SurfacePoint<K>& p, const SurfacePoint<K>& q) const {
    const FaceList common = common_faces(mesh, p, q);
    if (common.empty()) throw std::invalid_argument("window propagation: consecutive points of S share no face");
    if (common.size() == 1) return common[0];
    // S runs along an edge: the face on the chosen side.
    for (int f : common) {
      for (int v : mesh.face(f)) {
        const Sign o = orient_sign(f, q.xyz - p.xyz, mesh.point(v) - p.xyz);
        if (o != Sign::zero && to_int(o) == side) return f;
      }
    }
    return common[0];
  }

  // --- a strip beside a joint: its line from the shallower numbers ------------------------------
  // A joint of a severed source is a cut point (where a traced piece met its parent, docs/
  // algorithm.md §5), a deep number, but the chain runs straight through its other points that
  // are not vertices. Under the exact kernel, where one end of segment i is a joint, the strip's
  // line is taken through the other end, with the direction of the segment beyond that end
  // (carried across the edge between them into the strip's face) when S runs straight on there:
  // the same line from shallower numbers, so that a coincidence of the input on it (a vertex on
  // the perpendicular at S's crossing of an edge that S crosses at right angles) costs what it
  // cost on the parent (docs/exactness.md). The double kernel keeps the segment's own numbers,
  // whose rounding its outputs were made with.
  bool is_joint(size_t j) const { return std::binary_search(out.joints_.begin(), out.joints_.end(), j); }
  bool beside_joint(size_t i) const { return K::is_exact && (is_joint(i) || is_joint(i + 1)); }
  // The end of segment i its strip's line is taken through (P[i] unless only that is a joint).
  const V& line_point(const std::vector<SurfacePoint<K>>& P, size_t i) const {
    return beside_joint(i) && is_joint(i) && !is_joint(i + 1) ? P[i + 1].xyz : P[i].xyz;
  }
  V segment_direction(const std::vector<SurfacePoint<K>>& P, size_t i, int f) const {
    const V own = P[i + 1].xyz - P[i].xyz;
    if (!beside_joint(i)) return own;
    const auto straight = [&](size_t j) { return P[j].kind != PointKind::vertex && !is_joint(j); };
    // The direction from P[a] to P[a + 1] carried into f across the edge holding P[at].
    const auto carried = [&](size_t a, size_t at) -> std::optional<V> {
      const V e = P[a + 1].xyz - P[a].xyz;
      if (sg(dot<K>(e, e), [&] { return e.approx_norm() * e.approx_norm() + 1e-300; }) == Sign::zero) return std::nullopt;
      const int g = segment_face(P[a], P[a + 1]);
      if (g == f) return e;
      if (P[at].kind != PointKind::edge) return std::nullopt;
      const int h = Mesh<K>::face_of(P[at].halfedge) == g ? P[at].halfedge : mesh.twin(P[at].halfedge);
      if (h < 0 || Mesh<K>::face_of(h) != g || mesh.twin(h) < 0 || Mesh<K>::face_of(mesh.twin(h)) != f) return std::nullopt;
      return mesh.unfold_across(h, e);
    };
    std::optional<V> d;
    if (i >= 1 && is_joint(i + 1) && straight(i)) d = carried(i - 1, i);
    if (!d && i + 2 < P.size() && is_joint(i) && straight(i + 1)) d = carried(i + 1, i + 1);
    return d ? *d : own;
  }

  V side_normal(int f, const V& d) const {
    const FT s = FT(side) * mesh.inverse_length(mesh.normal_norm2(f));
    return s * cross<K>(mesh.normal(f), d);
  }

  // Propagates until nothing is pending, then sorts the vertex keys.
  void drain() {
    while (!pending.empty()) {
      const int t = pending.back();
      pending.pop_back();
      if (t >= 0) {
        process(t);
      } else {
        const VertexEvent ev = events[static_cast<size_t>(-1 - t)];
        emit_pseudo_source(ev);
      }
    }
    std::sort(out.spherical_keys_.begin(), out.spherical_keys_.end());
    std::sort(out.non_flat_keys_.begin(), out.non_flat_keys_.end());
  }

  void run_point(const PointSource<K>& ps) {
    emitted.clear();
    orders_windows = false;
    region = ps.faces;
    max_bends = ps.max_bends;
    point_edge = ps.on_edge;
    Window<K> w;
    w.kind = WindowKind::vertex;
    w.origin = WindowOrigin::point_sector;
    w.face = ps.face;
    w.base[0] = ps.point;
    w.base[1] = ps.point;
    w.dir[0] = ps.left;
    w.dir[1] = ps.right;
    w.source_point = ps.point;
    w.sigma = FT(0);
    w.segment = 0;
    w.order = Key{0};
    w.ray_id[0] = fresh_ray();
    w.ray_id[1] = fresh_ray();
    if (orient_sign(ps.face, ps.left, ps.right) != Sign::negative)
      throw std::invalid_argument("window propagation: a point source's cone must turn clockwise from left to right, "
                                  "narrower than π");
    add(std::move(w));
    drain();
  }

  void run(const Polyline<K>& S) {
    emitted.clear();
    source = &S.points;
    source_curve = &S;
    for (const auto& X : S.points)
      if (X.kind == PointKind::vertex) source_vertices.push_back(X.vertex);
    std::sort(source_vertices.begin(), source_vertices.end());
    const auto& P = S.points;
    const int n = static_cast<int>(P.size()) - 1;  // segments
    std::vector<int> seg_face(std::max(n, 0), -1);
    auto strip_key = [&](int i) { return Key{side > 0 ? 2 * i : 2 * (n - 1 - i)}; };
    auto vertex_key = [&](int j) { return Key{side > 0 ? 2 * j - 1 : 2 * (n - 1 - j) + 1}; };
    if (n > 0) {
      outer_rays[0] = perpendicular_ray(0, 0);
      outer_rays[1] = perpendicular_ray(n, n - 1);
    }
    for (int i = 0; i < n; ++i) {
      const V d = P[i + 1].xyz - P[i].xyz;
      if (sg(dot<K>(d, d), [&] { return d.approx_norm() * d.approx_norm() + 1e-300; }) == Sign::zero) continue;
      const int f = segment_face(P[i], P[i + 1]);
      seg_face[i] = f;
      Window<K> w;
      w.kind = WindowKind::linear;
      w.origin = WindowOrigin::source_segment;
      w.face = f;
      w.source_point = line_point(P, static_cast<size_t>(i));
      const V line = segment_direction(P, static_cast<size_t>(i), f);
      w.axis = side_normal(f, line);
      w.inv_norm = K::sqrt(FT(1) / dot<K>(line, line));
      w.base[0] = side > 0 ? P[i].xyz : P[i + 1].xyz;
      w.base[1] = side > 0 ? P[i + 1].xyz : P[i].xyz;
      w.dir[0] = w.axis;
      w.dir[1] = w.axis;
      w.segment = i;
      w.order = strip_key(i);
      w.ray_id[0] = perpendicular_ray(side > 0 ? i : i + 1, i);
      w.ray_id[1] = perpendicular_ray(side > 0 ? i + 1 : i, i);
      // A perpendicular from a vertex of S starts at that vertex: crossing the edges of its
      // star it stays one line, the one the fan sector beside it has as its own ray.
      for (int r = 0; r < 2; ++r) {
        const SurfacePoint<K>& X = P[static_cast<size_t>((r == 0) == (side > 0) ? i : i + 1)];
        if (X.kind == PointKind::vertex) w.ray_start[static_cast<size_t>(r)] = X.vertex;
      }
      add(std::move(w));
    }
    // Interior vertices of S: the gap (saddle) or overlap (spherical) between the
    // perpendiculars of the two segments, on the chosen side, as a pseudo-source at σ = 0.
    for (int j = 1; j < n; ++j) {
      if (P[j].kind != PointKind::vertex) continue;
      const int v = P[j].vertex;
      if (mesh.is_boundary_vertex(v) || seg_face[j - 1] < 0 || seg_face[j] < 0) continue;
      const VertexKind kind = mesh.kind(v);
      if (kind == VertexKind::flat) continue;
      note_vertex(vertex_key(j), kind);
      const int f_in = seg_face[j - 1], f_out = seg_face[j];
      const V m_in = side_normal(f_in, P[j].xyz - P[j - 1].xyz);
      const V m_out = side_normal(f_out, P[j + 1].xyz - P[j].xyz);
      // side +1: m_out is π/2 counter-clockwise of the outgoing ray, m_in π/2 clockwise of
      // the backward one; side −1 mirrored.
      const FanRay r_out = carry_round(v, f_out, m_out, side);
      const FanRay r_in = carry_round(v, f_in, m_in, -side);
      const bool gap = kind == VertexKind::saddle;
      const bool out_first = (side > 0) == gap;  // counter-clockwise from r_out to r_in?
      // Left to right is along S for side +1: segment j − 1's perpendicular, then segment j's.
      const std::int64_t before = perpendicular_ray(j, side > 0 ? j - 1 : j);
      const std::int64_t after = perpendicular_ray(j, side > 0 ? j : j - 1);
      emit_fan(v, FT(0), out_first ? r_out : r_in, out_first ? r_in : r_out, -1, vertex_key(j), j, before, after);
    }
    // Joints of a severed source (thesis 3.5): the chain turns towards the chosen side there
    // (its segments join at angles convex towards the strip it bounds), so the strips of the
    // two segments overlap beyond the joint as beyond a spherical vertex of S, with no
    // pseudo-source: the joint's own disc of radius δ lies inside their union.
    for (const size_t j : out.joints_) {
      if (j == 0 || static_cast<int>(j) >= n || seg_face[j - 1] < 0 || seg_face[j] < 0) continue;
      const V d_in = P[j].xyz - P[j - 1].xyz, d_out = P[j + 1].xyz - P[j].xyz;
      const int f = seg_face[j];
      const V& nf = mesh.normal(f);
      const Sign turn = turn_sign<K>(d_in, d_out, nf);
      if (turn != (side > 0 ? Sign::positive : Sign::negative))
        throw std::logic_error("window propagation: joint " + std::to_string(j) + " of a severed source (face " +
                               std::to_string(f) + ") does not turn towards side " + std::to_string(side));
      note_vertex(vertex_key(static_cast<int>(j)), VertexKind::spherical);
    }
    drain();
  }
};

template <Kernel K>
WindowPropagation<K>::WindowPropagation(const Mesh<K>& mesh, const Polyline<K>& source, int side, const FT& delta,
                                        DegeneracyLog& log, WindowStats& stats, std::span<const std::size_t> joints)
    : mesh_(&mesh), joints_(joints.begin(), joints.end()) {
  if (side != 1 && side != -1) throw std::invalid_argument("window propagation: side must be +1 or -1");
  if (K::sign(delta, 1.0) != Sign::positive) throw std::invalid_argument("window propagation: δ must be positive");
  const InMemoryStage stage(MemoryStage::windows);
  Impl impl(*this, mesh, side, delta, log, stats);
  impl.run(source);
  index_by_face();
}

template <Kernel K>
WindowPropagation<K>::WindowPropagation(const Mesh<K>& mesh, const PointSource<K>& source, const FT& reach,
                                        DegeneracyLog& log, WindowStats& stats)
    : mesh_(&mesh) {
  if (K::sign(reach, 1.0) != Sign::positive) throw std::invalid_argument("window propagation: reach must be positive");
  const InMemoryStage stage(MemoryStage::butterflies);
  Impl impl(*this, mesh, 1, reach, log, stats);
  impl.run_point(source);
  index_by_face();
}

// One array of window ids grouped by face (in id order) and each face's start in it: a
// butterfly reaches few of the faces, and a list per face would cost every face.
template <Kernel K>
void WindowPropagation<K>::index_by_face() {
  face_start_.assign(static_cast<size_t>(mesh_->num_faces()) + 1, 0);
  for (const Window<K>& w : windows_) ++face_start_[static_cast<size_t>(w.face) + 1];
  for (size_t f = 1; f < face_start_.size(); ++f) face_start_[f] += face_start_[f - 1];
  face_windows_.resize(windows_.size());
  std::vector<int> next(face_start_.begin(), face_start_.end() - 1);
  for (const Window<K>& w : windows_) face_windows_[static_cast<size_t>(next[static_cast<size_t>(w.face)]++)] = w.id;
}

template <Kernel K>
std::vector<int> WindowPropagation<K>::ordered() const {
  std::vector<int> ids(windows_.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) { return windows_[a].order < windows_[b].order; });
  return ids;
}

template <Kernel K>
bool WindowPropagation<K>::covers(const Window<K>& w, const Vec3<K>& x) const {
  DegeneracyLog unused;
  WindowStats unused_stats;
  // The geometric helpers need only the mesh; build a light view.
  const Impl view(const_cast<WindowPropagation<K>&>(*this), *mesh_, 1, FT(1), unused, unused_stats);
  return view.covers(w, x);
}

template <Kernel K>
typename K::FT WindowPropagation<K>::window_distance(const Window<K>& w, const Vec3<K>& x) const {
  DegeneracyLog unused;
  WindowStats unused_stats;
  const Impl view(const_cast<WindowPropagation<K>&>(*this), *mesh_, 1, FT(1), unused, unused_stats);
  return view.distance_in(w, x);
}

template <Kernel K>
std::optional<typename K::FT> WindowPropagation<K>::distance(int face, const Vec3<K>& x) const {
  DegeneracyLog unused;
  WindowStats unused_stats;
  const Impl view(const_cast<WindowPropagation<K>&>(*this), *mesh_, 1, FT(1), unused, unused_stats);
  std::optional<FT> best;
  for (int id : windows_in_face(face)) {
    const Window<K>& w = windows_[id];
    if (!view.covers(w, x)) continue;
    const FT d = view.distance_in(w, x);
    if (!best || view.sg(d - *best, [&] { return 1.0 + std::abs(K::to_double(d)); }) == Sign::negative) best = d;
  }
  return best;
}

template <Kernel K>
std::optional<typename K::FT> WindowPropagation<K>::distance(const SurfacePoint<K>& p) const {
  DegeneracyLog unused;
  WindowStats unused_stats;
  const Impl view(const_cast<WindowPropagation<K>&>(*this), *mesh_, 1, FT(1), unused, unused_stats);
  std::optional<FT> best;
  for (int f : view.incident_faces(p)) {
    const auto d = distance(f, p.xyz);
    if (d && (!best || view.sg(*d - *best, [&] { return 1.0 + std::abs(K::to_double(*d)); }) == Sign::negative))
      best = d;
  }
  return best;
}

template class WindowPropagation<DoubleKernel>;
template class WindowPropagation<ExactKernel>;

}  // namespace straightstrip
