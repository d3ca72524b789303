// The region R (thesis 3.2, Fig. 3.1): membership by S's windows and the end caps, the
// completion near the boundary, and the boundary arc between S's ends framing R.
#include "candidates/region.h"

#include "kernel/predicates.h"
#include "mesh/boundary_distance.h"
#include "mesh/incidence.h"

#include <algorithm>
#include <cmath>
#include <new>

namespace straightstrip::search {

template <Kernel K>
std::optional<SourceEnd<K>> source_end(const Mesh<K>& mesh, const Polyline<K>& S, int side, int end) {
  if (S.points.size() < 2) return std::nullopt;
  const SurfacePoint<K>& P = end == 0 ? S.points.front() : S.points.back();
  const SurfacePoint<K>& Q = end == 0 ? S.points[1] : S.points[S.points.size() - 2];
  if (P.kind != PointKind::edge || mesh.twin(P.halfedge) >= 0) return std::nullopt;
  SourceEnd<K> e{P, Mesh<K>::face_of(P.halfedge), Q.xyz - P.xyz, mesh.edge_vector(P.halfedge), end == 0 ? side : -side};
  if (is_zero_vector<K>(e.dir)) return std::nullopt;
  e.point.face = e.face;
  if ((turn_sign<K>(e.dir, e.edge, mesh.normal(e.face)) == Sign::positive) != (e.turn > 0)) e.edge = -e.edge;
  return e;
}

template <Kernel K>
std::optional<double> loop_position(const Mesh<K>& mesh, const Region<K>& R, const SurfacePoint<K>& p) {
  if (p.kind == PointKind::edge && mesh.twin(p.halfedge) < 0)
    return R.loop_index[static_cast<size_t>(p.halfedge)] + K::to_double(p.t);
  if (p.kind == PointKind::vertex && mesh.is_boundary_vertex(p.vertex))
    return static_cast<double>(R.loop_index[static_cast<size_t>(mesh.vertex_halfedge(p.vertex))]);
  return std::nullopt;
}

double forward_along_loop(double loop_length, double a, double b) {
  const double f = std::fmod(b - a + 2 * loop_length, loop_length);
  return f > loop_length - kLoopRounding ? 0.0 : f;
}

namespace {

// The end caps (see Region::caps): a cap only where the boundary edge lies beyond the end's
// perpendicular; none for a degenerate cone (the edge along the perpendicular).
template <Kernel K>
void add_caps(const Mesh<K>& mesh, const Polyline<K>& S, const typename K::FT& delta, int side, Region<K>& R) {
  for (int end = 0; end < 2; ++end) {
    const auto e = source_end(mesh, S, side, end);
    if (!e) continue;
    const int f = e->face, turn = e->turn;
    const Vec3<K>& dir = e->dir;
    const Vec3<K>& edge = e->edge;
    Vec3<K> perp = cross<K>(mesh.normal(f), dir);  // dir turned a quarter counter-clockwise
    if (turn < 0) perp = -perp;
    if (K::sign(dot<K>(edge, dir), dir.approx_norm() * edge.approx_norm()) != Sign::negative) continue;
    // From perp to edge, turning away from dir: clockwise when turn > 0.
    const PointSource<K> ps{f, e->point.xyz, turn > 0 ? perp : edge, turn > 0 ? edge : perp, nullptr, -1,
                            e->point.halfedge};
    WindowStats ws;
    DegeneracyLog quiet;
    try {
      R.caps.emplace_back(mesh, ps, delta, quiet, ws);
    } catch (const std::bad_alloc&) {
      throw;  // out of memory is no degenerate cone: it must not drop a cap unsaid
    } catch (const std::exception&) {  // a degenerate cone: no cap
    }
  }
}

}  // namespace

template <Kernel K>
Region<K> frame_region(const Mesh<K>& mesh, const Polyline<K>& S, const WindowPropagation<K>& W,
                       const typename K::FT& delta, const UpperBound<K>& U, int side) {
  Region<K> R;
  R.W = &W;
  R.delta = &delta;
  const auto& loop = mesh.topology().boundary_loop;
  R.loop_index.assign(static_cast<size_t>(3 * mesh.num_faces()), -1);
  for (size_t i = 0; i < loop.size(); ++i) R.loop_index[static_cast<size_t>(loop[i])] = static_cast<int>(i);
  R.loop_length = static_cast<double>(loop.size());
  auto forward = [&](double a, double b) { return forward_along_loop(R.loop_length, a, b); };
  // A neighbour spans the side as U does: its ends lie on the boundary arc between S's ends
  // that holds U's ends, in U's order, and outside U's ends.
  R.s0 = loop_position(mesh, R, S.points.front());
  R.s1 = loop_position(mesh, R, S.points.back());
  std::optional<double> ue0, ue1;
  if (!U.polylines.empty()) {
    ue0 = loop_position(mesh, R, U.polylines.front().front().point);
    ue1 = loop_position(mesh, R, U.polylines.back().back().point);
  }
  if (R.s0 && R.s1 && ue0 && ue1) {
    const auto &s0 = *R.s0, &s1 = *R.s1;
    const bool arc_a = forward(s0, *ue0) <= forward(s0, s1) && forward(s0, *ue1) <= forward(s0, s1);
    SpanFrame F;
    F.from = arc_a ? s0 : s1;
    F.span = forward(F.from, arc_a ? s1 : s0) + kLoopRounding;
    F.u0 = forward(F.from, *ue0);
    F.u1 = forward(F.from, *ue1);
    F.u_order = F.u0 < F.u1;
    R.frame = F;
  }
  add_caps(mesh, S, delta, side, R);
  return R;
}

template <Kernel K>
bool in_region(const Mesh<K>& mesh, const Region<K>& R, const SurfacePoint<K>& y, double* beyond) {
  const typename K::FT& delta = *R.delta;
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
  if (held(*R.W)) return true;
  for (const auto& cap : R.caps)
    if (held(cap)) return true;
  if (covered) {
    if (beyond) *beyond = std::max(0.0, (nearest - K::to_double(delta)) / K::to_double(delta));
    return false;
  }
  // Uncovered points near the boundary lie beyond S's end perpendiculars, where U is
  // completed along the boundary and the boundary bounds the width (thesis Fig. 3.1): such a
  // point is accepted within δ in space (a lower bound of the distance on M) of the boundary.
  // This test is in double under both kernels (docs/exactness.md).
  // The mesh is a disk (topology.cpp): its one boundary loop holds every boundary edge.
  return near_boundary(mesh, std::span<const int>(mesh.topology().boundary_loop), y.xyz.to_double(),
                       K::to_double(delta));
}

#define STRAIGHTSTRIP_INSTANTIATE_REGION(K)                                                                      \
  template std::optional<SourceEnd<K>> source_end<K>(const Mesh<K>&, const Polyline<K>&, int, int);             \
  template std::optional<double> loop_position<K>(const Mesh<K>&, const Region<K>&, const SurfacePoint<K>&);    \
  template Region<K> frame_region<K>(const Mesh<K>&, const Polyline<K>&, const WindowPropagation<K>&,           \
                                     const typename K::FT&, const UpperBound<K>&, int);                         \
  template bool in_region<K>(const Mesh<K>&, const Region<K>&, const SurfacePoint<K>&, double*);
STRAIGHTSTRIP_INSTANTIATE_REGION(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_REGION(ExactKernel)
#undef STRAIGHTSTRIP_INSTANTIATE_REGION

}  // namespace straightstrip::search
