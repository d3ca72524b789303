// One candidate search's state and the path of every candidate through it (thesis 3.2–3.3):
// traced both ways from a point, validated (validity.h), measured (area.h) and kept when it
// encloses the most area so far.
#include "candidates/search.h"

#include "candidates/crossings.h"
#include "candidates/lowered_apex.h"
#include "candidates/validity.h"
#include "mesh/incidence.h"
#include "walk/walk.h"

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <utility>

namespace straightstrip::search {
namespace {

// R's area on one side (δ·length(S) plus two end caps of πδ²/2 on a developable surface) is
// exceeded by this factor only by a face-by-face sum that escaped the region between the
// curves (see SearchContext::region_area_bound); 1 + O(κδ) on curved meshes stays below it.
constexpr double kAreaBoundFactor = 2;

// Two curves through the same vertices, edges and faces in the same order, tying in area,
// are one curve found twice (a bitangent reached from either of its apexes), not a tie.
template <Kernel K>
bool same_elements(const Mesh<K>& mesh, const Polyline<K>& a, const Polyline<K>& b) {
  auto same_element = [&mesh](const SurfacePoint<K>& p, const SurfacePoint<K>& q) {
    if (p.kind != q.kind) return false;
    switch (p.kind) {
      case PointKind::vertex: return p.vertex == q.vertex;
      case PointKind::edge: return mesh.edge_key(p.halfedge) == mesh.edge_key(q.halfedge);
      default: return p.face == q.face;
    }
  };
  if (a.points.size() != b.points.size()) return false;
  for (size_t i = 0; i < a.points.size(); ++i)
    if (!same_element(a.points[i], b.points[i])) return false;
  return true;
}

// Whether a candidate of this area would replace the best (by more than kAreaTie).
template <Kernel K>
bool beats_best(const SearchContext<K>& ctx, double area) {
  return !ctx.best || area > ctx.best->area * (1 + kAreaTie);
}

// Keeps c when it beats the best by more than kAreaTie; counts a tie otherwise.
template <Kernel K>
void keep_if_best(SearchContext<K>& ctx, Candidate<K>&& c) {
  auto& best = ctx.best;
  if (beats_best(ctx, c.area)) {
    best = std::move(c);
    ctx.tie = {};
  } else if (c.area >= best->area * (1 - kAreaTie) && !same_elements(ctx.mesh, c.curve, best->curve)) {
    if (ctx.tie.count++ == 0) ctx.tie.first_origin = c.origin;
  }
}

// Puts the pass-through target into the curve: on the segment in its face whose ends lie on
// either side of it along the segment (the curve's line holds it by construction). Returns
// its index, or nullopt when no one segment does (it is then left out).
template <Kernel K>
std::optional<size_t> pass_through(const Mesh<K>& mesh, Polyline<K>& curve, const EndTarget<K>& T) {
  std::optional<size_t> at;
  for (size_t i = 0; i + 1 < curve.points.size(); ++i) {
    const auto faces = common_faces(mesh, curve.points[i], curve.points[i + 1]);
    if (std::find(faces.begin(), faces.end(), T.point.face) == faces.end()) continue;
    const Vec3<K> a = T.point.xyz - curve.points[i].xyz, b = curve.points[i + 1].xyz - T.point.xyz;
    if (K::sign(dot<K>(a, b), a.approx_norm() * b.approx_norm()) != Sign::positive) continue;
    if (at) return std::nullopt;
    at = i + 1;
  }
  if (at) curve.points.insert(curve.points.begin() + static_cast<long>(*at), T.point);
  return at;
}

// The two walks from `at` joined into one candidate (behind reversed, then ahead), its
// target put in or snapped to, and offered.
template <Kernel K>
double join_and_offer(SearchContext<K>& ctx, Polyline<K> ahead, Polyline<K> behind, const std::string& origin,
                      int skip_component, int skip_index, const EndTarget<K>* target, bool target_ahead) {
  Candidate<K> c;
  c.origin = origin;
  SharedEnd end;
  const bool snapped = target && !target->through && snap_to(target_ahead ? ahead : behind, *target);
  for (auto it = behind.points.rbegin(); it != behind.points.rend(); ++it) c.curve.points.push_back(*it);
  for (size_t i = 1; i < ahead.points.size(); ++i) c.curve.points.push_back(ahead.points[i]);
  if (snapped) end = {target_ahead ? c.curve.points.size() - 1 : 0, target->component, target->u_index, target->s_index};
  size_t touch = behind.points.size() - 1;  // index of `at` in the candidate
  if (target && target->through) share_through(ctx.mesh, c.curve, *target, touch, end);
  return offer(ctx, std::move(c), touch, skip_component, skip_index, end);
}

template <Kernel K>
double consider_lowered(SearchContext<K>& ctx, const SurfacePoint<K>& at, int face, const Vec3<K>& d,
                        const std::string& origin, int variant);

// Whether a walk meets an interior vertex that is not flat past its start: the only place
// where the vertex rule (WalkOptions::at_vertices) is read. A walk that meets none takes the
// same steps, with the same numbers and the same records, under every rule (walk.cpp,
// half_walk): the decision is one of structure, not of a tolerance, under both kernels.
template <Kernel K>
bool meets_bending_vertex(const Mesh<K>& mesh, const Polyline<K>& walk) {
  for (size_t i = 1; i < walk.points.size(); ++i) {
    const SurfacePoint<K>& p = walk.points[i];
    if (p.kind == PointKind::vertex && !mesh.is_boundary_vertex(p.vertex) && mesh.kind(p.vertex) != VertexKind::flat)
      return true;
  }
  return false;
}

// `twin_same` (variant 0 only, or null): set when the trace bending towards S would be this
// very curve, offered under the same state with the same outcome: both walks meet no bending
// vertex, nothing threw, and no joint was missed (a miss is traced again through a lowered
// apex, whose walk may meet one).
template <Kernel K>
double consider_once(SearchContext<K>& ctx, const SurfacePoint<K>& at, int face, const Vec3<K>& d,
                     const std::string& origin0, int skip_component, int skip_index, int ways, int variant,
                     const EndTarget<K>* target, bool target_ahead, bool* twin_same = nullptr) {
  ++ctx.stats.traced;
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
    if (ways >= 0) ahead = walk_to_boundary(ctx.mesh, at, face, d, ctx.log, ahead_rule);
    if (ways <= 0) behind = walk_to_boundary(ctx.mesh, at, face, Vec3<K>(-d), ctx.log, behind_rule);
  } catch (const WalkError&) {  // crosses itself, or leaves the mesh at once from U's end
    tally(ctx.stats, RefusalAt{Refusal::not_traceable});
    return kRefusedArea;
  } catch (const UndecidableSign&) {
    tally(ctx.stats, RefusalAt{Refusal::not_traceable});
    return kRefusedArea;
  }
  const bool no_bend = !meets_bending_vertex(ctx.mesh, ahead) && !meets_bending_vertex(ctx.mesh, behind);
  try {
    const double area = join_and_offer(ctx, std::move(ahead), std::move(behind), origin, skip_component, skip_index,
                                       target, target_ahead);
    if (twin_same) *twin_same = no_bend && !ctx.missed_joint_by;
    if (area == kRefusedArea && ways == 0 && ctx.missed_joint_by && ctx.lowerings < kLoweringSteps)
      return consider_lowered(ctx, at, face, d, origin0, variant);
    return area;
  } catch (const UndecidableSign&) {
    // An exact tie the kernel cannot afford to prove: the candidate is not taken.
    ctx.log.record({DegeneracyKind::candidate_tangent, {}, {face},
                    "a candidate touches S or U exactly where the exact kernel cannot prove it: not taken"});
    tally(ctx.stats, RefusalAt{Refusal::not_traceable});
  }
  return kRefusedArea;
}

// A candidate through `at` that passed a joint of S farther than δ, traced again through the
// apex lowered towards S by that miss (docs/algorithm.md §11.11). It touches U nowhere, its
// target (a bitangent's) is left behind, and its area is summed, not carried: the carry
// holds the curves through the apex itself.
template <Kernel K>
double consider_lowered(SearchContext<K>& ctx, const SurfacePoint<K>& at, int face, const Vec3<K>& d,
                        const std::string& origin, int variant) {
  const double by = *ctx.missed_joint_by;
  const auto lowered = lowered_apex(ctx.mesh, at, face, d, K::from_double(by * kLoweringOvershoot), ctx.log);
  if (!lowered) return kRefusedArea;
  ++ctx.stats.lowered;
  ++ctx.lowerings;
  char by_text[32];
  std::snprintf(by_text, sizeof by_text, "%.3g", by);
  AreaCarry<K>* const carry = ctx.area_carry;
  ctx.area_carry = nullptr;
  const double area = consider_once(ctx, lowered->point, lowered->face, lowered->direction,
                                    origin + ", lowered by " + by_text, -1, -1, 0, variant,
                                    static_cast<const EndTarget<K>*>(nullptr), true);
  ctx.area_carry = carry;
  --ctx.lowerings;
  return area;
}

}  // namespace

