// The apexes of the candidate search (thesis 3.3, Fig. 3.4): U's convex corners (both halves
// of the butterfly), U's ends on the boundary and S's ends, each with its cone of directions.
#include "candidates/apexes.h"

#include "candidates/region.h"
#include "kernel/predicates.h"

namespace straightstrip::search {
namespace {

// A corner's two halves share the corner's index in U.convex_corners as their group; every
// other apex is a group of its own, numbered from here on (beyond any corner's index).
constexpr int kOwnGroupBase = 1000000;

// The cones are opened by this fraction of the angle on each side: a ray along a boundary edge
// or along S itself is not a candidate, and the window engine wants its apex's cone open.
constexpr int kConeOpeningDenominator = 1024;

// x scaled to about unit length, by a short rational (K::from_double) so that the exact
// kernel's directions stay cheap.
template <Kernel K>
Vec3<K> unit(const Vec3<K>& x) {
  return K::from_double(1 / x.nearest_norm()) * x;
}

// Strictly inside the cone between u and v (see kConeOpeningDenominator).
template <Kernel K>
std::pair<Vec3<K>, Vec3<K>> open_cone(const Vec3<K>& u, const Vec3<K>& v) {
  using FT = typename K::FT;
  const FT t = FT(1) / FT(kConeOpeningDenominator);
  return {(FT(1) - t) * u + t * v, t * u + (FT(1) - t) * v};
}

// U's convex corners: both halves of each double cone.
template <Kernel K>
void add_corners(const UpperBound<K>& U, std::vector<Apex<K>>& apexes) {
  using V = Vec3<K>;
  for (size_t k = 0; k < U.convex_corners.size(); ++k) {
    const ConvexCorner<K>& c = U.convex_corners[k];
    if (c.point.kind != PointKind::face) continue;  // on an edge or vertex: logged by the tracer
    if (is_zero_vector<K>(c.incoming) || is_zero_vector<K>(c.outgoing)) continue;
    const V in = unit(c.incoming), out = unit(c.outgoing);
    for (int half = 0; half < 2; ++half)
      apexes.push_back({c.point, c.face, half == 0 ? in : V(-in), half == 0 ? out : V(-out), half == 0 ? +1 : -1, 0,
                        c.component, c.index, true, static_cast<int>(k), half == 0, "corner " + std::to_string(k)});
  }
}

// U's ends on the boundary: the cone between U's direction and the boundary edge on R's side.
template <Kernel K>
void add_bound_ends(const Mesh<K>& mesh, const UpperBound<K>& U, std::vector<Apex<K>>& apexes) {
  using V = Vec3<K>;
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
      if (turn_sign<K>(along, edge, n) == Sign::positive) edge = -edge;  // on R's side: right of U's direction
      if (end == 1) along = -along;  // walking from U's last point back into the mesh
      const auto [u, v] = open_cone(unit(along), unit(edge));
      SurfacePoint<K> at = E.point;
      at.face = piece.face;
      apexes.push_back({at, piece.face, u, v, end == 0 ? +1 : -1, end == 0 ? +1 : -1, static_cast<int>(k),
                        end == 0 ? 0 : static_cast<int>(U.polylines[k].size()) - 1, false,
                        static_cast<int>(apexes.size()) + kOwnGroupBase, true, "end " + std::to_string(end) + " of U's component " + std::to_string(k)});
    }
  }
}

// S's ends on the boundary edges: the cone between S's direction and the boundary edge on R's
// side (side +1: R is left of S).
template <Kernel K>
void add_source_ends(const Mesh<K>& mesh, const Polyline<K>& S, int side, std::vector<Apex<K>>& apexes) {
  for (int end = 0; end < 2; ++end) {
    const auto e = source_end(mesh, S, side, end);
    if (!e) continue;
    const auto [u, v] = open_cone(unit(e->dir), unit(e->edge));
    apexes.push_back({e->point, e->face, u, v, end == 0 ? +1 : -1, end == 0 ? +1 : -1, -1, -1, false,
                      static_cast<int>(apexes.size()) + kOwnGroupBase, true, std::string(end == 0 ? "S's start" : "S's end")});
  }
}

}  // namespace

template <Kernel K>
std::vector<Apex<K>> collect_apexes(const Mesh<K>& mesh, const Polyline<K>& S, const UpperBound<K>& U, int side) {
  std::vector<Apex<K>> out;
  add_corners(U, out);
  add_bound_ends(mesh, U, out);
  add_source_ends(mesh, S, side, out);
  return out;
}

template std::vector<Apex<DoubleKernel>> collect_apexes<DoubleKernel>(const Mesh<DoubleKernel>&,
                                                                      const Polyline<DoubleKernel>&,
                                                                      const UpperBound<DoubleKernel>&, int);
template std::vector<Apex<ExactKernel>> collect_apexes<ExactKernel>(const Mesh<ExactKernel>&,
                                                                    const Polyline<ExactKernel>&,
                                                                    const UpperBound<ExactKernel>&, int);

}  // namespace straightstrip::search
