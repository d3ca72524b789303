#include "upper_bound/upper_bound.h"

#include "mesh/boundary_distance.h"
#include "mesh/incidence.h"
#include "windows/windows_instantiations.h"
#include "kernel/predicates.h"
#include "walk/walk.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <tuple>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace straightstrip {
namespace {

// A line of a face's plane as {x : dot(x, m) = c}; "inside" is dot(x, m) − c ≥ 0.
template <Kernel K>
struct Line2 {
  Vec3<K> m;
  typename K::FT c;
  double scale;  // |m| times a length of the mesh: the size of the terms of dot(x, m) − c
};

// One end of a piece while it is being cut: where it is and why it is there.
template <Kernel K>
struct Cut {
  PieceEnd end = PieceEnd::window_ray;
  int edge = -1;
};

// Which line of which window a bound on a level line came from (for zeros known by construction).
enum class LineRole : std::uint8_t { other, ray0, ray1, source, level };
struct LineTag {
  int window = -1;
  LineRole role = LineRole::other;
};

template <Kernel K>
class Tracer {
 public:
  using FT = typename K::FT;
  using V = Vec3<K>;

  Tracer(const Mesh<K>& mesh, const WindowPropagation<K>& wp, const Polyline<K>& S,
         std::span<const LevelPoint> level_points, int side, const FT& delta, DegeneracyLog& log,
         UpperBoundStats& stats)
      : mesh_(mesh), wp_(wp), S_(S), level_points_(level_points), side_(side), delta_(delta),
        delta_d_(K::to_double(delta)), log_(log), stats_(stats), diagonal_(mesh.diagonal()) {}

  // Windows of one face with one distance function (the same one, not merely equal values):
  // neighbours there (a shared ray, on opposite sides) of the same kind and, for vertex
  // windows, the same pseudo-source event; a distance function is continuous across such a
  // ray and has the same gradient on it. Only within a face: beyond a non-flat vertex one
  // window's function goes on differently on its two sides, so the relation does not carry
  // from face to face. Such windows never overlap, and their level curves are one curve:
  // comparing points of them would be an exact-zero test.
  void find_functions() {
    const auto& ws = wp_.windows();
    function_.assign(ws.size(), -1);
    for (size_t i = 0; i < ws.size(); ++i) function_[i] = static_cast<int>(i);
    auto root = [&](int x) {
      while (function_[static_cast<size_t>(x)] != x)
        x = function_[static_cast<size_t>(x)] = function_[static_cast<size_t>(function_[static_cast<size_t>(x)])];
      return x;
    };
    for (int f = 0; f < mesh_.num_faces(); ++f) {
      const auto& in_face = wp_.windows_in_face(f);
      for (size_t a = 0; a < in_face.size(); ++a) {
        for (size_t b = a + 1; b < in_face.size(); ++b) {
          const Window<K>& x = ws[static_cast<size_t>(in_face[a])];
          const Window<K>& y = ws[static_cast<size_t>(in_face[b])];
          if (x.dominated || y.dominated || x.kind != y.kind) continue;
          if (x.kind == WindowKind::vertex && x.pseudo_source != y.pseudo_source) continue;
          if (x.ray_id[1] != y.ray_id[0] && x.ray_id[0] != y.ray_id[1]) continue;
          function_[static_cast<size_t>(root(x.id))] = root(y.id);
        }
      }
    }
    for (size_t i = 0; i < ws.size(); ++i) function_[i] = root(static_cast<int>(i));

    // Across faces: windows of one source (one straight run of S — segments joined at edge
    // crossings and flat vertices — or one pseudo-source event) with no non-flat vertex's key
    // between theirs in the order unfold alike: no curvature lies between their paths (a
    // vertex there would have been reached by a window between them). Kept apart from the
    // relation above: joining the two would carry a face's equality to faces beyond a vertex.
    const auto& P = S_.points;
    std::vector<int> run(P.size() + 1, 0);
    for (size_t m = 1; m < P.size(); ++m) {
      run[m] = run[m - 1] + (source_bends_at(mesh_, S_, wp_.joints(), m) ? 1 : 0);
    }
    const auto& keys = wp_.non_flat_keys();
    std::map<std::tuple<int, int, long>, int> ids;
    class_.assign(ws.size(), -1);
    for (const Window<K>& w : ws) {
      const long rank = std::upper_bound(keys.begin(), keys.end(), w.order) - keys.begin();
      const bool linear = w.kind == WindowKind::linear;
      const int source = linear ? run[static_cast<size_t>(std::max(w.segment, 0))] : w.source_event;
      const auto it = ids.emplace(std::make_tuple(linear ? 0 : 1, source, rank), static_cast<int>(ids.size())).first;
      class_[static_cast<size_t>(w.id)] = it->second;
    }
  }
  bool same_function(const Window<K>& a, const Window<K>& b) const {
    return function_[static_cast<size_t>(a.id)] == function_[static_cast<size_t>(b.id)] ||
           class_[static_cast<size_t>(a.id)] == class_[static_cast<size_t>(b.id)];
  }
  // Identities (Bound::line, ArcPoint::id) of o's level curve and of its radical line with w.
  static constexpr std::int64_t kLevelBase = std::int64_t(1) << 40;
  std::int64_t level_id(const Window<K>& o) const { return kLevelBase + function_[static_cast<size_t>(o.id)]; }
  std::int64_t level_class(const Window<K>& o) const { return kLevelBase + class_[static_cast<size_t>(o.id)]; }
  // The identity (Bound::line and line2) of the line of edge h of the current face, which a
  // window's ray or S's segment may run along (edge_line_of).
  static constexpr std::int64_t kEdgeBase = std::int64_t(1) << 42;
  static std::int64_t edge_id(int h) { return 2 * (kEdgeBase + h); }

