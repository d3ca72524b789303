// The fallback candidates (docs/algorithm.md §4.3; thesis 3.5 widened where the thesis is
// silent): geodesics through points inside R in every direction, severed where they cross S,
// asked for only when the thesis' candidates and their severed pieces give none.
#include "candidates/cross_pieces.h"

#include "candidates/apexes.h"
#include "candidates/lowered_apex.h"
#include "candidates/sampling.h"
#include "candidates/search.h"
#include "candidates/severing.h"
#include "mesh/incidence.h"
#include "walk/walk.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace straightstrip {
namespace {

// The points through which the pieces are traced lie this far apart along S, and this deep
// into R, in units of δ: half way to U, so that a pocket narrower than 2δ (the tip of a chain
// folded back on itself, docs/algorithm.md §4.1) holds one wherever S passes through it.
constexpr double kCrossSpacing = 1.0;
constexpr double kCrossDepth = 0.5;
// The least area, in units of δ², of a piece the fallback gives: near a pocket's tip the
// largest valid piece can shrink from one curve to the next by half (each cuts a sliver off
// the tip and leaves the next chain nearly as it was), a sequence that never finishes the
// side; below this the fallback reports none, and the tiling stops as it did without it.
// (A tip of half-angle 18°, the taller hat's and the terrain's, cut δ from its point holds
// about 0.3 δ².)
constexpr double kLeastCrossArea = 1.0 / 16;

// The direction scaled to about unit length (as apexes.cpp scales cone edges: the rational
// of the double 1/|x|, alike in both kernels).
template <Kernel K>
Vec3<K> about_unit(const Vec3<K>& x) {
  return K::from_double(1.0 / x.approx_norm()) * x;
}

// The apexes of one point inside R: its four quarter-cones, from the direction carried along
// S (R on its right, as U runs) round to its opposite on either side.
template <Kernel K>
void add_quarters(std::vector<search::Apex<K>>& out, const search::LoweredApex<K>& x, const Mesh<K>& mesh,
                  const std::string& name) {
  const Vec3<K> t = about_unit<K>(x.direction);
  const Vec3<K> l = about_unit<K>(cross<K>(mesh.normal(x.face), x.direction));
  const Vec3<K> edges[5] = {t, l, Vec3<K>(-t), Vec3<K>(-l), t};
  for (int q = 0; q < 4; ++q) {
    search::Apex<K> A;
    A.point = x.point;
    A.face = x.face;
    A.u = edges[q];
    A.v = edges[q + 1];
    A.name = name + " quarter " + std::to_string(q);
    out.push_back(std::move(A));
  }
}

// How deep into R the point through which pieces are traced lies, from S's point `at`: δ/2
// (kCrossDepth), or half the way to where the perpendicular meets S again when that comes
// first (in a pocket narrower than δ, near the tip of a folded chain), so that the point lies
// between the two arms.
template <Kernel K>
typename K::FT depth_at(search::SearchContext<K>& ctx, const SurfacePoint<K>& at, int face, const Vec3<K>& along,
                        double delta) {
  double depth = kCrossDepth * delta;
  try {
    const Polyline<K> walk = walk_to_boundary(ctx.mesh, at, face, cross<K>(along, ctx.mesh.normal(face)), ctx.log);
    if (const auto hit = search::first_source_crossing(ctx.mesh, walk, 0, +1, ctx.S, ctx.s_by_face, ctx.s_passages,
                                                        ctx.side)) {
      double to_hit = 0;
      for (size_t i = 0; i < hit->segment; ++i) to_hit += (walk.points[i + 1].xyz - walk.points[i].xyz).approx_norm();
      to_hit += (hit->point.xyz - walk.points[hit->segment].xyz).approx_norm();
      depth = std::min(depth, to_hit / 2);
    }
  } catch (const WalkError&) {
  } catch (const UndecidableSign&) {
  }
  return K::from_double(depth);
}

// The points of S at arclength (k + ½)·spacing, each as (segment, fraction along it).
template <Kernel K>
std::vector<std::pair<size_t, double>> stations(const Polyline<K>& S, double spacing) {
  std::vector<std::pair<size_t, double>> out;
  double walked = 0, next = spacing / 2;
  for (size_t i = 0; i + 1 < S.points.size(); ++i) {
    const double len = (S.points[i + 1].xyz - S.points[i].xyz).approx_norm();
    while (len > 0 && next <= walked + len) {
      out.push_back({i, (next - walked) / len});
      next += spacing;
    }
    walked += len;
  }
  return out;
}

}  // namespace

template <Kernel K>
std::optional<Candidate<K>> best_cross_piece(const Mesh<K>& mesh, const Polyline<K>& S, const WindowPropagation<K>& W,
                                             const typename K::FT& delta, const UpperBound<K>& U, int side,
                                             DegeneracyLog& log, CandidateStats& stats,
                                             const CandidateOptions& options) {
  using FT = typename K::FT;
  CandidateOptions severing = options;
  severing.sever = true;
  severing.hold_cut_off_part = true;
  severing.hold_cut_off_part_strictly = true;
  severing.directions_per_corner = std::max(1, options.directions_per_corner / 2);  // per quarter
  search::SearchContext<K> ctx(mesh, S, W, delta, U, side, severing, log, stats);
  const double d = K::to_double(delta);
  std::vector<search::Apex<K>> apexes;
  for (const auto& [i, lambda] : stations(S, kCrossSpacing * d)) {
    const SurfacePoint<K>& a = S.points[i];
    const SurfacePoint<K>& b = S.points[i + 1];
    const auto faces = common_faces(mesh, a, b);
    if (faces.empty()) continue;
    const FT e = K::from_double(lambda);
    const SurfacePoint<K> at = locate_in_face(mesh, faces.front(), Vec3<K>((FT(1) - e) * a.xyz + e * b.xyz));
    // R lies on the right of this direction (side +1: left of S), where lowered_apex moves.
    const Vec3<K> along = side > 0 ? Vec3<K>(a.xyz - b.xyz) : Vec3<K>(b.xyz - a.xyz);
    const auto inside = search::lowered_apex(mesh, at, faces.front(), along, depth_at(ctx, at, faces.front(), along, d), log);
    if (!inside) continue;
    add_quarters(apexes, *inside, mesh, "point " + std::to_string(apexes.size() / 4) + " inside R at S's segment " +
                                            std::to_string(i));
  }
  for (const auto& A : apexes) {
    search::AreaCarry<K> carry;  // none: severed pieces' areas are summed face by face
    search::sample_apex(ctx, A, carry);
  }
  if (ctx.best && ctx.best->area < kLeastCrossArea * d * d) return std::nullopt;
  return std::move(ctx.best);
}

#define STRAIGHTSTRIP_INSTANTIATE_CROSS_PIECES(K)                                                                  \
  template std::optional<Candidate<K>> best_cross_piece<K>(const Mesh<K>&, const Polyline<K>&,                    \
                                                           const WindowPropagation<K>&, const typename K::FT&,     \
                                                           const UpperBound<K>&, int, DegeneracyLog&,              \
                                                           CandidateStats&, const CandidateOptions&);
STRAIGHTSTRIP_INSTANTIATE_CROSS_PIECES(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_CROSS_PIECES(ExactKernel)
#undef STRAIGHTSTRIP_INSTANTIATE_CROSS_PIECES

}  // namespace straightstrip