template <Kernel K>
SearchContext<K>::SearchContext(const Mesh<K>& mesh_, const Polyline<K>& S_, const WindowPropagation<K>& W_,
                                const typename K::FT& delta_, const UpperBound<K>& U_, int side_,
                                const CandidateOptions& options_, DegeneracyLog& log_, CandidateStats& stats_)
    : mesh(mesh_), S(S_), W(W_), delta(delta_), U(U_), side(side_), options(options_), log(log_), stats(stats_),
      region(frame_region(mesh_, S_, W_, delta_, U_, side_)) {
  for (const auto& comp : U.polylines) {
    Polyline<K> p;
    for (const auto& q : comp) p.points.push_back(q.point);
    components_by_face.push_back(segments_by_face(mesh, p));
    components.push_back(std::move(p));
  }
  s_by_face = segments_by_face(mesh, S);
  s_passages = source_passages(mesh, S);
  region_area_bound = kAreaBoundFactor * (K::to_double(delta) * S.length() +
                                          std::numbers::pi * K::to_double(delta) * K::to_double(delta));
}

template <Kernel K>
double offer(SearchContext<K>& ctx, Candidate<K> c, size_t touch, int skip_component, int skip_index, SharedEnd end) {
  ctx.missed_joint_by.reset();
  if (const Verdict r = validate(ctx, c, touch, skip_component, skip_index, end)) {
    tally(ctx.stats, *r);
    return kRefusedArea;
  }
  ++ctx.stats.valid;
  if (c.on_source[0] >= 0 || c.on_source[1] >= 0) {
    // Between the severed piece and the part of S it cuts off.
    ++ctx.stats.areas_summed;
    c.area = area_between(ctx.mesh, cut_off_source(ctx.S, c, ctx.side), c.curve, ctx.side);
  } else {
    c.area = measure_area(ctx.mesh, ctx.S, ctx.side, ctx.area_carry, c, touch, ctx.options.verify_carried_areas,
                          ctx.stats);
  }
  if (const Verdict r = area_escapes(ctx, c.area)) {
    --ctx.stats.valid;
    tally(ctx.stats, *r);
    return kRefusedArea;
  }
  // The joint rule costs a window propagation from c, so it is asked only of a candidate that
  // would become the best: the kept candidate always satisfies it (docs/algorithm.md §11.11).
  // A candidate that misses a joint by a known distance is traced again, lowered by it.
  if (beats_best(ctx, c.area))
    if (const Verdict r = misses_joint(ctx, c, ctx.options.hold_cut_off_part)) {
      --ctx.stats.valid;
      tally(ctx.stats, *r);
      if (r->excess > 0) ctx.missed_joint_by = r->excess * K::to_double(ctx.delta);
      return kRefusedArea;
    }
  const double area = c.area;
  keep_if_best(ctx, std::move(c));
  return area;
}

