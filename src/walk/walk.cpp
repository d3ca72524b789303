#include "walk/walk.h"

#include "mesh/mesh_instantiations.h"
#include "kernel/predicates.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace straightstrip {
namespace {

template <class R>
using R3 = std::array<R, 3>;

template <class R>
R3<R> sub(const R3<R>& a, const R3<R>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class R>
R3<R> add_scaled(const R3<R>& a, const R& s, const R3<R>& b) {
  return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]};
}
template <class R>
R dot3(const R3<R>& a, const R3<R>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class R>
R3<R> cross3(const R3<R>& a, const R3<R>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <class R>
double norm_d(const R3<R>& a, double (*to_d)(const R&)) {
  const double x = to_d(a[0]), y = to_d(a[1]), z = to_d(a[2]);
  return std::sqrt(x * x + y * y + z * z);
}

template <Kernel K>
std::array<double, 3> unit_double(const Vec3<K>& v) {
  const auto d = v.to_double();
  const double n = v.nearest_norm();
  return {d[0] / n, d[1] / n, d[2] / n};
}

std::string xyz_text(const std::array<double, 3>& p) {
  std::ostringstream s;
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

template <Kernel K>
Vec3<K> to_vec(const R3<typename K::Rational>& r) {
  return Vec3<K>(K::from_rational(r[0]), K::from_rational(r[1]), K::from_rational(r[2]));
}

template <Kernel K>
double rdbl(const typename K::Rational& q) {
  return K::rational_to_double(q);
}

// The closest point of triangle f to p, with its barycentric coordinates over f's corners.
template <Kernel K>
struct Nearest {
  using R = typename K::Rational;
  R3<R> point{};
  R3<R> bary{};
  R dist2{};
};

template <Kernel K>
Nearest<K> nearest_on_face(const Mesh<K>& mesh, int f, const R3<typename K::Rational>& p) {
  using R = typename K::Rational;
  const auto& t = mesh.face(f);
  const R3<R>& a = mesh.rational_point(t[0]);
  const R3<R>& b = mesh.rational_point(t[1]);
  const R3<R>& c = mesh.rational_point(t[2]);
  const R3<R> n = cross3(sub(b, a), sub(c, a));
  const R nn = dot3(n, n);
  const R3<R> q = add_scaled(p, R(-(dot3(sub(p, a), n) / nn)), n);
  const R alpha = dot3(cross3(sub(b, q), sub(c, q)), n) / nn;
  const R beta = dot3(cross3(sub(c, q), sub(a, q)), n) / nn;
  const R gamma = R(1) - alpha - beta;
  auto dist2 = [&](const R3<R>& x) {
    const R3<R> d = sub(x, p);
    return dot3(d, d);
  };
  if (!(alpha < 0) && !(beta < 0) && !(gamma < 0)) return {q, {alpha, beta, gamma}, dist2(q)};
  Nearest<K> best;
  bool have = false;
  const R3<R>* corner[3] = {&a, &b, &c};
  for (int i = 0; i < 3; ++i) {
    const R3<R>& x = *corner[i];
    const R3<R>& y = *corner[(i + 1) % 3];
    const R3<R> e = sub(y, x);
    R s = dot3(sub(p, x), e) / dot3(e, e);
    if (s < 0) s = R(0);
    if (s > 1) s = R(1);
    const R3<R> on = add_scaled(x, s, e);
    const R d2 = dist2(on);
    if (!have || d2 < best.dist2) {
      R3<R> bary{R(0), R(0), R(0)};
      bary[i] = R(1) - s;
      bary[(i + 1) % 3] = s;
      best = {on, bary, d2};
      have = true;
    }
  }
  return best;
}

// A lower bound on the squared distance from the exact point p (whose nearest double is pd)
// to face f, valid for the exact coordinates: the face's bounding box from its vertices'
// doubles widened by an ulp (each double is within an ulp of its exact value), p widened
// likewise, and every rounding of the gap taken downwards.
template <Kernel K>
double box_distance2_lower_bound(const Mesh<K>& mesh, int f, const std::array<double, 3>& pd) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double total = 0;
  for (int k = 0; k < 3; ++k) {
    double lo = inf, hi = -inf;
    for (int v : mesh.face(f)) {
      // Within an ulp of the exact coordinate (nearest or truncated), which the widening
      // below covers; approx() avoids a correctly rounded conversion per face and vertex.
      const Vec3<K>& q = mesh.point(v);
      const double c = K::approx(k == 0 ? q.x : k == 1 ? q.y : q.z);
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
    lo = std::nextafter(lo, -inf);
    hi = std::nextafter(hi, inf);
    const double p_lo = std::nextafter(pd[k], -inf), p_hi = std::nextafter(pd[k], inf);
    double gap = 0;
    if (lo > p_hi) gap = std::nextafter(lo - p_hi, -inf);
    if (p_lo > hi) gap = std::nextafter(p_lo - hi, -inf);
    if (gap > 0) total = std::nextafter(total + std::nextafter(gap * gap, -inf), -inf);
  }
  return std::max(total, 0.0);
}

// Segments of the walk already laid in each face, to refuse a walk that crosses or touches
// itself. `order` numbers segments along the curve (forward half 0, 1, 2, ..., backward half
// −1, −2, ...), so that the two segments meeting at a shared point are not reported. A walk
// meets O(√F) faces: the guard resets only those, so that a walk costs its length, not the
// mesh's. The segments of a face are a list threaded through one array, in the order laid, and
// each face's first is found in a per-thread face-indexed array (FaceHeads): the candidate
// search walks hundreds of thousands of times, and a map of lists cost allocations per face.
class FaceHeads {
 public:
  // The thread's array, or null while another guard of this thread holds it.
  static FaceHeads* claim(int faces) {
    thread_local FaceHeads heads;
    if (heads.busy_) return nullptr;
    heads.busy_ = true;
    heads.fit(faces);
    return &heads;
  }
  void release() {
    for (int f : touched_) first_[static_cast<size_t>(f)] = -1;
    touched_.clear();
    busy_ = false;
  }
  int first(int f) const { return first_[static_cast<size_t>(f)]; }
  void set_first(int f, int id) {
    if (first_[static_cast<size_t>(f)] < 0) touched_.push_back(f);
    first_[static_cast<size_t>(f)] = id;
  }
  void fit(int faces) {
    if (first_.size() < static_cast<size_t>(faces)) first_.resize(static_cast<size_t>(faces), -1);
  }

 private:
  std::vector<int> first_;
  std::vector<int> touched_;
  bool busy_ = false;
};

template <Kernel K>
class SelfIntersectionGuard {
 public:
  explicit SelfIntersectionGuard(const Mesh<K>& mesh)
      : mesh_(mesh), heads_(FaceHeads::claim(mesh.num_faces())) {
    if (!heads_) {
      own_heads_.fit(mesh.num_faces());
      heads_ = &own_heads_;
    }
  }
  ~SelfIntersectionGuard() { heads_->release(); }
  SelfIntersectionGuard(const SelfIntersectionGuard&) = delete;
  SelfIntersectionGuard& operator=(const SelfIntersectionGuard&) = delete;

  void add(int face, const Vec3<K>& a, const Vec3<K>& b, long order) {
    int last = -1;
    for (int id = heads_->first(face); id >= 0; id = next_[static_cast<size_t>(id)]) {
      last = id;
      const Segment& s = laid_[static_cast<size_t>(id)];
      if (s.order == order + 1 || s.order == order - 1) continue;
      if (intersect(face, a, b, s.a, s.b)) {
        const auto at = crossing_point(face, s.a, s.b, a, b);
        throw SelfCrossing("the source geodesic crosses itself in face " + std::to_string(face) + " at " +
                               xyz_text(at),
                           face, at, {s.a.to_double(), s.b.to_double()}, {a.to_double(), b.to_double()});
      }
    }
    const int id = static_cast<int>(laid_.size());
    laid_.push_back({a, b, order});
    next_.push_back(-1);
    if (last < 0) heads_->set_first(face, id);
    else next_[static_cast<size_t>(last)] = id;
  }

  void visit_vertex(int v) {
    if (std::find(visited_.begin(), visited_.end(), v) == visited_.end()) {
      visited_.push_back(v);
    } else {
      const auto at = mesh_.point(v).to_double();
      throw SelfCrossing("the source geodesic passes through vertex " + std::to_string(v) + " " + xyz_text(at) +
                             " twice",
                         -1, at, {at, at}, {at, at});
    }
  }

 private:
  struct Segment {
    Vec3<K> a, b;
    long order;
  };

  // Where segment cd meets segment ab of the same face: a + s (b − a) with s from the two
  // lines' equation in the face's plane, (c − a + s (b − a) − t (d − c)) × (d − c) · n = 0; for
  // collinear overlapping segments, the first point of cd on ab. In double: it is reported,
  // and nothing is decided by it.
  std::array<double, 3> crossing_point(int face, const Vec3<K>& a, const Vec3<K>& b, const Vec3<K>& c,
                                       const Vec3<K>& d) const {
    const auto ad = a.to_double(), bd = b.to_double(), cd = c.to_double(), dd = d.to_double();
    const auto n = mesh_.normal(face).to_double();
    auto minus = [](const std::array<double, 3>& x, const std::array<double, 3>& y) {
      return std::array<double, 3>{x[0] - y[0], x[1] - y[1], x[2] - y[2]};
    };
    auto triple = [&](const std::array<double, 3>& x, const std::array<double, 3>& y) {
      return (x[1] * y[2] - x[2] * y[1]) * n[0] + (x[2] * y[0] - x[0] * y[2]) * n[1] + (x[0] * y[1] - x[1] * y[0]) * n[2];
    };
    const auto ab = minus(bd, ad), dc = minus(dd, cd), ac = minus(cd, ad);
    const double denominator = triple(ab, dc);
    double s;
    if (denominator != 0) {
      s = triple(ac, dc) / denominator;
    } else {  // parallel: the first point of cd inside ab
      const double ab2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
      const double sc = (ac[0] * ab[0] + ac[1] * ab[1] + ac[2] * ab[2]) / ab2;
      const auto ad_ = minus(dd, ad);
      const double sd = (ad_[0] * ab[0] + ad_[1] * ab[1] + ad_[2] * ab[2]) / ab2;
      s = (sc >= 0 && sc <= 1) ? sc : sd;
    }
    s = std::clamp(s, 0.0, 1.0);
    return {ad[0] + s * ab[0], ad[1] + s * ab[1], ad[2] + s * ab[2]};
  }

  Sign orient(int face, const Vec3<K>& p, const Vec3<K>& q, const Vec3<K>& r) const {
    return orientation<K>(p, q, r, mesh_.normal(face));
  }

  // Closed segments ab and cd of one face: do they share a point?
  bool intersect(int face, const Vec3<K>& a, const Vec3<K>& b, const Vec3<K>& c, const Vec3<K>& d) const {
    const Sign o1 = orient(face, a, b, c), o2 = orient(face, a, b, d);
    const Sign o3 = orient(face, c, d, a), o4 = orient(face, c, d, b);
    if (o1 != Sign::zero && o1 == o2) return false;
    if (o3 != Sign::zero && o3 == o4) return false;
    if (o1 != Sign::zero || o2 != Sign::zero) return true;
    // Collinear: do the parameter intervals along ab overlap?
    const Vec3<K> ab = b - a;
    const double scale = ab.approx_norm() * ab.approx_norm() + (c - a).approx_norm() * ab.approx_norm() +
                         (d - a).approx_norm() * ab.approx_norm();
    const auto tc = dot<K>(c - a, ab), td = dot<K>(d - a, ab), tb = dot<K>(ab, ab);
    const bool c_before = K::sign(tc, scale) == Sign::negative, d_before = K::sign(td, scale) == Sign::negative;
    const bool c_after = K::sign(tc - tb, scale) == Sign::positive, d_after = K::sign(td - tb, scale) == Sign::positive;
    return !((c_before && d_before) || (c_after && d_after));
  }

  const Mesh<K>& mesh_;
  FaceHeads* heads_;              // each face's first segment in laid_
  FaceHeads own_heads_;           // when the thread's are held by another guard
  std::vector<Segment> laid_;     // every segment laid, in order
  std::vector<int> next_;         // the next segment laid in the same face, or −1
  std::vector<int> visited_;      // vertices (a walk passes through few)
};

// Where the walk is. The geodesic inside `face` is the line through `anchor` along
// `direction`, both expressed in the plane of `face`; they are carried across edges by the
// exact hinge isometry, never recomputed from the previous crossing point. Feeding each
// crossing into the next makes interval filters widen geometrically (a walk 180 faces long
// left intervals of width 1e-4 around values of size 1) and CORE then evaluates every sign;
// carried by rotations alone, errors grow additively.
template <Kernel K>
struct WalkState {
  int face = -1;
  Vec3<K> x;                  // current position (output only)
  PointKind where = PointKind::face;
  int element = -1;           // the vertex (where == vertex) or halfedge of `face` (edge)
  Vec3<K> direction;          // tangent of `face`
  Vec3<K> anchor;             // a point of the line, in the plane of `face`
};

template <Kernel K>
SurfacePoint<K> vertex_point(const Mesh<K>& mesh, int v, int face) {
  SurfacePoint<K> p;
  p.kind = PointKind::vertex;
  p.vertex = v;
  p.face = face;
  p.xyz = mesh.point(v);
  return p;
}

// The straight continuation of the incoming ray through the faces on one side of the curve:
// carry −b round the vertex by hinge maps, counter-clockwise (turn = +1: through the faces on
// the curve's right, so θr = π) or clockwise (−1: θl = π), until a face's closed corner holds
// it. At a flat vertex both are the straightest exit, θl = θr = π; at a non-flat one they are
// the two edges of the quasi-geodesic exit cone (docs/algorithm.md §1). No angle, no root: on a
// planar mesh this stays rational.
template <Kernel K>
Ray<K> straight_through_side(const Mesh<K>& mesh, int v, int h0, const Ray<K>& back, DegeneracyLog& log,
                             int turn = +1) {
  Vec3<K> d = -back.direction;
  int h = h0;
  for (int turns = 0;; ++turns) {
    const int f = Mesh<K>::face_of(h);
    const Vec3<K>& n = mesh.normal(f);
    const Vec3<K> e1 = mesh.edge_vector(h);
    const Vec3<K> e2 = mesh.point(mesh.source(Mesh<K>::prev(h))) - mesh.point(v);
    const double dn = d.approx_norm() * n.approx_norm();
    const Sign s1 = turn_sign<K>(e1, d, n, e1.approx_norm() * dn);
    const Sign s2 = turn_sign<K>(d, e2, n, e2.approx_norm() * dn);
    if (s1 != Sign::negative && s2 != Sign::negative) {  // enough: corners are below π
      if (s1 == Sign::zero || s2 == Sign::zero) {
        log.record({DegeneracyKind::walk_along_edge, {v}, {f}, "left the flat vertex along an edge"});
      }
      return Ray<K>{f, d};
    }
    if (turn > 0) {
      const int p = Mesh<K>::prev(h);
      if (turns > mesh.num_faces() || mesh.twin(p) < 0)
        throw WalkError("the continuation through vertex " + std::to_string(v) + " leaves the mesh");
      d = mesh.unfold_across(p, d);
      h = mesh.twin(p);
    } else {
      if (turns > mesh.num_faces() || mesh.twin(h) < 0)
        throw WalkError("the continuation through vertex " + std::to_string(v) + " leaves the mesh");
      d = mesh.unfold_across(h, d);
      h = Mesh<K>::next(mesh.twin(h));
    }
  }
}

// Walks from `state` until the boundary, appending every point after the start to `out`.
template <Kernel K>
void half_walk(const Mesh<K>& mesh, WalkState<K> state, long order_step, SelfIntersectionGuard<K>& guard,
               std::vector<SurfacePoint<K>>& out, WalkStats& stats, long max_steps, DegeneracyLog& log,
               VertexRule rule = VertexRule::straightest, int stop_vertex = -1) {
  using FT = typename K::FT;
  long order = order_step > 0 ? 0 : -1;
  for (;;) try {
    if (++stats.steps > max_steps) {
      throw WalkError("the source geodesic did not reach the boundary within " + std::to_string(max_steps) +
                      " steps (last in face " + std::to_string(state.face) +
                      "): it may wind forever; choose another direction or raise --max-steps");
    }
    const int f = state.face;
    const auto& tri = mesh.face(f);
    const Vec3<K>& n = mesh.normal(f);
    const double dn = state.direction.approx_norm() * n.approx_norm();
    const int skip = state.where == PointKind::vertex ? state.element : -1;

    // σ_i: the side of the walk's line that corner i lies on. Its value is made only where the
    // enclosures (exact kernel) do not decide its sign, or for the exit edge's parameter.
    Sign side[3];
    std::optional<FT> sigma[3];
    auto sigma_at = [&](int i) -> const FT& {
      if (!sigma[i]) sigma[i] = dot<K>(cross<K>(mesh.point(tri[i]) - state.anchor, state.direction), n);
      return *sigma[i];
    };
    int hit = -1;
    FT hit_front{0};
    for (int i = 0; i < 3; ++i) {
      if (tri[i] == skip) {
        side[i] = Sign::zero;
        continue;
      }
      std::optional<Sign> enclosed;
      if constexpr (K::is_exact) {
        enclosed = enclosed_turn_sign(enclose<K>(mesh.point(tri[i])) - enclose<K>(state.anchor),
                                      enclose<K>(state.direction), enclose<K>(n));
      }
      side[i] = enclosed ? *enclosed
                         : K::sign(sigma_at(i), (mesh.point(tri[i]) - state.anchor).approx_norm() * dn);
      if (side[i] != Sign::zero) continue;
      const Vec3<K> r = mesh.point(tri[i]) - state.x;
      const double rn = r.approx_norm();
      const FT front = dot<K>(r, state.direction);
      if (K::sign(front, rn * state.direction.approx_norm()) != Sign::positive) continue;
      if (hit < 0 || K::sign(front - hit_front, rn * state.direction.approx_norm()) == Sign::negative) {
        hit = i;
        hit_front = front;
      }
    }

    if (hit >= 0) {
      const int v = tri[hit];
      guard.add(f, state.x, mesh.point(v), order);
      order += order_step;
      out.push_back(vertex_point(mesh, v, f));
      ++stats.vertices_crossed;
      if (mesh.is_boundary_vertex(v)) {
        log.record({DegeneracyKind::walk_through_vertex, {v}, {f}, "ended at boundary vertex"});
        return;
      }
      if (v == stop_vertex) return;
      guard.visit_vertex(v);
      Ray<K> exit;
      if (rule == VertexRule::straightest || mesh.kind(v) == VertexKind::flat) {
        exit = straightest_exit(mesh, v, Ray<K>{f, -state.direction}, log);
      } else {
        // The cone edge that turns the curve most to the right (or left): at a saddle the
        // continuation through that side's faces, at a spherical vertex through the other's.
        const bool saddle = mesh.kind(v) == VertexKind::saddle;
        const int turn = (rule == VertexRule::rightmost) == saddle ? +1 : -1;
        exit = straight_through_side(mesh, v, mesh.halfedge_from(f, v), Ray<K>{f, -state.direction}, log, turn);
      }
      log.record({DegeneracyKind::walk_through_vertex, {v}, {f, exit.face},
                  std::string("continued by the straightest rule (") + std::string(to_string(mesh.kind(v))) +
                      " vertex)"});
      state = WalkState<K>{exit.face, mesh.point(v), PointKind::vertex, v, exit.direction, mesh.point(v)};
      continue;
    }

    int exit = -1;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if (tri[i] == skip || tri[j] == skip) continue;
      if (side[i] == Sign::positive && side[j] == Sign::negative) exit = i;
    }
    if (exit < 0) {
      const bool on_boundary = (state.where == PointKind::edge && mesh.twin(state.element) < 0) ||
                               (state.where == PointKind::vertex && mesh.is_boundary_vertex(state.element));
      if (on_boundary) {  // started on the boundary, pointing out of the mesh
        throw WalkError("the direction leaves the mesh at once from the boundary point " +
                        xyz_text(state.x.to_double()));
      }
      // Only the double kernel gets here: its tolerant side tests can call a vertex on the
      // line and its edges' ends on one side (a walk grazing a vertex). The curve is refused
      // rather than guessed.
      throw WalkError("the walk found no exit from face " + std::to_string(f) + " at " +
                      xyz_text(state.x.to_double()) + " (it grazes a vertex closer than the double kernel decides)");
    }
    const int h = 3 * f + exit;
    const FT t = sigma_at(exit) / (sigma_at(exit) - sigma_at((exit + 1) % 3));
    const Vec3<K> a = mesh.point(mesh.source(h));
    const Vec3<K> x = a + t * (mesh.point(mesh.target(h)) - a);
    guard.add(f, state.x, x, order);
    order += order_step;
    SurfacePoint<K> p;
    p.kind = PointKind::edge;
    p.halfedge = h;
    p.t = t;
    p.face = f;
    p.xyz = x;
    out.push_back(p);
    ++stats.edge_crossings;
    if (mesh.twin(h) < 0) return;
    const Vec3<K> d = mesh.unfold_across(h, state.direction);
    const Vec3<K> anchor = mesh.carry_point(h, state.anchor);
    state = WalkState<K>{Mesh<K>::face_of(mesh.twin(h)), x, PointKind::edge, mesh.twin(h), d, anchor};
  } catch (const UndecidableSign& e) {
    throw WalkError(std::string(e.what()) + ", deciding where the walk leaves face " + std::to_string(state.face) +
                    " near " + xyz_text(state.x.to_double()) +
                    ": the walk is exactly degenerate there (a symmetry of the mesh?); --kernel double decides "
                    "it within its stated tolerance");
  }
}

}  // namespace

template <Kernel K>
SnappedPoint<K> snap_to_mesh(const Mesh<K>& mesh, const std::array<InputNumber, 3>& input, DegeneracyLog& log) {
  using R = typename K::Rational;
  const R3<R> p{K::rational_from_input(input[0]), K::rational_from_input(input[1]),
                K::rational_from_input(input[2])};
  // Faces in order of a rigorous lower bound on their squared distance (to their bounding
  // box, outward rounded), evaluated exactly until the bound exceeds the best so far: the
  // answer is that of the exhaustive search, at the cost of a few exact evaluations.
  const auto pd = std::array<double, 3>{K::rational_to_double(p[0]), K::rational_to_double(p[1]),
                                        K::rational_to_double(p[2])};
  std::vector<std::pair<double, int>> order;
  order.reserve(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) order.push_back({box_distance2_lower_bound(mesh, f, pd), f});
  std::sort(order.begin(), order.end());
  int best_face = -1;
  Nearest<K> best;
  for (const auto& [bound, f] : order) {
    if (best_face >= 0 && R(bound) > best.dist2) break;
    Nearest<K> c = nearest_on_face(mesh, f, p);
    if (best_face < 0 || c.dist2 < best.dist2 || (!(best.dist2 < c.dist2) && f < best_face)) {
      best = c;
      best_face = f;
    }
  }
  SnappedPoint<K> out;
  out.distance = std::sqrt(std::max(0.0, K::rational_to_double(best.dist2)));
  SurfacePoint<K>& sp = out.point;
  sp.face = best_face;
  sp.xyz = to_vec<K>(best.point);
  const auto& tri = mesh.face(best_face);
  int zeros = 0, nonzero_corner = -1, zero_corner = -1;
  for (int i = 0; i < 3; ++i) {
    // Barycentric coordinates are dimensionless, in [0, 1].
    if (K::rational_sign(best.bary[i], 1.0) == Sign::zero) {
      ++zeros;
      zero_corner = i;
    } else {
      nonzero_corner = i;
    }
  }
  if (zeros >= 2) {
    sp.kind = PointKind::vertex;
    sp.vertex = tri[nonzero_corner];
    sp.xyz = mesh.point(sp.vertex);
    log.record({DegeneracyKind::user_point_on_vertex, {sp.vertex}, {best_face}, "started at the vertex"});
  } else if (zeros == 1) {
    const int i = (zero_corner + 1) % 3;  // the edge opposite the zero corner
    sp.kind = PointKind::edge;
    sp.halfedge = 3 * best_face + i;
    sp.t = K::from_rational(best.bary[(i + 1) % 3]);
    log.record({DegeneracyKind::user_point_on_edge, {tri[i], tri[(i + 1) % 3]}, {best_face},
                "started on the edge"});
  } else {
    sp.kind = PointKind::face;
    for (int i = 0; i < 3; ++i) sp.bary[i] = K::from_rational(best.bary[i]);
  }
  return out;
}

template <Kernel K>
Ray<K> straightest_exit(const Mesh<K>& mesh, int v, const Ray<K>& back, DegeneracyLog& log) {
  using FT = typename K::FT;
  const int h0 = mesh.halfedge_from(back.face, v);
  if (h0 < 0) throw std::logic_error("straightest_exit: vertex is not a corner of the ray's face");
  if (mesh.kind(v) == VertexKind::flat) return straight_through_side(mesh, v, h0, back, log);

  // The angle β from the corner's first edge to the backward ray.
  const Vec3<K> e1 = mesh.edge_vector(h0);
  const FT inv_e1b = mesh.inverse_length(mesh.length2(h0)) / K::sqrt(dot<K>(back.direction, back.direction));
  const Vec3<K>& n0 = mesh.normal(back.face);
  FT c = dot<K>(e1, back.direction) * inv_e1b;
  FT s = dot<K>(cross<K>(e1, back.direction), n0) * inv_e1b * mesh.inverse_length(mesh.normal_norm2(back.face));
  // The backward ray lies in the closed corner; only rounding (double kernel) can put it a
  // hair outside, which is read as lying on the edge.
  if (K::sign(s, 1.0) == Sign::negative) s = FT(0);
  const Turn<K> beta{0, c, s};

  const Turn<K>& theta = mesh.total_turn(v);
  Turn<K> target = beta + half_of(theta);
  if (compare(target, theta) != Sign::negative) target = target - theta;

  Turn<K> swept = Turn<K>::zero();
  int h = h0;
  for (;;) {
    const Turn<K> next = swept + mesh.corner(h);
    if (compare(target, next) == Sign::negative) break;
    swept = next;
    h = mesh.topology().ccw_around_source(h);
    if (h < 0 || h == h0) {
      // Exactly, the target lies within Θ(v); in doubles, corner angles that vanish at the scale of
      // Θ(v) (a spike far out of scale) can put it past the last corner: bad input, not a bug.
      if constexpr (!K::is_exact)
      {
        char angle[32];
        std::snprintf(angle, sizeof angle, "%.3g", theta.approx_radians());
        throw WalkError("the straightest continuation at vertex " + std::to_string(v) + " (total angle " + angle +
                        " rad) falls outside its corners in double precision: its corner angles vanish "
                        "(a spike); --kernel exact resolves them");
      }
      throw std::logic_error("straightest_exit: target angle beyond Θ(v)");
    }
  }
  const Turn<K> psi = target - swept;
  const int f = Mesh<K>::face_of(h);
  if (K::sign(psi.s, 1.0) == Sign::zero) {
    log.record({DegeneracyKind::walk_along_edge, {v, mesh.target(h)}, {f}, "left the vertex along the edge"});
  }
  const Vec3<K> e = mesh.edge_vector(h);
  const FT inv_e = mesh.inverse_length(mesh.length2(h));
  const FT inv_ne = inv_e * mesh.inverse_length(mesh.normal_norm2(f));
  const Vec3<K> d = (psi.c * inv_e) * e + (psi.s * inv_ne) * cross<K>(mesh.normal(f), e);
  return Ray<K>{f, d};
}

namespace {

// The launch: which face the direction points into at the snapped point, and the tangent
// there. The direction is projected onto a tangent plane at the point — the face's plane, or
// on an edge or at a vertex the plane normal to the sum N of the incident face normals — and
// lifted along N into the face whose corner, projected the same way, holds it. Projecting
// into each face's own plane instead can miss every corner at a spherical vertex (a
// horizontal direction at the apex of a cone falls in the gaps between the tilted faces).
// Returns face −1 when the direction leaves M at once (a boundary point with an outward
// direction), so that half of the walk is empty.
template <Kernel K>
Ray<K> launch(const Mesh<K>& mesh, const SurfacePoint<K>& at, const R3<typename K::Rational>& v, DegeneracyLog& log) {
  using R = typename K::Rational;
  auto face_normal = [&](int f) {
    const auto& t = mesh.face(f);
    const R3<R>& a = mesh.rational_point(t[0]);
    return cross3(sub(mesh.rational_point(t[1]), a), sub(mesh.rational_point(t[2]), a));
  };
  auto edge_r = [&](int h) { return sub(mesh.rational_point(mesh.target(h)), mesh.rational_point(mesh.source(h))); };

  // Candidate faces with the ray(s) bounding the part of the tangent plane they cover.
  std::vector<int> faces;
  if (at.kind == PointKind::face) {
    faces = {at.face};
  } else if (at.kind == PointKind::edge) {
    faces = {at.halfedge};
    if (mesh.twin(at.halfedge) >= 0) faces.push_back(mesh.twin(at.halfedge));
  } else {
    for (int h = mesh.vertex_halfedge(at.vertex);;) {
      faces.push_back(h);
      h = mesh.topology().ccw_around_source(h);
      if (h < 0 || h == mesh.vertex_halfedge(at.vertex)) break;
    }
  }
  // `faces` holds halfedges (edge, vertex) or a face id (face); N sums the face normals.
  R3<R> n{R(0), R(0), R(0)};
  for (int x : faces) {
    const R3<R> nf = face_normal(at.kind == PointKind::face ? x : Mesh<K>::face_of(x));
    n = {n[0] + nf[0], n[1] + nf[1], n[2] + nf[2]};
  }
  const R nn = dot3(n, n);
  auto onto_plane = [&](const R3<R>& x) { return add_scaled(x, R(-(dot3(x, n) / nn)), n); };
  auto scale_of = [&](const R3<R>& x, const R3<R>& y) {
    return norm_d<R>(x, &rdbl<K>) * norm_d<R>(y, &rdbl<K>) * norm_d<R>(n, &rdbl<K>);
  };
  auto orient = [&](const R3<R>& x, const R3<R>& y) {
    return K::rational_sign(dot3(cross3(x, y), n), scale_of(x, y));
  };
  const R3<R> vt = onto_plane(v);
  {
    const double scale = norm_d<R>(v, &rdbl<K>) * norm_d<R>(v, &rdbl<K>);
    if (K::rational_sign(dot3(vt, vt), scale) == Sign::zero) {
      throw InputError("the direction is perpendicular to the surface at the point: give a direction along it");
    }
  }
  // The direction of face f that projects to vt along N.
  auto lift = [&](int f) {
    const R3<R> nf = face_normal(f);
    const R3<R> d = add_scaled(vt, R(-(dot3(vt, nf) / dot3(n, nf))), n);
    return Ray<K>{f, to_vec<K>(d)};
  };

  if (at.kind == PointKind::face) return lift(at.face);
  if (at.kind == PointKind::edge) {
    for (int h : faces) {
      const Sign inward = orient(onto_plane(edge_r(h)), vt);  // left of the halfedge is inside
      if (inward == Sign::zero) {
        log.record({DegeneracyKind::walk_along_edge, {mesh.source(h), mesh.target(h)}, {Mesh<K>::face_of(h)},
                    "the direction runs along the edge through the user point"});
      }
      if (inward != Sign::negative) return lift(Mesh<K>::face_of(h));
    }
    return Ray<K>{-1, {}};
  }
  for (int h : faces) {
    const R3<R> e1 = onto_plane(edge_r(h));
    const R3<R> e2 = onto_plane(sub(mesh.rational_point(mesh.source(Mesh<K>::prev(h))), mesh.rational_point(at.vertex)));
    const Sign s1 = orient(e1, vt), s2 = orient(vt, e2);
    // Corners project to below π; a corner folded over in projection is not a candidate.
    if (orient(e1, e2) != Sign::positive) continue;
    if (s1 != Sign::negative && s2 != Sign::negative) {
      if (s1 == Sign::zero || s2 == Sign::zero) {
        log.record({DegeneracyKind::walk_along_edge, {at.vertex}, {Mesh<K>::face_of(h)},
                    "the direction at the user vertex runs along an edge"});
      }
      return lift(Mesh<K>::face_of(h));
    }
  }
  if (mesh.is_boundary_vertex(at.vertex)) return Ray<K>{-1, {}};
  throw InputError("the direction at vertex " + std::to_string(at.vertex) +
                   " points into none of its faces once projected onto the tangent plane (the vertex's star "
                   "folds over): give another point or direction");
}

}  // namespace

template <Kernel K>
SourceGeodesic<K> trace_source_geodesic(const Mesh<K>& mesh, const std::array<InputNumber, 3>& point,
                                        const std::array<InputNumber, 3>& direction, DegeneracyLog& log,
                                        const WalkOptions& options) {
  using R = typename K::Rational;
  const R3<R> v{K::rational_from_input(direction[0]), K::rational_from_input(direction[1]),
                K::rational_from_input(direction[2])};
  if (K::rational_sign(dot3(v, v), 0.0) == Sign::zero) throw InputError("the direction is the zero vector");

  const SnappedPoint<K> snapped = snap_to_mesh(mesh, point, log);
  const SurfacePoint<K>& start = snapped.point;
  const long max_steps = options.max_steps > 0 ? options.max_steps : 16L * mesh.num_faces() + 64;

  SourceGeodesic<K> result;
  result.snap_distance = snapped.distance;
  SelfIntersectionGuard<K> guard(mesh);
  if (start.kind == PointKind::vertex) guard.visit_vertex(start.vertex);

  const Ray<K> forward = launch(mesh, start, v, log);
  const R3<R> minus_v{R(-v[0]), R(-v[1]), R(-v[2])};

  // The backward ray: −D in the same face, carried across the edge or round the vertex
  // when the user point lies on one, so that the two halves meet straight (θl = θr).
  Ray<K> backward{-1, {}};
  auto state_at = [&](const Ray<K>& ray) {
    WalkState<K> s{ray.face, start.xyz, start.kind, -1, ray.direction, start.xyz};
    if (start.kind == PointKind::vertex) s.element = start.vertex;
    if (start.kind == PointKind::edge) {
      const int h = start.halfedge;
      s.element = Mesh<K>::face_of(h) == ray.face ? h : mesh.twin(h);
    }
    return s;
  };
  if (forward.face >= 0) {
    result.start_face = forward.face;
    result.direction = unit_double(forward.direction);
    if (start.kind == PointKind::face) {
      backward = Ray<K>{forward.face, -forward.direction};
    } else if (start.kind == PointKind::edge) {
      const int h_here = Mesh<K>::face_of(start.halfedge) == forward.face ? start.halfedge : mesh.twin(start.halfedge);
      // −D leaves the forward face through the edge (or runs along it).
      const int across = mesh.twin(h_here);
      const Vec3<K> u = mesh.edge_vector(h_here);
      const Vec3<K>& n = mesh.normal(forward.face);
      const Sign into = turn_sign<K>(u, -forward.direction, n, u.approx_norm() * n.approx_norm());
      if (into == Sign::zero) {
        backward = Ray<K>{forward.face, -forward.direction};
      } else if (across >= 0) {
        backward = Ray<K>{Mesh<K>::face_of(across), mesh.unfold_across(h_here, -forward.direction)};
      }
    } else if (!mesh.is_boundary_vertex(start.vertex)) {
      backward = straightest_exit(mesh, start.vertex, forward, log);
    }
  } else {
    // The direction leaves M at once: walk the other way only.
    const Ray<K> other = launch(mesh, start, minus_v, log);
    if (other.face < 0) {
      throw InputError("the direction leaves the mesh on both sides of the boundary point: give a direction "
                       "along the surface");
    }
    backward = other;
    result.start_face = other.face;
    result.direction = unit_double(-other.direction);
  }

  std::vector<SurfacePoint<K>> ahead, behind;
  try {
    if (forward.face >= 0) half_walk(mesh, state_at(forward), +1, guard, ahead, result.stats, max_steps, log);
    if (backward.face >= 0) half_walk(mesh, state_at(backward), -1, guard, behind, result.stats, max_steps, log);
  } catch (SelfCrossing& e) {
    for (auto p = behind.rbegin(); p != behind.rend(); ++p) e.walked.push_back(p->xyz.to_double());
    e.walked.push_back(start.xyz.to_double());
    for (const auto& p : ahead) e.walked.push_back(p.xyz.to_double());
    throw;
  }

  auto& pts = result.curve.points;
  pts.assign(behind.rbegin(), behind.rend());
  result.user_index = pts.size();
  pts.push_back(start);
  pts.insert(pts.end(), ahead.begin(), ahead.end());
  return result;
}

template <Kernel K>
Polyline<K> walk_to_boundary(const Mesh<K>& mesh, const SurfacePoint<K>& start, int face, const Vec3<K>& direction,
                             DegeneracyLog& log, const WalkOptions& options) {
  WalkState<K> state{face, start.xyz, start.kind, -1, direction, start.xyz};
  if (start.kind == PointKind::vertex) state.element = start.vertex;
  if (start.kind == PointKind::edge)
    state.element = Mesh<K>::face_of(start.halfedge) == face ? start.halfedge : mesh.twin(start.halfedge);
  SelfIntersectionGuard<K> guard(mesh);
  if (start.kind == PointKind::vertex) guard.visit_vertex(start.vertex);
  const long max_steps = options.max_steps > 0 ? options.max_steps : 16L * mesh.num_faces() + 64;
  Polyline<K> out;
  out.points.push_back(start);
  WalkStats stats;
  half_walk(mesh, state, +1, guard, out.points, stats, max_steps, log, options.at_vertices, options.stop_vertex);
  return out;
}

#define STRAIGHTSTRIP_INSTANTIATE_WALK(K)                                                                   \
  template SnappedPoint<K> snap_to_mesh<K>(const Mesh<K>&, const std::array<InputNumber, 3>&, DegeneracyLog&); \
  template Ray<K> straightest_exit<K>(const Mesh<K>&, int, const Ray<K>&, DegeneracyLog&);                   \
  template SourceGeodesic<K> trace_source_geodesic<K>(const Mesh<K>&, const std::array<InputNumber, 3>&,     \
                                                      const std::array<InputNumber, 3>&, DegeneracyLog&,     \
                                                      const WalkOptions&);                                    \
  template Polyline<K> walk_to_boundary<K>(const Mesh<K>&, const SurfacePoint<K>&, int, const Vec3<K>&,          \
                                           DegeneracyLog&, const WalkOptions&);
STRAIGHTSTRIP_INSTANTIATE_WALK(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_WALK(ExactKernel)

}  // namespace straightstrip