  std::vector<UpperBoundPiece<K>> pieces() {
    find_functions();
    std::vector<UpperBoundPiece<K>> out;
    for (const Window<K>& w : wp_.windows()) {
      if (w.dominated) continue;
      stage_ = "own region";
      other_ = -1;
      std::vector<const Window<K>*> others;
      twins_.clear();
      bool covered = false;  // by an earlier twin's whole corner of this face
      for (int id : wp_.windows_in_face(w.face)) {
        const Window<K>& o = wp_.windows()[id];
        if (o.id == w.id || o.dominated || same_function(o, w) || !may_overlap(w, o)) continue;
        stage_ = "twin pseudo-sources";
        other_ = o.id;
        if (twin(w, o)) {
          if (!(o.order < w.order)) continue;  // w is the earlier twin: the overlap is its own
          if (whole_corner(o)) covered = true;
          twins_.push_back(o.id);
        }
        others.push_back(&o);
      }
      stage_ = "own region";
      other_ = -1;
      if (covered) continue;
      // Functions of w's neighbours here: their level curves touch w's own where the two
      // meet (a line tangent to a fan's circle at a saddle, two fans' circles at a shared ray),
      // so any window of theirs only touches w's level curve: no crossing to compute.
      tangent_.clear();
      for (int id : wp_.windows_in_face(w.face)) {
        const Window<K>& o = wp_.windows()[static_cast<size_t>(id)];
        if (o.id != w.id && !o.dominated && (o.ray_id[1] == w.ray_id[0] || o.ray_id[0] == w.ray_id[1]))
          tangent_.push_back(o.id);
      }
      stats_.clipped_pairs += static_cast<long>(others.size());
      try {
        if (w.kind == WindowKind::linear) {
          linear_pieces(w, others, out);
        } else {
          arc_pieces(w, others, out);
        }
      } catch (const UndecidableSign& e) {
        std::string others_text;
        for (const Window<K>* o : others) {
          others_text += ' ';
          others_text += std::to_string(o->id);
        }
        throw UndecidableSign(std::string(e.what()) + ", tracing the upper bound (" + stage_ + ", other window " + std::to_string(other_) + ") in window " + std::to_string(w.id) +
                              " (face " + std::to_string(w.face) + ", overlapping windows:" + others_text + ")");
      }
    }
    return out;
  }

  double diagonal() const { return diagonal_; }

 private:
  int current_ = -1;  // the linear window whose pieces are being cut (meet_at_a_level_point)
  Sign sg(const FT& v, double scale) const { return K::sign(v, scale); }
  const V& normal(int f) const { return mesh_.normal(f); }

  // Can the regions of windows a and b (of one face) overlap? Neighbours never do (one
  // boundary ray, on opposite sides). Otherwise geodesics from S overlap only beyond a
  // spherical vertex, where those passing it on the left reach over those passing it on the
  // right, by an angle 2π − Θ that, far enough out, takes in any number of windows beyond
  // its own. Windows are ordered left to right, so a and b can overlap only if a spherical
  // vertex's key lies between theirs. Windows with none between them tile without overlap and
  // have one distance function: comparing them would compare a function with itself.
  bool may_overlap(const Window<K>& a0, const Window<K>& b0) const {
    if (a0.ray_id[1] == b0.ray_id[0] || a0.ray_id[0] == b0.ray_id[1]) return false;
    const bool a_first = a0.order < b0.order;
    const Window<K>& a = a_first ? a0 : b0;
    const Window<K>& b = a_first ? b0 : a0;
    const auto& keys = wp_.spherical_split_keys();
    const auto it = std::upper_bound(keys.begin(), keys.end(), a.order);
    return it != keys.end() && *it < b.order;
  }