template <Kernel K>
void share_through(const Mesh<K>& mesh, Polyline<K>& curve, const EndTarget<K>& T, size_t& touch, SharedEnd& end) {
  if (const auto via = pass_through(mesh, curve, T)) {
    if (*via <= touch) ++touch;
    end = {*via, T.component, T.u_index, -1};
  }
}

template <Kernel K>
bool snap_to(Polyline<K>& walked, const EndTarget<K>& T) {
  SurfacePoint<K>& last = walked.points.back();
  if (walked.points.size() < 2 || last.kind != PointKind::edge || T.point.kind != PointKind::edge ||
      last.halfedge != T.point.halfedge)
    return false;
  const int face = last.face;
  last = T.point;
  last.face = face;
  return true;
}

namespace {

// The bending trace of a direction when it is the straightest one (consider_once's
// `twin_same`): counted as traced and offered again without tracing it, its effects repeated
// as a second offer of the same curve would have them. The statistics gain what the first
// trace added, the log its records once more, and a tie it counted is counted again (the
// same curve ties the best again); it cannot become the best (equal area does not beat it,
// kAreaTie), nor change the area carry (its carried area is the reference's plus the empty
// triangle between equal ends). A first trace that became the carry's reference was summed;
// its twin would have been carried from it.
template <Kernel K>
void repeat_twin(SearchContext<K>& ctx, const CandidateStats& before, size_t events_before, long ties_before,
                 long references_before) {
  CandidateStats::counters([&](long CandidateStats::*m) { ctx.stats.*m += ctx.stats.*m - before.*m; });
  if (ctx.area_carry && ctx.area_carry->references > references_before) {
    --ctx.stats.areas_summed;
    ++ctx.stats.areas_carried;
  }
  const std::vector<DegeneracyEvent> again(ctx.log.events().begin() + static_cast<long>(events_before),
                                           ctx.log.events().end());
  for (const DegeneracyEvent& e : again) ctx.log.record(e);
  if (ctx.tie.count > ties_before) ++ctx.tie.count;
}

}  // namespace

