// Validity of a candidate neighbour (thesis 3.2, Fig. 3.4; thesis 3.5 for severing): one
// function per rule, each saying why and where it refuses, and the driver applying them in
// the search's order.
#include "candidates/validity.h"

#include "candidates/boundary_walk.h"
#include "candidates/crossings.h"
#include "candidates/severing.h"
#include "kernel/predicates.h"
#include "mesh/incidence.h"

#include <algorithm>
#include <utility>

namespace straightstrip::search {
namespace {

// Double kernel only: consecutive points of a candidate closer than this (relative to the
// mesh's diagonal) mean a curve grazing a vertex. It is a hundred times DoubleKernel::kRelativeZero,
// the resolution of the walk's side tests, and below the checker's "one location" η (1e-9 of
// the diagonal) times ten, so a curve the checker would call repeated is refused here first.
constexpr double kGrazingDistance = 1e-8;

}  // namespace

template <Kernel K>
Verdict grazes_vertex(const SearchContext<K>& ctx, const Polyline<K>& curve) {
  // A curve grazing a vertex closer than the double kernel's tolerance has edge points that
  // round to one location (the checker reports them as repeated points): such a curve is a
  // vertex passage the double kernel cannot decide, and is not taken. (The exact kernel puts
  // such a curve through the vertex or decides which side it passes.)
  if constexpr (!K::is_exact) {
    const double apart = kGrazingDistance * ctx.mesh.diagonal();
    for (size_t i = 0; i + 1 < curve.points.size(); ++i)
      if ((curve.points[i + 1].xyz - curve.points[i].xyz).approx_norm() <= apart)
        return RefusalAt{Refusal::grazing, static_cast<long>(i)};
  }
  return std::nullopt;
}

// The next chain (docs/algorithm.md §5) joins S and a severed piece at each end of the piece on
// S, and the windows of a chain need it to turn towards the side there (§3.1, joints): the
// turn from the chain's segment into the joint to the one out of it, by the exact sign the
// window propagation asks (windows.cpp), in the face of the segment out. The thesis' pieces,
// cut from curves touching U, turn so; a piece through a point inside R (§4.3) need not, and
// the next propagation would refuse the chain (an internal error).
template <Kernel K>
Verdict turns_towards_side(const SearchContext<K>& ctx, const Polyline<K>& curve, const std::array<long, 2>& on_source) {
  const bool along = ctx.side > 0;
  const size_t n = curve.points.size();
  if (n < 2) return std::nullopt;
  // In the chain's order (along S): the piece reversed on side −1, its ends swapped with it.
  auto piece = [&](size_t i) -> const SurfacePoint<K>& { return curve.points[along ? i : n - 1 - i]; };
  const long cut_in = along ? on_source[0] : on_source[1], cut_out = along ? on_source[1] : on_source[0];
  const Sign wanted = along ? Sign::positive : Sign::negative;
  auto turns = [&](const SurfacePoint<K>& a, const SurfacePoint<K>& b, const SurfacePoint<K>& c) {
    const auto faces = common_faces(ctx.mesh, b, c);
    if (faces.size() != 1) return true;  // along an edge: the propagation does not ask either
    return turn_sign<K>(b.xyz - a.xyz, c.xyz - b.xyz, ctx.mesh.normal(faces.front())) == wanted;
  };
  if (cut_in >= 0 && !turns(ctx.S.points[static_cast<size_t>(cut_in)], piece(0), piece(1)))
    return RefusalAt{Refusal::turns_away, along ? 0 : static_cast<long>(n) - 1};
  if (cut_out >= 0 && static_cast<size_t>(cut_out) + 1 < ctx.S.points.size() &&
      !turns(piece(n - 2), piece(n - 1), ctx.S.points[static_cast<size_t>(cut_out) + 1]))
    return RefusalAt{Refusal::turns_away, along ? static_cast<long>(n) - 1 : 0};
  return std::nullopt;
}

// A severed piece with both ends on S, walked along U, meets S first at or before where it
// leaves it, in S's own order (side +1: the piece runs with S; side −1: against it): the next
// chain is S up to the first end, the piece, and S on from the last end (docs/algorithm.md §5),
// which otherwise runs back over S. In a pocket, where a chain folds back on itself, a piece
// cut at both arms of the hairpin can meet them the other way round. On one segment of S the
// two ends are ordered by their distance from the segment's first point (an exact sign of
// squared lengths); one point for both ends is a loop and no strip.
template <Kernel K>
Verdict follows_source_order(const SearchContext<K>& ctx, const Polyline<K>& curve,
                             const std::array<long, 2>& on_source) {
  if (on_source[0] < 0 || on_source[1] < 0) return std::nullopt;
  const bool along = ctx.side > 0;
  const long first = along ? on_source[0] : on_source[1], last = along ? on_source[1] : on_source[0];
  if (first < last) return std::nullopt;
  if (first == last) {
    const Vec3<K>& origin = ctx.S.points[static_cast<size_t>(first)].xyz;
    const Vec3<K> a = (along ? curve.points.front() : curve.points.back()).xyz - origin;
    const Vec3<K> b = (along ? curve.points.back() : curve.points.front()).xyz - origin;
    const double scale = a.approx_norm() * a.approx_norm() + b.approx_norm() * b.approx_norm();
    if (K::sign(dot<K>(a, a) - dot<K>(b, b), scale) == Sign::negative) return std::nullopt;
  }
  return RefusalAt{Refusal::against_source_order, -1};
}

// Each end on the boundary lies on the arc between S's ends that holds U's ends, between S's
// end and U's end on its side (U's end included): the boundary between an end of U and a
// neighbour's end past it lies beyond U, farther than δ from S, so it must not fall inside
// the strip (a curve from U's end to a nearby boundary point would cut a corner off instead
// of bounding a strip). An unsevered
// neighbour's ends also come in U's order; a severed one's end on S (`on_source`) is not
// placed. Positions are in double under both kernels (docs/exactness.md): kLoopRounding
// decides where an end and U's end are one point.
template <Kernel K>
Verdict spans_side(const SearchContext<K>& ctx, const Polyline<K>& curve, const std::array<long, 2>& on_source) {
  if (auto r = follows_source_order(ctx, curve, on_source)) return r;
  const Region<K>& R = ctx.region;
  if (!R.s0 || !R.s1) return std::nullopt;  // not decidable here: the checker decides
  // U's ends off the boundary: U closes on itself (round a pocket that a severed chain nearly
  // encloses), so only a piece with both ends on S can bound the next strip.
  if (!R.frame) {
    if (on_source[0] >= 0 && on_source[1] >= 0) return std::nullopt;
    return RefusalAt{Refusal::bound_closed};
  }
  const SpanFrame& F = *R.frame;
  const long last = static_cast<long>(curve.points.size()) - 1;
  std::array<double, 2> at{0, 0};
  for (int e = 0; e < 2; ++e) {
    if (on_source[static_cast<size_t>(e)] >= 0) continue;
    const auto n = loop_position(ctx.mesh, R, e == 0 ? curve.points.front() : curve.points.back());
    if (!n) return RefusalAt{Refusal::end_off_boundary, e == 0 ? 0 : last};
    at[static_cast<size_t>(e)] = forward_along_loop(R.loop_length, F.from, *n);
    if (at[static_cast<size_t>(e)] > F.span) return RefusalAt{Refusal::beyond_source_ends, e == 0 ? 0 : last};
  }
  if (on_source[0] < 0 && on_source[1] < 0 && (at[0] < at[1]) != F.u_order)
    return RefusalAt{Refusal::against_bound_order};
  for (int e = 0; e < 2; ++e) {
    if (on_source[static_cast<size_t>(e)] >= 0) continue;
    const double u = e == 0 ? F.u0 : F.u1;
    const bool towards_from = (e == 0) == F.u_order;  // S's end on this side is towards `from`
    if (towards_from ? at[static_cast<size_t>(e)] > u + kLoopRounding : at[static_cast<size_t>(e)] < u - kLoopRounding)
      return RefusalAt{Refusal::past_bound_end, e == 0 ? 0 : last};
  }
  return std::nullopt;
}

template <Kernel K>
Verdict lies_in_region(const SearchContext<K>& ctx, const Candidate<K>& c, size_t touch, size_t shared) {
  const size_t last = c.curve.points.size() - 1;
  for (size_t i = 0; i < c.curve.points.size(); ++i) {
    if (i == touch || i == shared || (i == 0 && c.on_source[0] >= 0) || (i == last && c.on_source[1] >= 0)) continue;
    // How near the miss came, for the failure message, is read at the point found outside R
    // only (measuring every point of every such candidate would be exact window tests for a
    // diagnostic).
    double beyond = 0;
    if (!in_region(ctx.mesh, ctx.region, c.curve.points[i], &beyond))
      return RefusalAt{Refusal::outside_region, static_cast<long>(i), -1, beyond};
  }
  return std::nullopt;
}

template <Kernel K>
Verdict crosses_source(const SearchContext<K>& ctx, const Polyline<K>& curve,
                       const std::vector<std::array<long, 2>>& on_s) {
  if (const auto x = first_crossing(ctx.mesh, curve, ctx.S, ctx.s_by_face, false, on_s))
    return RefusalAt{Refusal::crosses_source, x->segment, x->face};
  return std::nullopt;
}

template <Kernel K>
Verdict crosses_itself(const SearchContext<K>& ctx, const Polyline<K>& curve) {
  if (const auto x = first_crossing(ctx.mesh, curve, curve, segments_by_face(ctx.mesh, curve), true, {}))
    return RefusalAt{Refusal::crosses_itself, x->segment, x->face};
  return std::nullopt;
}

template <Kernel K>
Verdict crosses_bound(const SearchContext<K>& ctx, const Polyline<K>& curve, size_t touch, int skip_component,
                      int skip_index, const SharedEnd& end) {
  for (size_t k = 0; k < ctx.components.size(); ++k) {
    std::vector<std::array<long, 2>> shared;
    if (static_cast<int>(k) == skip_component) shared.push_back({static_cast<long>(touch), skip_index});
    if (static_cast<int>(k) == end.component) shared.push_back({static_cast<long>(end.index), end.u_index});
    if (const auto x = first_crossing(ctx.mesh, curve, ctx.components[k], ctx.components_by_face[k], false, shared))
      return RefusalAt{Refusal::crosses_bound, x->segment, x->face};
  }
  return std::nullopt;
}

template <Kernel K>
Verdict area_escapes(const SearchContext<K>& ctx, double area) {
  if (!(area <= ctx.region_area_bound)) return RefusalAt{Refusal::area_escaped};
  return std::nullopt;
}

// Why a joint needs its own rule (thesis 3.5; docs/algorithm.md §11.11): a severed S turns
// towards the side at every joint, so the points within δ of S there are the union of two
// bands and the disc of radius δ about the joint P, and the two bands' outer lines meet
// δ / cos(α/2) from P. A candidate inside R may run through that corner and so pass farther
// than δ from P, although every point of it is within δ of S. The strip's width bound holds
// both ways, so P must be within δ of c. c's windows towards S (its right: c runs along U
// with R on its right) give d(P, c) exactly; the propagation stops at δ, and a joint no window
// reaches is farther.
// How far S lies within δ of the boundary along S itself: S ends on the boundary, so the
// arclength from a point to an end bounds its distance from the boundary, which the width
// bound admits in place of the neighbour (docs/algorithm.md §11.11). From each end: the point
// of S at arclength δ from it (constructed, as the lowered apex is) and the index of S's first
// point beyond it; the points nearer the end are within δ of the boundary.
template <Kernel K>
struct EndReach {
  size_t beyond;  // S.points.size() (from the start) or 0 (from the end) where S is shorter
  std::optional<SurfacePoint<K>> at;
};

template <Kernel K>
EndReach<K> source_end_reach(const SearchContext<K>& ctx, bool from_start) {
  const auto& p = ctx.S.points;
  const double scale = K::to_double(ctx.delta);
  const long step = from_start ? 1 : -1;
  typename K::FT length(0);
  for (long i = from_start ? 0 : static_cast<long>(p.size()) - 1; i + step >= 0 && i + step < static_cast<long>(p.size());
       i += step) {
    const SurfacePoint<K>& a = p[static_cast<size_t>(i)];
    const SurfacePoint<K>& b = p[static_cast<size_t>(i + step)];
    const Vec3<K> e = b.xyz - a.xyz;
    const typename K::FT e_length = K::sqrt(dot<K>(e, e));
    if (K::sign(length + e_length - ctx.delta, scale) == Sign::positive) {
      const FaceList faces = common_faces(ctx.mesh, a, b);
      if (faces.empty()) return {static_cast<size_t>(i + step), std::nullopt};
      return {static_cast<size_t>(i + step),
              locate_in_face(ctx.mesh, faces.front(), a.xyz + ((ctx.delta - length) / e_length) * e)};
    }
    length = length + e_length;
  }
  return {from_start ? p.size() : size_t(0), std::nullopt};
}

// The points of S behind which U has a convex corner (docs/algorithm.md §11.11–11.12): its
// joints, where a severed S turns towards the side, and the spherical vertices it passes
// through, where it turns by half the angle deficit towards both sides. In order along S.
template <Kernel K>
std::vector<size_t> corners_of_source(const SearchContext<K>& ctx) {
  const std::vector<size_t>& joints = ctx.W.joints();
  std::vector<size_t> corners;
  for (size_t j = 1; j + 1 < ctx.S.points.size(); ++j) {
    const SurfacePoint<K>& p = ctx.S.points[j];
    if (std::find(joints.begin(), joints.end(), j) != joints.end() ||
        (p.kind == PointKind::vertex && ctx.mesh.kind(p.vertex) == VertexKind::spherical))
      corners.push_back(j);
  }
  return corners;
}

// The spherical vertices S's windows reach on the side, off S, nearer S than δ (docs/algorithm.md
// §11.12): behind each the shortest paths from N to S part round it, and d(·, N) along S
// peaks where they meet again, no farther than d(v, N) + d(v, S) by the triangle inequality.
// Those reached from S's segments between its points `from` and `to`.
template <Kernel K>
std::vector<const PseudoSource<K>*> spherical_beside_source(const SearchContext<K>& ctx, size_t from, size_t to) {
  std::vector<const PseudoSource<K>*> beside;
  const double scale = K::to_double(ctx.delta);
  for (const PseudoSource<K>& p : ctx.W.pseudo_sources()) {
    if (p.window < 0 || p.kind != VertexKind::spherical) continue;
    const int segment = ctx.W.windows()[static_cast<size_t>(p.window)].segment;
    if (segment < 0 || static_cast<size_t>(segment) < from || static_cast<size_t>(segment) + 1 > to) continue;
    if (K::sign(p.sigma - ctx.delta, scale) == Sign::negative) beside.push_back(&p);
  }
  return beside;
}

// d(x, N) for a point x of S or a vertex beside it, by N's windows towards S. A vertex N's
// windows reach is one of their pseudo-sources, at its distance σ: the windows' own distance
// functions meet there only on their boundary rays, which the exact kernel does not count.
template <Kernel K>
std::optional<typename K::FT> distance_from(const WindowPropagation<K>& towards_s, const SurfacePoint<K>& x) {
  if (x.kind != PointKind::vertex) return towards_s.distance(x);
  std::optional<typename K::FT> best;
  for (const PseudoSource<K>& p : towards_s.pseudo_sources())
    if (p.vertex == x.vertex && (!best || K::sign(p.sigma - *best, 1.0) == Sign::negative)) best = p.sigma;
  return best ? best : towards_s.distance(x);
}

template <Kernel K>
SurfacePoint<K> vertex_point(const Mesh<K>& mesh, int v) {
  SurfacePoint<K> p;
  p.kind = PointKind::vertex;
  p.vertex = v;
  p.face = Mesh<K>::face_of(mesh.vertex_halfedge(v));
  p.xyz = mesh.point(v);
  return p;
}

// The points of S strictly inside the part a severed c cuts off (S's points from + 1 … to − 1)
// that lie farther than δ along S from both of c's ends on S: a point nearer an end is within
// δ of c by the path along S to it (docs/algorithm.md §5.1). Arclengths are summed exactly.
template <Kernel K>
std::vector<size_t> beyond_cut_ends(const SearchContext<K>& ctx, const Candidate<K>& c, size_t from, size_t to) {
  using FT = typename K::FT;
  const auto& p = ctx.S.points;
  const double scale = K::to_double(ctx.delta);
  auto length = [](const Vec3<K>& a, const Vec3<K>& b) { return K::sqrt(dot<K>(b - a, b - a)); };
  // Arclength from the piece's end on S nearer S's start (S's own start when that end is on the
  // boundary: a point there is held unless within δ of the other end).
  const bool along = ctx.side > 0;
  const bool first_on_s = (along ? c.on_source[0] : c.on_source[1]) >= 0;
  const bool last_on_s = (along ? c.on_source[1] : c.on_source[0]) >= 0;
  const Vec3<K>& first = (along ? c.curve.points.front() : c.curve.points.back()).xyz;
  const Vec3<K>& last = (along ? c.curve.points.back() : c.curve.points.front()).xyz;
  std::vector<FT> from_first(to + 1, FT(0)), to_last(to + 1, FT(0));
  for (size_t j = from + 1; j < to; ++j)
    from_first[j] = j == from + 1 ? length(first, p[j].xyz) : from_first[j - 1] + length(p[j - 1].xyz, p[j].xyz);
  for (size_t j = to - 1; j > from; --j)
    to_last[j] = j == to - 1 ? length(p[j].xyz, last) : to_last[j + 1] + length(p[j].xyz, p[j + 1].xyz);
  std::vector<size_t> out;
  for (size_t j = from + 1; j < to; ++j) {
    if (first_on_s && shown_at_most<K>(from_first[j], ctx.delta, scale)) continue;
    if (last_on_s && shown_at_most<K>(to_last[j], ctx.delta, scale)) continue;
    out.push_back(j);
  }
  return out;
}

// Whether some window of c towards S holds x within δ (for a mesh vertex: a pseudo-source at
// it): each window's distance at a point it covers is the length of a path from c, so one at
// most δ shows d(x, c) ≤ δ without comparing windows (whose exact ties, where two windows
// meet at x, the exact kernel can leave undecided). A window whose cover or distance the
// exact kernel cannot decide shows nothing.
template <Kernel K>
bool held_within(const Mesh<K>& mesh, const WindowPropagation<K>& towards_s, const SurfacePoint<K>& x,
                 const typename K::FT& delta) {
  const double scale = K::to_double(delta);
  auto within = [&](const typename K::FT& d) { return shown_at_most<K>(d, delta, scale); };
  if (x.kind == PointKind::vertex)
    for (const PseudoSource<K>& p : towards_s.pseudo_sources())
      if (p.vertex == x.vertex && within(p.sigma)) return true;
  for (const int f : incident_faces(mesh, x))
    for (const int id : towards_s.windows_in_face(f)) {
      const Window<K>& w = towards_s.windows()[static_cast<size_t>(id)];
      try {
        if (towards_s.covers(w, x.xyz) && within(towards_s.window_distance(w, x.xyz))) return true;
      } catch (const UndecidableSign&) {
      }
    }
  return false;
}

template <Kernel K>
Verdict misses_joint(const SearchContext<K>& ctx, const Candidate<K>& c, bool whole_part) {
  const std::vector<size_t> corners = corners_of_source(ctx);
  // A severed piece faces the part of S it cuts off; the rest of S stays in the next chain.
  const bool severed = c.on_source[0] >= 0 || c.on_source[1] >= 0;
  std::array<size_t, 2> range{0, ctx.S.points.size() - 1};
  if (severed) range = cut_off_range(ctx.S, c, ctx.side);
  const auto [from, to] = range;
  const std::vector<const PseudoSource<K>*> beside = spherical_beside_source(ctx, from, to);
  std::vector<size_t> facing;
  for (const size_t j : corners)
    if (j > from && j < to) facing.push_back(j);
  // With the whole part: between corners it is a geodesic, which can run farther than δ from a
  // piece crossing it (docs/algorithm.md §5.1).
  std::vector<size_t> between;
  if (severed && whole_part && ctx.options.hold_cut_off_part_strictly) {
    facing.clear();
    for (size_t j = from + 1; j < to; ++j) facing.push_back(j);
  } else if (severed && whole_part) {
    for (const size_t j : beyond_cut_ends(ctx, c, from, to))
      if (!std::binary_search(facing.begin(), facing.end(), j)) between.push_back(j);
  }
  if (facing.empty() && beside.empty() && between.empty()) return std::nullopt;
  DegeneracyLog quiet;  // the candidate's own windows decide nothing the output records
  WindowStats ws;
  const WindowPropagation<K> towards_s(ctx.mesh, c.curve, -1, ctx.delta, quiet, ws);
  const double scale = K::to_double(ctx.delta);
  auto misses = [&](const SurfacePoint<K>& x, long j) -> Verdict {
    const auto d = distance_from(towards_s, x);
    if (d && K::sign(*d - ctx.delta, scale) != Sign::positive) return std::nullopt;
    return RefusalAt{Refusal::missed_joint, j, -1, d ? K::to_double(*d - ctx.delta) / scale : -1.0};
  };
  const EndReach<K> reach[2] = {source_end_reach(ctx, true), source_end_reach(ctx, false)};
  for (const size_t j : facing) {
    Verdict r = misses(ctx.S.points[j], static_cast<long>(j));
    if (!r) continue;
    // A corner within δ of the boundary along S is admitted by the boundary. S beyond that
    // reach is not, and the corner's excess runs on along S: the point at the reach and S's
    // first point past it are held to δ in its place (between them d(·, N) is the minimum of
    // a few windows' distances, convex each).
    for (const int end : {0, 1}) {
      const EndReach<K>& e = reach[end];
      if (end == 0 ? j >= e.beyond : j <= e.beyond) continue;
      const bool beyond_faces = end == 0 ? e.beyond < to : e.beyond > from;
      r = e.at ? misses(*e.at, static_cast<long>(j)) : Verdict{};
      if (!r && beyond_faces) r = misses(ctx.S.points[e.beyond], static_cast<long>(e.beyond));
      break;
    }
    if (r) return r;
  }
  // A point between corners that c does not hold is admitted by the boundary: along S within
  // δ of an end, or by a walk into the side no longer than δ (the boundary closes the strip).
  for (const size_t j : between) {
    if (j < reach[0].beyond || j > reach[1].beyond || held_within(ctx.mesh, towards_s, ctx.S.points[j], ctx.delta))
      continue;
    if (!walk_reaches_boundary(ctx.mesh, ctx.S, ctx.s_by_face, ctx.W, j, ctx.delta))
      return RefusalAt{Refusal::missed_joint, static_cast<long>(j), -1, -1.0};
  }
  // A vertex c's windows towards S do not reach lies beyond c, or farther than δ from it.
  for (const PseudoSource<K>* p : beside) {
    const auto d = distance_from(towards_s, vertex_point(ctx.mesh, p->vertex));
    if (!d) continue;
    const typename K::FT miss = *d + p->sigma - ctx.delta;
    if (K::sign(miss, scale) != Sign::positive) continue;
    return RefusalAt{Refusal::missed_joint, -1, -1, K::to_double(miss) / scale};
  }
  return std::nullopt;
}

template <Kernel K>
Verdict sever_at_source(SearchContext<K>& ctx, Candidate<K>& c, size_t& touch, SharedEnd& end,
                        std::vector<std::array<long, 2>>& on_s) {
  if (touch >= c.curve.points.size()) return RefusalAt{Refusal::no_touching_point};
  const auto ahead = first_source_crossing(ctx.mesh, c.curve, touch, +1, ctx.S, ctx.s_by_face, ctx.s_passages, ctx.side);
  const auto behind = first_source_crossing(ctx.mesh, c.curve, touch, -1, ctx.S, ctx.s_by_face, ctx.s_passages, ctx.side);
  // Not severed: the search without severing saw it.
  if (!ahead && !behind) return RefusalAt{Refusal::not_severed};
  ++ctx.stats.cut_at_source;
  const size_t lo = behind ? behind->segment + 1 : 0;
  const size_t hi = ahead ? ahead->segment : c.curve.points.size() - 1;  // kept: lo..hi
  Polyline<K> kept;
  if (behind) kept.points.push_back(behind->point);
  for (size_t i = lo; i <= hi; ++i) kept.points.push_back(c.curve.points[i]);
  if (ahead) kept.points.push_back(ahead->point);
  const size_t shift = behind ? 1 : 0;
  touch = touch - lo + shift;
  on_s.clear();
  if (end.index != kNoPoint) {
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
  return std::nullopt;
}

template <Kernel K>
Verdict validate(SearchContext<K>& ctx, Candidate<K>& c, size_t& touch, int skip_component, int skip_index,
                 SharedEnd& end) {
  if (auto r = grazes_vertex(ctx, c.curve)) return r;
  std::vector<std::array<long, 2>> on_s;  // (index in the candidate, a point of S's segment there)
  if (end.s_index >= 0) on_s.push_back({static_cast<long>(end.index), end.s_index});
  if (ctx.options.sever)
    if (auto r = sever_at_source(ctx, c, touch, end, on_s)) return r;
  if (auto r = spans_side(ctx, c.curve, c.on_source)) return r;
  if (auto r = turns_towards_side(ctx, c.curve, c.on_source)) return r;
  if (auto r = lies_in_region(ctx, c, touch, end.index)) return r;
  if (auto r = crosses_source(ctx, c.curve, on_s)) return r;
  if (auto r = crosses_itself(ctx, c.curve)) return r;
  return crosses_bound(ctx, c.curve, touch, skip_component, skip_index, end);
}

void tally(CandidateStats& stats, const RefusalAt& r) {
  switch (r.why) {
    case Refusal::grazing:
    case Refusal::not_traceable: ++stats.rejected_walk; break;
    case Refusal::no_touching_point:
    case Refusal::not_severed: break;  // severing's search sees only the curves that cross S
    case Refusal::bound_closed:
    case Refusal::end_off_boundary:
    case Refusal::beyond_source_ends:
    case Refusal::against_bound_order:
    case Refusal::past_bound_end:
    case Refusal::against_source_order:
    case Refusal::turns_away: ++stats.not_spanning; break;
    case Refusal::outside_region:
      ++stats.outside_region;
      if (stats.least_excess < 0 || r.excess < stats.least_excess) stats.least_excess = r.excess;
      break;
    case Refusal::crosses_source: ++stats.crossing_source; break;
    case Refusal::crosses_itself: ++stats.crossing_self; break;
    case Refusal::crosses_bound: ++stats.crossing_bound; break;
    case Refusal::area_escaped: ++stats.area_escaped; break;
    case Refusal::missed_joint: ++stats.missed_joint; break;
  }
}

#define STRAIGHTSTRIP_INSTANTIATE_VALIDITY(K)                                                                        \
  template Verdict grazes_vertex<K>(const SearchContext<K>&, const Polyline<K>&);                                    \
  template Verdict follows_source_order<K>(const SearchContext<K>&, const Polyline<K>&, const std::array<long, 2>&); \
  template Verdict spans_side<K>(const SearchContext<K>&, const Polyline<K>&, const std::array<long, 2>&);           \
  template Verdict turns_towards_side<K>(const SearchContext<K>&, const Polyline<K>&, const std::array<long, 2>&);   \
  template Verdict lies_in_region<K>(const SearchContext<K>&, const Candidate<K>&, size_t, size_t);                  \
  template Verdict crosses_source<K>(const SearchContext<K>&, const Polyline<K>&,                                    \
                                     const std::vector<std::array<long, 2>>&);                                       \
  template Verdict crosses_itself<K>(const SearchContext<K>&, const Polyline<K>&);                                   \
  template Verdict crosses_bound<K>(const SearchContext<K>&, const Polyline<K>&, size_t, int, int, const SharedEnd&); \
  template Verdict area_escapes<K>(const SearchContext<K>&, double);                                                 \
  template Verdict misses_joint<K>(const SearchContext<K>&, const Candidate<K>&, bool);                                 \
  template Verdict sever_at_source<K>(SearchContext<K>&, Candidate<K>&, size_t&, SharedEnd&,                         \
                                      std::vector<std::array<long, 2>>&);                                            \
  template Verdict validate<K>(SearchContext<K>&, Candidate<K>&, size_t&, int, int, SharedEnd&);
STRAIGHTSTRIP_INSTANTIATE_VALIDITY(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_VALIDITY(ExactKernel)
#undef STRAIGHTSTRIP_INSTANTIATE_VALIDITY

}  // namespace straightstrip::search