  // The ray of w that runs exactly along edge h of its face (windows.h: ray_vertices), or −1.
  int along_ray(const Window<K>& w, int h) const {
    const int k = h - 3 * w.face;
    const unsigned both = (1u << k) | (1u << ((k + 1) % 3));
    for (int r = 0; r < 2; ++r)
      if ((w.ray_vertices[static_cast<size_t>(r)] & both) == both) return r;
    return -1;
  }
  // The edge of o's face that o's strip of S runs along (both ends of its segment lie on that
  // edge, as the walk placed them), or −1: the strip's source line is then that edge's line.
  int source_edge(const Window<K>& o) const {
    if (o.origin != WindowOrigin::source_segment || o.segment < 0) return -1;
    const auto on = [&](const SurfacePoint<K>& x, int h) {
      if (x.kind == PointKind::vertex) return x.vertex == mesh_.source(h) || x.vertex == mesh_.target(h);
      return x.kind == PointKind::edge && (x.halfedge == h || x.halfedge == mesh_.twin(h));
    };
    const auto at = static_cast<size_t>(o.segment);
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * o.face + i;
      if (on(S_.points[at], h) && on(S_.points[at + 1], h)) return h;
    }
    return -1;
  }
  // Edge h's identity when ray r of o runs along it, or o's source line (r = 2) does; else −1.
  std::int64_t edge_line_of(const Window<K>& o, int r) const {
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * o.face + i;
      if (r < 2 ? along_ray(o, h) == r : source_edge(o) == h) return edge_id(h);
    }
    return -1;
  }
  // How a piece ending on ray r of w ends: on the face edge along it, if there is one.
  Cut<K> ray_cut(const Window<K>& w, int r) const {
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * w.face + i;
      if (along_ray(w, h) == r) return {mesh_.twin(h) < 0 ? PieceEnd::mesh_boundary : PieceEnd::face_edge, h};
    }
    return {PieceEnd::window_ray, -1};
  }

  Line2<K> through(const V& a, const V& m) const {
    return {m, dot<K>(a, m), m.approx_norm() * (a.approx_norm() + diagonal_ + 1.0)};
  }
  // Right of ray 0, left of ray 1 (windows.h's conventions), as inside-lines.
  Line2<K> ray_line(const Window<K>& w, int i) const {
    const V& n = normal(w.face);
    return through(w.base[i], i == 0 ? cross<K>(w.dir[0], n) : cross<K>(n, w.dir[1]));
  }
  Line2<K> edge_line(int h) const {
    return through(mesh_.point(mesh_.source(h)), cross<K>(normal(Mesh<K>::face_of(h)), mesh_.edge_vector(h)));
  }
  FT value(const Line2<K>& l, const V& x) const { return dot<K>(x, l.m) - l.c; }
  Sign side_of(const Line2<K>& l, const V& x) const { return sg(value(l, x), l.scale); }

  // One vertex reached along two paths at one distance (a saddle on a mirror line, reached
  // from either side) emits a pseudo-source per arrival. Where their cones overlap, windows of
  // the two in one face, with one unfolded image of the vertex, have one distance function;
  // both would trace the same arcs there. The earlier twin (in the left-to-right order) keeps
  // the overlap: the later one's arcs are cut by its region alone.
  bool twin(const Window<K>& w, const Window<K>& o) const {
    if (w.kind != WindowKind::vertex || o.kind != WindowKind::vertex || w.pseudo_source != o.pseudo_source ||
        w.source_event == o.source_event)
      return false;
    const double sigma_scale = delta_d_ + std::abs(K::to_double(w.sigma));
    try {  // (sign() itself settles values apart from zero before any zero proof)
      if (sg(w.sigma - o.sigma, sigma_scale) != Sign::zero) return false;
      if (same_point(w.source_point, o.source_point)) return true;
      const double scale = w.source_point.approx_norm() + diagonal_ + 1.0;
      const V d = w.source_point - o.source_point;
      return sg(d.x, scale) == Sign::zero && sg(d.y, scale) == Sign::zero && sg(d.z, scale) == Sign::zero;
    } catch (const UndecidableSign&) {
      return false;  // not known to be one function: the two are cut against each other as before
    }
  }
  // A fan sector spanning its face's whole corner at the pseudo-source: both rays run along
  // the corner's edges (as decided in propagation). Every window of the face whose source is
  // that corner lies inside it, so a later twin there has nothing of its own; cutting it
  // would compare points of one line found twice (deep exact zeros).
  bool whole_corner(const Window<K>& o) const {
    if (o.origin != WindowOrigin::fan_sector) return false;
    int along = 0;
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * o.face + i;
      if (mesh_.source(h) != o.pseudo_source && mesh_.target(h) != o.pseudo_source) continue;
      const int r = along_ray(o, h);
      if (r >= 0) along |= 1 << r;
    }
    return along == 3;
  }
  bool is_twin(const Window<K>& o) const { return std::find(twins_.begin(), twins_.end(), o.id) != twins_.end(); }

  // The set where another window w' is closer than δ: its region (closed) and d_w' < δ; for
  // an earlier twin of w, its region alone (there the two are one function).
  bool closer(const Window<K>& o, const V& x) const {
    if (side_of(ray_line(o, 0), x) == Sign::negative || side_of(ray_line(o, 1), x) == Sign::negative) return false;
    if (is_twin(o)) return true;
    if (o.kind == WindowKind::linear) {
      if (side_of(through(o.source_point, o.axis), x) == Sign::negative) return false;
      const FT d = dot<K>(x - o.source_point, o.axis) * o.inv_norm - delta_;
      return sg(d, delta_d_ + (x - o.source_point).approx_norm()) == Sign::negative;
    }
    const FT room = delta_ - o.sigma;
    if (sg(room, delta_d_) != Sign::positive) return false;
    const V r = x - o.source_point;
    const double rn = r.approx_norm();
    return sg(dot<K>(r, r) - room * room, rn * rn + delta_d_ * delta_d_) == Sign::negative;
  }

  // --- zeros known by construction: a severed source's points on its own strips' δ-lines -----
  // A severed source S keeps part of its parent and passes through points of the parent's U
  // (its level points, LevelPoint in upper_bound.h): such a point X lies exactly δ from a kept
  // segment, so the level line of that segment's window passes through X, as do the lines of the
  // windows of S's segments at X (their source line, the perpendicular at X). Two bounds on w's
  // level line from two of those lines are then one point; proving it from the numbers would
  // take the exact kernel through every unfolding since the parent's start (thesis 3.5; an
  // exact-zero test that grows with every face crossed). It is known here instead, when all
  // three lines carry X by the same development: from one face holding X across the same edges
  // into w's face.
  struct Development {
    int from = -1;               // the face where the line passes through X itself
    std::vector<int> crossings;  // the entry halfedges from there to the window's face
    bool operator==(const Development&) const = default;
  };
  // The linear window x and its ancestors, x first, back to its strip of S (or to where a
  // vertex window's cone began).
  std::vector<const Window<K>*> ancestry(const Window<K>& x) const {
    std::vector<const Window<K>*> out{&x};
    while (out.back()->parent >= 0 && out.back()->kind == WindowKind::linear)
      out.push_back(&wp_.windows()[static_cast<size_t>(out.back()->parent)]);
    return out;
  }
  // How x's data was carried from its ancestor chain[k] (through_edge children cross one edge).
  static Development development(const std::vector<const Window<K>*>& chain, size_t k) {
    Development d{chain[k]->face, {}};
    for (size_t i = k; i-- > 0;) d.crossings.push_back(chain[i]->halfedge);
    return d;
  }
  // The same development without crossings straight back over the edge just crossed, so that
  // two descriptions of one path compare equal.
  Development reduced(Development d) const {
    std::vector<int> path;
    for (const int h : d.crossings) {
      if (!path.empty() && mesh_.twin(h) == path.back()) {
        path.pop_back();
      } else {
        path.push_back(h);
      }
    }
    d.crossings = std::move(path);
    return d;
  }
  // The source's points (index, development) that the tagged line passes through by construction.
  std::vector<std::pair<size_t, Development>> source_points_on(const LineTag& tag) const {
    std::vector<std::pair<size_t, Development>> out;
    if (tag.window < 0 || tag.role == LineRole::other) return out;
    const Window<K>& x = wp_.windows()[static_cast<size_t>(tag.window)];
    if (x.kind != WindowKind::linear) return out;
    const auto chain = ancestry(x);
    const Window<K>& root = *chain.back();
    if (root.origin != WindowOrigin::source_segment) return out;
    const Development d = reduced(development(chain, chain.size() - 1));
    if (tag.role == LineRole::level) {
      // x's level line is its segment's developed along d; a level point lies on that
      // segment's level line developed along its own crossings: carried back across those
      // and on along d, it lies on x's.
      for (const LevelPoint& lp : level_points_) {
        if (lp.segment != static_cast<size_t>(root.segment) || lp.face != root.face) continue;
        Development back{lp.crossings.empty() ? lp.face : Mesh<K>::face_of(lp.crossings.back()), {}};
        for (auto h = lp.crossings.rbegin(); h != lp.crossings.rend(); ++h) back.crossings.push_back(mesh_.twin(*h));
        back.crossings.insert(back.crossings.end(), d.crossings.begin(), d.crossings.end());
        out.push_back({lp.index, reduced(std::move(back))});
      }
      return out;
    }
    const size_t i = static_cast<size_t>(root.segment);
    if (tag.role == LineRole::source) {
      out.push_back({i, d});
      out.push_back({i + 1, d});
      return out;
    }
    const std::int64_t id = x.ray_id[tag.role == LineRole::ray0 ? 0 : 1];
    for (int r = 0; r < 2; ++r)  // the root's ray r starts at S's point (windows.cpp: base[0] first along the side)
      if (root.ray_id[static_cast<size_t>(r)] == id) out.push_back({(r == 0) == (side_ > 0) ? i : i + 1, d});
    return out;
  }
  // Whether the lines of bounds a and b and w's own level line all pass through one point of
  // the source, developed alike (then the two bounds on w's level line are that point).
  bool meet_at_a_level_point(const LineTag& a, const LineTag& b) const {
    if (current_ < 0 || level_points_.empty()) return false;
    const auto on_w = source_points_on({current_, LineRole::level});
    if (on_w.empty()) return false;
    const auto on_a = source_points_on(a), on_b = source_points_on(b);
    for (const auto& x : on_w)
      if (std::find(on_a.begin(), on_a.end(), x) != on_a.end() && std::find(on_b.begin(), on_b.end(), x) != on_b.end())
        return true;
    return false;
  }

  // --- linear windows: a segment of the line at distance δ ------------------------------------
  // A bound on the parameter, with the identity of the ray that made it (Window::ray_id):
  // two bounds from one ray are one point, known without arithmetic (under the exact kernel,
  // comparing them would be an exact-zero test on two computations of one line).
  struct Bound {
    FT s;
    Cut<K> cut;
    std::int64_t line = -1;
    std::int64_t line2 = -1;  // a second identity (a level curve's function across faces; the edge a line runs along)
    LineTag tag;              // which window's which line made it
  };
  Sign compare_bounds(const Bound& a, const Bound& b, double scale) const {
    if (a.line >= 0 && a.line == b.line) return Sign::zero;
    if (a.line2 >= 0 && a.line2 == b.line2) return Sign::zero;
    try {
      return sg(a.s - b.s, scale);
    } catch (const UndecidableSign&) {
      // Only where the exact kernel cannot decide: the zero may be one known by construction.
      if (meet_at_a_level_point(a.tag, b.tag)) return Sign::zero;
      throw;
    }
  }
  struct Interval {
    Bound lo, hi;
  };
  // For error messages: where a bound lies and which line made it (2·ray id, 2·level id + k).
  static std::string bound_text(const Bound& b) {
    std::string t = "s≈" + std::to_string(K::approx(b.s)) + " line " + std::to_string(b.line);
    if (b.line2 >= 0) t += "/" + std::to_string(b.line2);
    t += " cut " + std::to_string(static_cast<int>(b.cut.end)) + ":" + std::to_string(b.cut.edge);
    return t;
  }

  void linear_pieces(const Window<K>& w, const std::vector<const Window<K>*>& others,
                     std::vector<UpperBoundPiece<K>>& out) {
    const int f = w.face;
    const V& n = normal(f);
    const V x0 = w.source_point + (delta_ * w.inv_norm) * w.axis;
    const V t = cross<K>(w.axis, n);  // from ray 0 towards ray 1
    const double t_norm = t.approx_norm();
    std::optional<Bound> lo, hi;
    // Constrains the parameter s of x0 + s·t by an inside-line; false when nothing is left.
    // `line`: the line's identity for Bound::line.
    auto constrain = [&](const Line2<K>& l, Cut<K> cut, std::optional<Bound>& lo_, std::optional<Bound>& hi_,
                         bool* along = nullptr, std::int64_t line = -1, std::int64_t line2 = -1, LineTag tag = {}) {
      const FT g0 = value(l, x0), gt = dot<K>(t, l.m);
      stage_ = "parallel test";
      const Sign st = sg(gt, t_norm * l.m.approx_norm());
      if (st == Sign::zero) {  // parallel
        stage_ = "coincidence test";
        const Sign s0 = sg(g0, l.scale);
        if (s0 == Sign::zero && along) *along = true;
        return s0 != Sign::negative;
      }
      const FT s = -g0 / gt;
      stage_ = "bound comparison";
      const double scale = std::abs(K::approx(s)) + 1.0 / (t_norm + 1e-300) * (diagonal_ + 1.0);
      const Bound b{s, cut, line, line2, tag};
      if (st == Sign::positive) {
        if (!lo_ || compare_bounds(b, *lo_, scale) == Sign::positive) lo_ = b;
      } else {
        if (!hi_ || compare_bounds(b, *hi_, scale) == Sign::negative) hi_ = b;
      }
      return true;
    };
    current_ = w.id;
    if (!constrain(ray_line(w, 0), ray_cut(w, 0), lo, hi, nullptr, 2 * w.ray_id[0], -1, {w.id, LineRole::ray0})) return;
    if (!constrain(ray_line(w, 1), ray_cut(w, 1), lo, hi, nullptr, 2 * w.ray_id[1], -1, {w.id, LineRole::ray1})) return;
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * f + i;
      if (along_ray(w, h) >= 0) continue;  // the ray's bound is this edge's
      bool along = false;
      const Cut<K> cut{mesh_.twin(h) < 0 ? PieceEnd::mesh_boundary : PieceEnd::face_edge, h};
      if (!constrain(edge_line(h), cut, lo, hi, &along, edge_id(h), edge_id(h))) return;
      // U exactly along the edge this window came in through: the parent's piece has it.
      if (along && w.origin == WindowOrigin::through_edge && h == w.halfedge) return;
    }
    if (!lo || !hi) throw std::logic_error("upper bound: a window's level line is unbounded in its face");
    auto scale_of = [&](const FT& a, const FT& b) {
      return std::abs(K::approx(a)) + std::abs(K::approx(b)) + (diagonal_ + 1.0) / (t_norm + 1e-300);
    };
    if (sg(hi->s - lo->s, scale_of(hi->s, lo->s)) != Sign::positive) return;

    std::vector<Interval> kept{{*lo, *hi}};
    for (const Window<K>* o : others) {
      other_ = o->id;
      // The part of the line where o is closer than δ: one interval (o's closer set is convex).
      std::optional<Bound> olo, ohi;
      const Cut<K> cut{PieceEnd::envelope, -1};
      // Lines of o that run along an edge of this face carry that edge's identity too (one
      // line: comparing its points would be an exact-zero test, docs/exactness.md).
      if (!constrain(ray_line(*o, 0), cut, olo, ohi, nullptr, 2 * o->ray_id[0], edge_line_of(*o, 0), {o->id, LineRole::ray0}))
        continue;
      if (!constrain(ray_line(*o, 1), cut, olo, ohi, nullptr, 2 * o->ray_id[1], edge_line_of(*o, 1), {o->id, LineRole::ray1}))
        continue;
      if (o->kind == WindowKind::linear) {
        const std::int64_t along_edge = edge_line_of(*o, 2);
        if (!constrain(through(o->source_point, o->axis), cut, olo, ohi, nullptr, along_edge, along_edge,
                       {o->id, LineRole::source}))
          continue;
        const V level = o->source_point + (delta_ * o->inv_norm) * o->axis;
        if (!constrain(through(level, -o->axis), cut, olo, ohi, nullptr, 2 * level_id(*o), 2 * level_class(*o),
                       {o->id, LineRole::level}))
          continue;
      } else {
        const FT room = delta_ - o->sigma;
        if (sg(room, delta_d_) != Sign::positive) continue;
        if (touches(*o)) continue;  // tangent to w's line: o is closer nowhere on it
        const V r = x0 - o->source_point;
        const FT A = dot<K>(t, t), B = FT(2) * dot<K>(t, r), C = dot<K>(r, r) - room * room;
        const FT disc = B * B - FT(4) * A * C;
        stage_ = "discriminant";
        const double rn = r.approx_norm();
        if (sg(disc, 4 * (t_norm * rn) * (t_norm * rn) + 4 * t_norm * t_norm * (rn * rn + delta_d_ * delta_d_)) !=
            Sign::positive)
          continue;
        const FT root = K::sqrt(disc);
        const FT s1 = (-B - root) / (FT(2) * A), s2 = (-B + root) / (FT(2) * A);
        const double sc = (diagonal_ + 1.0) / (t_norm + 1e-300);
        // One circle for all o of one function: its two points keep their identities.
        const Bound b1{s1, cut, 2 * level_id(*o), 2 * level_class(*o), {}};
        const Bound b2{s2, cut, 2 * level_id(*o) + 1, 2 * level_class(*o) + 1, {}};
        if (!olo || compare_bounds(b1, *olo, sc + std::abs(K::approx(s1))) == Sign::positive) olo = b1;
        if (!ohi || compare_bounds(b2, *ohi, sc + std::abs(K::approx(s2))) == Sign::negative) ohi = b2;
      }
      stage_ = "interval subtraction";
      // An empty closer set first (comparing its ends with the kept ones could compare a
      // neighbour's level line with this one's: the same line).
      if (olo && ohi && compare_bounds(*ohi, *olo, scale_of(ohi->s, olo->s)) != Sign::positive) continue;
      std::vector<Interval> next;
      for (const Interval& k : kept) {
        auto cmp = [&](const Bound& a, const Bound& b) {
          try {
            return compare_bounds(a, b, scale_of(a.s, b.s));
          } catch (const UndecidableSign& e) {
            throw UndecidableSign(std::string(e.what()) + " (comparing the bounds " + bound_text(a) + " and " +
                                  bound_text(b) + ")");
          }
        };
        const bool misses = (olo && cmp(*olo, k.hi) != Sign::negative) || (ohi && cmp(*ohi, k.lo) != Sign::positive) ||
                            (olo && ohi && cmp(*ohi, *olo) != Sign::positive);
        if (misses) {
          next.push_back(k);
          continue;
        }
        if (olo && cmp(*olo, k.lo) == Sign::positive)
          next.push_back({k.lo, Bound{olo->s, {PieceEnd::envelope, o->id}, olo->line, olo->line2, olo->tag}});
        if (ohi && cmp(*ohi, k.hi) == Sign::negative)
          next.push_back({Bound{ohi->s, {PieceEnd::envelope, o->id}, ohi->line, ohi->line2, ohi->tag}, k.hi});
      }
      kept = std::move(next);
      if (kept.empty()) return;
    }
    for (const Interval& k : kept) {
      UpperBoundPiece<K> p;
      p.face = f;
      p.window = w.id;
      p.a = x0 + k.lo.s * t;
      p.b = x0 + k.hi.s * t;
      set_ends(p, k.lo.cut, k.hi.cut);
      p.level_a = k.lo.tag.role == LineRole::level ? k.lo.tag.window : -1;
      p.level_b = k.hi.tag.role == LineRole::level ? k.hi.tag.window : -1;
      p.key = placement(w, p);
      out.push_back(std::move(p));
    }
  }

  // --- vertex windows: arcs about the pseudo-source, clipped exactly, then chords ------------
  struct ArcPoint {
    V x;
    Cut<K> cut;
    std::int64_t id = -1;  // 2·ray id + (1: ahead along the ray): one point, however computed
    std::int64_t id2 = -1;
    bool same(const ArcPoint& o) const { return (id >= 0 && id == o.id) || (id2 >= 0 && id2 == o.id2); }
  };

  void arc_pieces(const Window<K>& w, const std::vector<const Window<K>*>& others,
                  std::vector<UpperBoundPiece<K>>& out) {
    const int f = w.face;
    const V& n = normal(f);
    const V& p = w.source_point;
    const FT rho = delta_ - w.sigma;
    if (sg(rho, delta_d_) != Sign::positive) return;
    const FT rho2 = rho * rho;
    const double rho_d = K::to_double(rho);
    const FT inv_n = mesh_.inverse_length(mesh_.normal_norm2(f));
    auto on_ray = [&](int i) {
      return p + (rho / K::sqrt(dot<K>(w.dir[i], w.dir[i]))) * w.dir[i];
    };
    const Line2<K> r0 = ray_line(w, 0), r1 = ray_line(w, 1);
    auto in_sector = [&](const V& x) {
      return side_of(r0, x) != Sign::negative && side_of(r1, x) != Sign::negative;
    };
    std::vector<ArcPoint> pts;
    // Where the circle meets an inside-line, inside the sector.
    // `ray`, `which`: the line is ray `which` (0, 1) of a window, with that ray id.
    // `ray`, `which` as above; or `level` ≥ 0: the identity of a level curve (or radical line)
    // shared by all windows of one function, whose two points are told apart by `k`.
    auto meet = [&](const Line2<K>& l, Cut<K> cut, std::int64_t ray = -1, int which = 0, std::int64_t level = -1,
                    std::int64_t level2 = -1) {
      if (ray >= 0 && (ray == w.ray_id[0] || ray == w.ray_id[1])) return;  // one of w's own rays
      const FT gp = value(l, p), mm = dot<K>(l.m, l.m);
      const FT D = rho2 * mm - gp * gp;
      const double md = l.m.approx_norm();
      if (sg(D, (rho_d * md) * (rho_d * md) + l.scale * l.scale) != Sign::positive) return;
      const V foot = p - (gp / mm) * l.m;
      const V u = cross<K>(n, l.m);
      const FT off = K::sqrt(D) / mm * inv_n;
      for (int k = 0; k < 2; ++k) {
        const V x = k == 0 ? foot + off * u : foot - off * u;
        // u = cross(n, m) runs along ray 0 and against ray 1 (ray_line's normals).
        const bool ahead = (k == 0) == (which == 0);
        stage_ = ray >= 0 ? "arc: a ray's point in the sector" : level >= 0 ? "arc: a level point in the sector" : "arc: an edge point in the sector";
        const std::int64_t id = ray >= 0 ? 2 * ray + (ahead ? 1 : 0) : level >= 0 ? 2 * level + k : -1;
        if (in_sector(x)) pts.push_back({x, cut, id, level2 >= 0 ? 2 * level2 + k : -1});
      }
    };
    const int corner = w.origin == WindowOrigin::fan_sector ? w.pseudo_source : -1;
    std::vector<Line2<K>> face_lines;
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * f + i;
      face_lines.push_back(edge_line(h));
      // A fan sector lies in the face's corner at its pseudo-source: only the far edge bounds it
      // (the corner's own edges may be its rays: meeting them would compare a point with itself).
      if (corner >= 0 && (mesh_.source(h) == corner || mesh_.target(h) == corner)) continue;
      if (along_ray(w, h) >= 0) continue;  // meets the circle where the ray does
      meet(face_lines.back(), {mesh_.twin(h) < 0 ? PieceEnd::mesh_boundary : PieceEnd::face_edge, h});
    }
    for (const Window<K>* o : others) {
      other_ = o->id;
      const Cut<K> cut{PieceEnd::envelope, o->id};
      stage_ = "arc meets another window's ray";
      meet(ray_line(*o, 0), cut, o->ray_id[0], 0);
      meet(ray_line(*o, 1), cut, o->ray_id[1], 1);
      stage_ = "arc meets another window's level curve";
      if (o->kind == WindowKind::linear) {
        // (Not o's source line: points of w's arc lie at distance δ > 0, in front of S in any
        // unfolding that covers them; closer() still tests it.)
        if (!touches(*o))  // tangent to w's circle: no crossing
          meet(through(o->source_point + (delta_ * o->inv_norm) * o->axis, -o->axis), cut, -1, 0, level_id(*o),
               level_class(*o));
      } else {
        const FT room = delta_ - o->sigma;
        if (is_twin(*o) || sg(room, delta_d_) != Sign::positive || touches(*o)) continue;  // a twin: one circle
        // The radical line of the two circles.
        const V m = FT(2) * (o->source_point - p);
        const FT c = rho2 - room * room + dot<K>(o->source_point, o->source_point) - dot<K>(p, p);
        meet({m, c, m.approx_norm() * (p.approx_norm() + diagonal_ + 1.0) + rho_d * rho_d}, cut, -1, 0, level_id(*o),
             level_class(*o));
      }
    }
    // Clockwise from ray 0 to ray 1 about p (the sector is narrower than π).
    auto before = [&](const ArcPoint& a, const ArcPoint& b) {
      if (a.same(b)) return false;
      const V ra = a.x - p, rb = b.x - p;
      return turn_sign<K>(ra, rb, n) == Sign::negative;
    };
    stage_ = "arc sort";
    std::sort(pts.begin(), pts.end(), before);
    pts.insert(pts.begin(), ArcPoint{on_ray(0), ray_cut(w, 0), 2 * w.ray_id[0] + 1});
    pts.push_back(ArcPoint{on_ray(1), ray_cut(w, 1), 2 * w.ray_id[1] + 1});

    std::optional<size_t> open;  // start of the current kept run
    auto flush = [&](size_t end) {
      UpperBoundPiece<K> piece;
      piece.face = f;
      piece.window = w.id;
      piece.a = pts[*open].x;
      piece.b = pts[end].x;
      piece.chord = true;
      set_ends(piece, pts[*open].cut, pts[end].cut);
      piece.key = placement(w, piece);
      out.push_back(std::move(piece));
      ++stats_.chords;
      open.reset();
    };
    stage_ = "arc classification";
    for (size_t k = 0; k + 1 < pts.size(); ++k) {
      if (pts[k].same(pts[k + 1])) continue;  // one point twice: no arc between
      const V mid = FT(1) / FT(2) * (pts[k].x + pts[k + 1].x);
      const V r = mid - p;
      const V rep = p + (rho / K::sqrt(dot<K>(r, r))) * r;
      bool keep = true;
      for (const Line2<K>& l : face_lines) keep = keep && side_of(l, rep) != Sign::negative;
      for (const Window<K>* o : others) keep = keep && !closer(*o, rep);
      if (keep && !open) open = k;
      if (!keep && open) flush(k);
    }
    if (open) flush(pts.size() - 1);
  }

  void set_ends(UpperBoundPiece<K>& p, const Cut<K>& a, const Cut<K>& b) {
    p.end_a = a.end;
    p.edge_a = a.end == PieceEnd::envelope ? -1 : a.edge;
    p.end_b = b.end;
    p.edge_b = b.end == PieceEnd::envelope ? -1 : b.edge;
    if (a.end == PieceEnd::envelope) ++stats_.envelope_switches;
  }

  // Where a piece of w goes among w's children (file comment).
  std::vector<std::int32_t> placement(const Window<K>& w, const UpperBoundPiece<K>& p) const {
    std::vector<std::int32_t> key = w.order;
    int position = -1;
    if (p.end_a == PieceEnd::face_edge && !(w.origin == WindowOrigin::through_edge && p.edge_a == w.halfedge)) {
      const int r = w.edge_rank[static_cast<size_t>(p.edge_a - 3 * w.face)];
      if (r >= 0) position = r + 1;
    }
    key.push_back(position);
    return key;
  }

  const Mesh<K>& mesh_;
  const WindowPropagation<K>& wp_;
  const Polyline<K>& S_;
  std::span<const LevelPoint> level_points_;  // the caller's: S's points on its strips' level lines
  int side_;
  FT delta_;
  double delta_d_;
  DegeneracyLog& log_;
  UpperBoundStats& stats_;
  std::vector<int> function_;  // per window: a representative of its function in its face
  std::vector<int> class_;     // per window: its function across faces (find_functions)
  std::vector<int> tangent_;   // the current window's neighbours
  std::vector<int> twins_;     // the current window's earlier twins here (twin())
  bool touches(const Window<K>& o) const {
    for (int n : tangent_)
      if (same_function(wp_.windows()[static_cast<size_t>(n)], o)) return true;
    return false;
  }
  double diagonal_ = 0;

 public:
  const char* stage_ = "";
  int other_ = -1;
};