template <Kernel K>
double consider(SearchContext<K>& ctx, const SurfacePoint<K>& at, int face, const Vec3<K>& d, const std::string& origin,
                int skip_component, int skip_index, int ways, const EndTarget<K>* target, bool target_ahead) {
  const CandidateStats before = ctx.stats;
  const size_t events_before = ctx.log.size();
  const long ties_before = ctx.tie.count;
  const long references_before = ctx.area_carry ? ctx.area_carry->references : 0;
  bool twin_same = false;
  const double area =
      consider_once(ctx, at, face, d, origin, skip_component, skip_index, ways, 0, target, target_ahead, &twin_same);
  if (twin_same && !ctx.options.trace_every_twin) {
    repeat_twin(ctx, before, events_before, ties_before, references_before);
    return area;
  }
  return std::max(area, consider_once(ctx, at, face, d, origin, skip_component, skip_index, ways, 1, target,
                                      target_ahead));
}

#define STRAIGHTSTRIP_INSTANTIATE_SEARCH(K)                                                                           \
  template struct SearchContext<K>;                                                                                  \
  template double offer<K>(SearchContext<K>&, Candidate<K>, size_t, int, int, SharedEnd);                            \
  template void share_through<K>(const Mesh<K>&, Polyline<K>&, const EndTarget<K>&, size_t&, SharedEnd&);            \
  template bool snap_to<K>(Polyline<K>&, const EndTarget<K>&);                                                       \
  template double consider<K>(SearchContext<K>&, const SurfacePoint<K>&, int, const Vec3<K>&, const std::string&,    \
                              int, int, int, const EndTarget<K>*, bool);
STRAIGHTSTRIP_INSTANTIATE_SEARCH(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_SEARCH(ExactKernel)
#undef STRAIGHTSTRIP_INSTANTIATE_SEARCH

}  // namespace straightstrip::search
