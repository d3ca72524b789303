// Butterflies (thesis 3.3, Fig. 3.4): the point-source windows of each apex, the bitangents
// they give (a window holding the target unfolds the apex beside it, and the direction from
// the apex's image to the target, carried back through the window's ancestry by the hinge
// maps, is the direction at the apex), and the quasi-geodesics bending at interior vertices.
#include "candidates/butterfly.h"

#include "candidates/sampling.h"
#include "kernel/predicates.h"
#include "mesh/incidence.h"
#include "tiling/memory_budget.h"
#include "walk/walk.h"

#include <algorithm>
#include <new>
#include <stdexcept>

namespace straightstrip::search {
namespace {

// The reach is at most this many diagonals of the mesh (see butterfly_reach).
constexpr double kReachDiagonals = 4;
// ... plus this fraction of the diagonal, so that a target at the computed distance is not
// lost to the rounding of that distance.
constexpr double kReachPadding = 1e-3;

// A quasi-geodesic of a butterfly that bends at interior vertices (within their exit cones):
// `legs` from the apex outward, each a start (the apex, then each vertex), the face and the
// walking direction there.
template <Kernel K>
struct Leg {
  int vertex = -1;  // −1: the apex; −2: a vertex reached along a fan's edge (not built)
  int face = -1;
  Vec3<K> dir;
  std::vector<int> path;  // the halfedges it enters faces through, from its start outward
};

// A leg that ends at a vertex, along its window's path: each edge crossing is where the line
// meets the path's next edge (no side tests, so nothing to decide: the window put the vertex
// on the line, and a walk would have to prove that exact zero).
template <Kernel K>
Polyline<K> leg_along_path(const Mesh<K>& mesh, const SurfacePoint<K>& start, const Leg<K>& leg, int end_vertex) {
  using FT = typename K::FT;
  using V = Vec3<K>;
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
}

// The quasi-geodesic walked leg by leg (each to the next vertex, the last to the boundary), and
// behind a corner apex straight on to the boundary, in walking order from the apex's far side;
// `apex_index` is the apex's index in it. Throws WalkError or UndecidableSign as a walk does.
template <Kernel K>
Polyline<K> walk_legs(const SearchContext<K>& ctx, const Apex<K>& A, const std::vector<Leg<K>>& legs,
                      size_t& apex_index) {
  Polyline<K> walked;
  apex_index = 0;
  if (A.ways == 0) {
    const Polyline<K> behind = walk_to_boundary(ctx.mesh, A.point, A.face, Vec3<K>(-legs.front().dir), ctx.log);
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
      at.xyz = ctx.mesh.point(legs[i].vertex);
    }
    at.face = legs[i].face;
    const Polyline<K> part = i + 1 < legs.size() ? leg_along_path(ctx.mesh, at, legs[i], legs[i + 1].vertex)
                                                 : walk_to_boundary(ctx.mesh, at, legs[i].face, legs[i].dir, ctx.log);
    for (size_t j = 1; j < part.points.size(); ++j) walked.points.push_back(part.points[j]);
  }
  return walked;
}

// A bent candidate: walked, oriented as the apex's candidates are (to_n), and offered.
template <Kernel K>
void consider_bent(SearchContext<K>& ctx, const Apex<K>& A, const std::vector<Leg<K>>& legs, const std::string& origin,
                   const EndTarget<K>* target) {
  const Mesh<K>& mesh = ctx.mesh;
  ++ctx.stats.traced;
  Polyline<K> walked;  // in walking order from the apex's far side
  size_t apex_index = 0;
  try {
    walked = walk_legs(ctx, A, legs, apex_index);
  } catch (const WalkError&) {
    ++ctx.stats.rejected_walk;
    return;
  } catch (const UndecidableSign&) {
    ++ctx.stats.rejected_walk;
    return;
  }
  // A mesh polyline's consecutive points share a face (docs/format.md). Walks make them so;
  // legs built along window paths are checked (a vertex reached along a fan's edge breaks it).
  for (size_t i = 0; i + 1 < walked.points.size(); ++i)
    if (common_faces(mesh, walked.points[i], walked.points[i + 1]).empty()) {
      ++ctx.stats.rejected_walk;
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
  if (target && target->through) share_through(mesh, c.curve, *target, touch, end);
  try {
    offer(ctx, std::move(c), A.component >= 0 ? touch : kNoPoint, A.component, A.index, end);
  } catch (const UndecidableSign&) {
    ctx.log.record({DegeneracyKind::candidate_tangent, {}, {A.face},
                    "a candidate touches S or U exactly where the exact kernel cannot prove it: not taken"});
    ++ctx.stats.rejected_walk;
  }
}

// N's direction at apex A of a straight geodesic of window w of A's butterfly B to x (a point
// of w's face).
template <Kernel K>
Vec3<K> back_to_apex(const Mesh<K>& mesh, const Apex<K>& A, const WindowPropagation<K>& B, const Window<K>& w,
                     const Vec3<K>& x) {
  Vec3<K> d = x - w.source_point;
  for (const Window<K>* y = &w; y->origin == WindowOrigin::through_edge; y = &B.windows()[static_cast<size_t>(y->parent)])
    d = mesh.unfold_across(y->halfedge, d);
  return A.to_n < 0 ? Vec3<K>(-d) : d;
}

// Through the interior vertices the butterfly reaches straight from a corner: the curves that
// bend there (quasi-geodesics), nearest first, at most `vertices_per_corner`.
template <Kernel K>
void through_reached_vertices(SearchContext<K>& ctx, const Apex<K>& A, const WindowPropagation<K>& B) {
  std::vector<std::pair<double, const PseudoSource<K>*>> reached;
  for (const PseudoSource<K>& q : B.pseudo_sources()) {
    if (q.window < 0 || B.windows()[static_cast<size_t>(q.window)].pseudo_source >= 0) continue;
    reached.emplace_back(K::to_double(q.sigma), &q);
  }
  std::sort(reached.begin(), reached.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  if (reached.size() > static_cast<size_t>(ctx.options.vertices_per_corner))
    reached.resize(static_cast<size_t>(ctx.options.vertices_per_corner));
  for (const auto& [sigma, q] : reached) {
    const Window<K>& w = B.windows()[static_cast<size_t>(q->window)];
    consider(ctx, A.point, A.face, back_to_apex(ctx.mesh, A, B, w, ctx.mesh.point(q->vertex)),
             A.name + " through vertex " + std::to_string(q->vertex), A.component, A.index, A.ways);
  }
}

// The legs from the apex to target T through the vertices window w's ancestry bends at (each
// fan's parent is the window that reached its vertex), apex first. The last leg's vertex is
// not −1 when the chain does not trace back to the apex.
template <Kernel K>
std::vector<Leg<K>> legs_to(const Mesh<K>& mesh, const WindowPropagation<K>& B, const Window<K>& w,
                            const Vec3<K>& T) {
  std::vector<Leg<K>> legs;
  const Window<K>* cur = &w;
  Vec3<K> toward = T;
  for (;;) {
    Vec3<K> d = toward - cur->source_point;
    const Window<K>* y = cur;
    std::vector<int> path;
    for (; y->origin == WindowOrigin::through_edge; y = &B.windows()[static_cast<size_t>(y->parent)]) {
      d = mesh.unfold_across(y->halfedge, d);
      path.push_back(y->halfedge);
    }
    std::reverse(path.begin(), path.end());
    legs.push_back({y->origin == WindowOrigin::fan_sector ? y->pseudo_source : -1, y->face, d, std::move(path)});
    if (y->origin != WindowOrigin::fan_sector || y->parent < 0) break;
    // A vertex reached along a fan's edge (from that fan's own vertex, not straight through
    // the parent's face) would need a leg along the edge: not built.
    if (B.pseudo_sources()[static_cast<size_t>(y->source_event)].along_edge) {
      legs.back().vertex = -2;
      break;
    }
    toward = mesh.point(y->pseudo_source);
    cur = &B.windows()[static_cast<size_t>(y->parent)];
  }
  return legs;
}

// The bitangents from apex k to every other group's target apex, straight or bending.
template <Kernel K>
void bitangents_to_targets(SearchContext<K>& ctx, const std::vector<Apex<K>>& apexes, size_t k,
                           const WindowPropagation<K>& B) {
  const Apex<K>& A = apexes[k];
  for (size_t m = 0; m < apexes.size(); ++m) {
    const SurfacePoint<K>& T = apexes[m].point;
    if (!apexes[m].target || apexes[m].group == A.group) continue;
    // A target on the boundary (an end of U or of S) ends the curve; a corner is passed through.
    std::optional<EndTarget<K>> end;
    if (!apexes[m].corner) {
      end = EndTarget<K>{T, apexes[m].component, apexes[m].index, -1};
      if (apexes[m].component < 0) end->s_index = apexes[m].to_n > 0 ? 0 : static_cast<long>(ctx.S.points.size()) - 1;
    } else {
      end = EndTarget<K>{T, apexes[m].component, apexes[m].index, -1, true};
    }
    for (int f : incident_faces(ctx.mesh, T)) {
      for (int id : B.windows_in_face(f)) {
        const Window<K>& w = B.windows()[static_cast<size_t>(id)];
        bool holds = false;
        try {
          holds = B.covers(w, T.xyz);
        } catch (const UndecidableSign&) {
        }
        if (!holds) continue;
        if (w.pseudo_source < 0) {
          consider(ctx, A.point, A.face, back_to_apex(ctx.mesh, A, B, w, T.xyz), A.name + " through " + apexes[m].name,
                   A.component, A.index, A.ways, end ? &*end : nullptr, A.to_n > 0);
          continue;
        }
        // Through vertices first: the quasi-geodesic from the apex bending at each vertex
        // (within its exit cone) on the way to the target.
        std::vector<Leg<K>> legs = legs_to(ctx.mesh, B, w, T.xyz);
        if (legs.back().vertex != -1) continue;  // did not trace back to the apex
        std::reverse(legs.begin(), legs.end());
        std::string via;
        for (size_t i = 1; i < legs.size(); ++i) {
          if (i > 1) via.push_back(',');
          via.append(std::to_string(legs[i].vertex));
        }
        consider_bent(ctx, A, legs, A.name + " through vertices " + via + " to " + apexes[m].name, end ? &*end : nullptr);
      }
    }
  }
}

template <Kernel K>
void bitangents_from(SearchContext<K>& ctx, const std::vector<Apex<K>>& apexes, size_t k,
                     const WindowPropagation<K>& B) {
  if (apexes[k].corner) through_reached_vertices(ctx, apexes[k], B);
  if (!ctx.options.bitangents) return;
  bitangents_to_targets(ctx, apexes, k, B);
}

}  // namespace

template <Kernel K>
std::vector<char> faces_near_region(const SearchContext<K>& ctx) {
  const Mesh<K>& mesh = ctx.mesh;
  std::vector<char> near_region(static_cast<size_t>(mesh.num_faces()), 0);
  auto mark = [&](const SurfacePoint<K>& p) {
    for (int f : incident_faces(mesh, p)) near_region[static_cast<size_t>(f)] = 1;
  };
  for (int f = 0; f < mesh.num_faces(); ++f) {
    bool r = !ctx.W.windows_in_face(f).empty();
    for (const auto& cap : ctx.region.caps) r = r || !cap.windows_in_face(f).empty();
    if (r) near_region[static_cast<size_t>(f)] = 1;
  }
  for (const auto& comp : ctx.U.polylines)
    for (const auto& q : comp) mark(q.point);
  for (const auto& q : ctx.S.points) mark(q);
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
  return ring;
}

// A bitangent joins two points of R's closure (on U or S's ends) by a geodesic inside R, which
// follows S; twice S's length and 4δ more is beyond any that does not wind back along the
// strip (and never beyond kReachDiagonals diagonals of the mesh).
template <Kernel K>
typename K::FT butterfly_reach(const SearchContext<K>& ctx) {
  const Polyline<K>& S = ctx.S;
  double s_length = 0;
  for (size_t i = 0; i + 1 < S.points.size(); ++i) s_length += (S.points[i + 1].xyz - S.points[i].xyz).nearest_norm();
  const double diagonal = ctx.mesh.diagonal();
  return K::from_double(std::min(kReachDiagonals * diagonal, 2 * s_length + 4 * K::to_double(ctx.delta)) +
                        kReachPadding * diagonal);
}

template <Kernel K>
void search_butterflies(SearchContext<K>& ctx, const std::vector<Apex<K>>& apexes, ButterflyCache<K>* cache) {
  const InMemoryStage stage(MemoryStage::candidates);
  const Mesh<K>& mesh = ctx.mesh;
  const typename K::FT reach = butterfly_reach(ctx);
  const std::vector<char> near_region = faces_near_region(ctx);
  // Each apex's butterfly, kept until its group (a corner's two halves) is sampled, or in
  // `cache` for the next search.
  std::vector<std::optional<WindowPropagation<K>>> own_fly;
  const bool reuse = cache && cache->filled;
  if (reuse && cache->fly.size() != apexes.size())
    throw std::logic_error("candidate search: a butterfly cache made for another upper bound");
  std::vector<std::optional<WindowPropagation<K>>>& fly = cache ? cache->fly : own_fly;
  if (!reuse) fly.assign(apexes.size(), std::nullopt);
  for (size_t k = 0; k < apexes.size(); ++k) {
    const Apex<K>& A = apexes[k];
    // The cone from `left` clockwise to `right`.
    const bool ccw = turn_sign<K>(A.u, A.v, mesh.normal(A.face)) == Sign::positive;
    const int on_edge = A.point.kind == PointKind::edge
                            ? (Mesh<K>::face_of(A.point.halfedge) == A.face ? A.point.halfedge : mesh.twin(A.point.halfedge))
                            : -1;
    const PointSource<K> ps{A.face,       A.point.xyz,           ccw ? A.v : A.u, ccw ? A.u : A.v,
                            &near_region, ctx.options.max_bends, on_edge};
    WindowStats ws;
    DegeneracyLog quiet;
    try {
      if (!reuse) {
        fly[k].emplace(mesh, ps, reach, quiet, ws);
        ctx.stats.butterfly_windows += ws.windows_created;
      }
      if (fly[k]) bitangents_from(ctx, apexes, k, *fly[k]);
    } catch (const std::bad_alloc&) {
      throw;  // out of memory is no refused tie: it must not drop a butterfly unsaid
    } catch (const std::exception&) {  // a refused exact tie or a degenerate cone: no bitangents here
    }
    if (k + 1 < apexes.size() && apexes[k + 1].group == A.group) continue;
    // The group is complete: sample its first apex, carrying areas in its butterflies.
    size_t first = k;
    while (first > 0 && apexes[first - 1].group == A.group) --first;
    AreaCarry<K> carry;
    for (size_t j = first; j <= k; ++j) carry.halves.emplace_back(fly[j] ? &*fly[j] : nullptr, apexes[j].to_n);
    sample_apex(ctx, apexes[first], carry);
    if (!cache)
      for (size_t j = first; j <= k; ++j) fly[j].reset();
  }
}

#define STRAIGHTSTRIP_INSTANTIATE_BUTTERFLY(K)                                                                \
  template std::vector<char> faces_near_region<K>(const SearchContext<K>&);                                   \
  template typename K::FT butterfly_reach<K>(const SearchContext<K>&);                                        \
  template void search_butterflies<K>(SearchContext<K>&, const std::vector<Apex<K>>&, ButterflyCache<K>*);
STRAIGHTSTRIP_INSTANTIATE_BUTTERFLY(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_BUTTERFLY(ExactKernel)
#undef STRAIGHTSTRIP_INSTANTIATE_BUTTERFLY

}  // namespace straightstrip::search