// x of face f as a docs/format.md point: on edge h when the piece ended there, else where it lies
// in the face (pieces of U meet inside a face, but that can be at a vertex or on an edge: U
// along a grid row at δ commensurate with the spacing).
template <Kernel K>
SurfacePoint<K> surface_point(const Mesh<K>& mesh, int f, const Vec3<K>& x, int h) {
  using FT = typename K::FT;
  SurfacePoint<K> p;
  p.face = f;
  p.xyz = x;
  if (h >= 0) {
    const Vec3<K> u = mesh.edge_vector(h);
    const FT t = dot<K>(x - mesh.point(mesh.source(h)), u) / K::from_rational(mesh.length2(h));
    const Sign s0 = K::sign(t, 1.0), s1 = K::sign(t - FT(1), 1.0);
    if (s0 == Sign::zero || s1 == Sign::zero) {
      p.kind = PointKind::vertex;
      p.vertex = s0 == Sign::zero ? mesh.source(h) : mesh.target(h);
      p.xyz = mesh.point(p.vertex);
      return p;
    }
    p.kind = PointKind::edge;
    p.halfedge = h;
    p.t = t;
    return p;
  }
  return locate_in_face(mesh, f, x);
}

// Whether x lies on the line of boundary halfedge h (of x's face). Measured from the edge's
// farther end: from a nearby end the offset's direction is rounding, and the double kernel's
// relative test would see an angle.
template <Kernel K>
bool on_edge_line(const Mesh<K>& mesh, int h, const Vec3<K>& x) {
  const Vec3<K>& n = mesh.normal(Mesh<K>::face_of(h));
  const Vec3<K> e = mesh.edge_vector(h);
  const Vec3<K> r0 = x - mesh.point(mesh.source(h)), r1 = x - mesh.point(mesh.target(h));
  const Vec3<K>& r = r0.approx_norm() >= r1.approx_norm() ? r0 : r1;
  return turn_sign<K>(e, r, n) == Sign::zero;
}

}  // namespace

template <Kernel K>
UpperBound<K> trace_upper_bound(const Mesh<K>& mesh, const WindowPropagation<K>& windows, const Polyline<K>& source,
                                int side, const typename K::FT& delta, DegeneracyLog& log,
                                std::span<const LevelPoint> level_points) {
  using V = Vec3<K>;
  UpperBound<K> result;
  Tracer<K> tracer(mesh, windows, source, level_points, side, delta, log, result.stats);
  std::vector<UpperBoundPiece<K>> pieces = tracer.pieces();
  std::stable_sort(pieces.begin(), pieces.end(),
                   [](const UpperBoundPiece<K>& a, const UpperBoundPiece<K>& b) { return a.key < b.key; });
  result.stats.pieces = static_cast<long>(pieces.size());
  // R reaches the boundary everywhere also when U runs along the boundary (δ is exactly the
  // distance from S to a straight boundary): every piece lies on a boundary edge of its face.
  // An end the tracer put on a boundary edge is on it by construction (testing it would be a
  // deep exact zero); a coincidence the exact kernel cannot prove leaves U to the search.
  auto along_boundary = [&](const UpperBoundPiece<K>& piece) {
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * piece.face + i;
      if (mesh.twin(h) >= 0) continue;
      bool on = true;
      for (int end = 0; end < 2 && on; ++end) {
        if ((end == 0 ? piece.end_a : piece.end_b) == PieceEnd::mesh_boundary && (end == 0 ? piece.edge_a : piece.edge_b) == h)
          continue;
        try {
          on = on_edge_line(mesh, h, end == 0 ? piece.a : piece.b);
        } catch (const UndecidableSign&) {
          on = false;
        }
      }
      if (on) return true;
    }
    return false;
  };
  if (pieces.empty() || std::all_of(pieces.begin(), pieces.end(), along_boundary)) {
    result.status = UpperBoundStatus::reaches_boundary_everywhere;
    return result;
  }

  // Components: cut where the mesh boundary ends U, or (a bug) where pieces do not meet.
  // Only a check, on double output: under the exact kernel consecutive pieces meet exactly,
  // so the tolerance is the output rounding. Under the double kernel a vertex within about
  // 1e-8 rad of flat emits cones so thin that its kRelativeZero decisions place their ends
  // up to kRelativeZero / |2π − Θ| · δ apart (seen: 1e-7 on the 20K roof).
  const double gap_tolerance = (K::is_exact ? 1e-12 : 1e-6) * (tracer.diagonal() + 1.0);
  std::vector<UpperBoundPiece<K>> current;
  for (UpperBoundPiece<K>& p : pieces) {
    if (!current.empty()) {
      const auto e = current.back().b.to_double(), s = p.a.to_double();
      const double gap = std::sqrt((e[0] - s[0]) * (e[0] - s[0]) + (e[1] - s[1]) * (e[1] - s[1]) +
                                   (e[2] - s[2]) * (e[2] - s[2]));
      const bool boundary = current.back().end_b == PieceEnd::mesh_boundary || p.end_a == PieceEnd::mesh_boundary;
      if (boundary || gap > gap_tolerance) {
        if (!boundary) ++result.stats.gaps;
        result.components.push_back(std::move(current));
        current.clear();
      }
    }
    current.push_back(std::move(p));
  }
  result.components.push_back(std::move(current));

  // Boundary completion at the two ends of U.
  auto complete = [&](bool at_start) {
    auto& comp = at_start ? result.components.front() : result.components.back();
    const UpperBoundPiece<K>& end_piece = at_start ? comp.front() : comp.back();
    const PieceEnd end = at_start ? end_piece.end_a : end_piece.end_b;
    if (end != PieceEnd::window_ray) return;
    const V from = at_start ? end_piece.a : end_piece.b;
    // S's last perpendicular can run along the boundary: then U already ends on it.
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * end_piece.face + i;
      if (mesh.twin(h) >= 0) continue;
      if (on_edge_line(mesh, h, from)) {
        auto& piece = at_start ? comp.front() : comp.back();
        (at_start ? piece.end_a : piece.end_b) = PieceEnd::mesh_boundary;
        (at_start ? piece.edge_a : piece.edge_b) = h;
        return;
      }
    }
    // Or U can end at a boundary vertex of its face whose boundary edges lie in other faces
    // (S's perpendicular through that corner): a walk from there would start on the vertex.
    for (int v : mesh.face(end_piece.face)) {
      if (!mesh.is_boundary_vertex(v)) continue;
      const int h = mesh.vertex_halfedge(v);  // a boundary vertex's outgoing boundary halfedge
      const V r = from - mesh.point(v);
      const double scale = mesh.edge_vector(h).approx_norm();
      if (K::sign(dot<K>(r, r), scale * scale) != Sign::zero) continue;
      auto& piece = at_start ? comp.front() : comp.back();
      (at_start ? piece.end_a : piece.end_b) = PieceEnd::mesh_boundary;
      (at_start ? piece.edge_a : piece.edge_b) = h;
      return;
    }
    const V dir = at_start ? V(end_piece.a - end_piece.b) : V(end_piece.b - end_piece.a);
    const SurfacePoint<K> start = surface_point(mesh, end_piece.face, from, -1);
    const Polyline<K> walk = walk_to_boundary(mesh, start, end_piece.face, dir, log);
    std::vector<UpperBoundPiece<K>> extra;
    for (size_t i = 1; i < walk.points.size(); ++i) {
      const SurfacePoint<K>& a = walk.points[i - 1];
      const SurfacePoint<K>& b = walk.points[i];
      UpperBoundPiece<K> piece;
      piece.face = b.face;
      piece.a = a.xyz;
      piece.b = b.xyz;
      piece.completion = true;
      piece.end_a = PieceEnd::completion;
      piece.end_b = i + 1 == walk.points.size() ? PieceEnd::mesh_boundary : PieceEnd::completion;
      piece.edge_b = b.kind == PointKind::edge ? b.halfedge : -1;
      piece.point_a = a;
      piece.point_b = b;
      extra.push_back(std::move(piece));
      ++result.stats.completion_points;
    }
    if (at_start) {
      std::vector<UpperBoundPiece<K>> reversed;
      for (auto it = extra.rbegin(); it != extra.rend(); ++it) {
        UpperBoundPiece<K> q = *it;
        std::swap(q.a, q.b);
        std::swap(q.end_a, q.end_b);
        std::swap(q.edge_a, q.edge_b);
        std::swap(q.point_a, q.point_b);
        reversed.push_back(std::move(q));
      }
      comp.insert(comp.begin(), reversed.begin(), reversed.end());
    } else {
      comp.insert(comp.end(), extra.begin(), extra.end());
    }
  };
  complete(true);
  complete(false);

  // Points, and the convex corners between consecutive pieces.
  for (size_t c = 0; c < result.components.size(); ++c) {
    const auto& comp = result.components[c];
    std::vector<UpperBoundPoint<K>> pts;
    const auto& first = comp.front();
    auto level_windows = [&](const UpperBoundPiece<K>& p, int other) -> std::array<int, 2> {
      if (p.completion || windows.windows()[static_cast<size_t>(p.window)].kind != WindowKind::linear) return {-1, -1};
      return {p.window, other};
    };
    pts.push_back({first.completion ? first.point_a : surface_point(mesh, first.face, first.a, first.edge_a),
                   first.completion, level_windows(first, first.level_a)});
    for (size_t i = 0; i < comp.size(); ++i) {
      const auto& p = comp[i];
      // A completion piece's far end is a completion point, except where it meets U proper.
      const bool completion_point = p.completion && (i + 1 == comp.size() || comp[i + 1].completion);
      pts.push_back({p.completion ? p.point_b : surface_point(mesh, p.face, p.b, p.edge_b), completion_point,
                     level_windows(p, p.level_b)});
      if (i + 1 == comp.size()) continue;
      const auto& q = comp[i + 1];
      if (p.end_b != PieceEnd::envelope && q.end_a != PieceEnd::envelope) continue;
      if (p.face != q.face) continue;  // an envelope switch lies inside one face
      const V in = p.b - p.a, out = q.b - q.a;
      const V& n = mesh.normal(p.face);
      const Sign turn = turn_sign<K>(in, out, n);
      if (turn == Sign::zero) {
        log.record({DegeneracyKind::candidate_tangent, {}, {p.face},
                    "the upper bound is straight exactly where the envelope switches windows: no convex corner"});
      }
      if (turn != Sign::positive) continue;
      ConvexCorner<K> corner;
      corner.point = pts.back().point;
      corner.component = static_cast<int>(c);
      corner.index = static_cast<int>(pts.size()) - 1;
      corner.face = p.face;
      corner.incoming = in;
      corner.outgoing = out;
      const auto a = in.to_double(), b = out.to_double(), nd = n.to_double();
      const double cr[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
      const double nn = std::sqrt(nd[0] * nd[0] + nd[1] * nd[1] + nd[2] * nd[2]);
      const double sin_part = (cr[0] * nd[0] + cr[1] * nd[1] + cr[2] * nd[2]) / nn;
      corner.cone_angle = std::atan2(sin_part, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
      if (corner.point.kind == PointKind::edge) {
        log.record({DegeneracyKind::upper_bound_corner_on_edge, {}, {p.face}, "convex corner exactly on an edge"});
      } else if (corner.point.kind == PointKind::vertex) {
        log.record({DegeneracyKind::upper_bound_corner_on_vertex, {corner.point.vertex}, {p.face},
                    "convex corner exactly on a vertex"});
      }
      result.convex_corners.push_back(std::move(corner));
    }
    result.polylines.push_back(std::move(pts));
  }
  return result;
}

template <Kernel K>
double completion_reach(const Mesh<K>& mesh, const UpperBound<K>& U) {
  const std::vector<int>& loop = mesh.topology().boundary_loop;
  double farthest = -1;
  for (const auto& comp : U.polylines)
    for (const UpperBoundPoint<K>& p : comp)
      if (p.completion)
        farthest = std::max(farthest, std::sqrt(squared_distance_to_boundary(mesh, std::span<const int>(loop), p.point.xyz.to_double())));
  return farthest;
}

template double completion_reach<DoubleKernel>(const Mesh<DoubleKernel>&, const UpperBound<DoubleKernel>&);
template double completion_reach<ExactKernel>(const Mesh<ExactKernel>&, const UpperBound<ExactKernel>&);
template UpperBound<DoubleKernel> trace_upper_bound<DoubleKernel>(const Mesh<DoubleKernel>&,
                                                                  const WindowPropagation<DoubleKernel>&,
                                                                  const Polyline<DoubleKernel>&, int,
                                                                  const DoubleKernel::FT&, DegeneracyLog&,
                                                                  std::span<const LevelPoint>);
template UpperBound<ExactKernel> trace_upper_bound<ExactKernel>(const Mesh<ExactKernel>&,
                                                                const WindowPropagation<ExactKernel>&,
                                                                const Polyline<ExactKernel>&, int,
                                                                const ExactKernel::FT&, DegeneracyLog&,
                                                                std::span<const LevelPoint>);

}  // namespace straightstrip
