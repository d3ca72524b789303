// The candidate search's driver (thesis 3.2–3.3, Fig. 3.4): the apexes' butterflies and
// samples, then U's straight runs, the best candidate kept and an area tie reported.
#include "candidates/candidates.h"

#include "candidates/apexes.h"
#include "candidates/butterfly.h"
#include "candidates/degeneracy_kinds.h"
#include "candidates/search.h"
#include "candidates/validity.h"
#include "mesh/incidence.h"

#include <utility>

namespace straightstrip {
namespace {

// Along straight runs of U (developable regions): one candidate per run of straight pieces,
// through the middle of its longest piece, along it.
template <Kernel K>
void search_straight_runs(search::SearchContext<K>& ctx) {
  using FT = typename K::FT;
  using V = Vec3<K>;
  for (size_t k = 0; k < ctx.U.components.size(); ++k) {
    const auto& comp = ctx.U.components[k];
    size_t i = 0;
    while (i < comp.size()) {
      if (comp[i].chord || comp[i].completion) {
        ++i;
        continue;
      }
      size_t j = i, longest = i;
      double best_len = -1;
      while (j < comp.size() && !comp[j].chord && !comp[j].completion && (j == i || comp[j].end_a != PieceEnd::envelope)) {
        const double len = (comp[j].b - comp[j].a).nearest_norm();
        if (len > best_len) best_len = len, longest = j;
        ++j;
      }
      const auto& piece = comp[longest];
      if (best_len > 0) {
        const SurfacePoint<K> mid = locate_in_face(ctx.mesh, piece.face, V(FT(1) / FT(2) * (piece.a + piece.b)));
        search::consider(ctx, mid, piece.face, V(piece.b - piece.a),
                         "straight run " + std::to_string(k) + "." + std::to_string(i), -1, -1);
      }
      i = j;
    }
  }
}

// Valid candidates tying the best in area (the best, found first, is kept): one
// equal_area_tie event per search (thesis appendix A).
template <Kernel K>
void report_tie(const search::SearchContext<K>& ctx) {
  const auto& best = ctx.best;
  if (!best || ctx.tie.count == 0) return;
  DegeneracyEvent e{DegeneracyKind::equal_area_tie, {}, {}, {}};
  for (const SurfacePoint<K>* end : {&best->curve.points.front(), &best->curve.points.back()})
    if (end->kind == PointKind::vertex) {
      e.vertices.push_back(end->vertex);
    } else {
      e.faces.push_back(end->face);
    }
  e.decision = "kept " + best->origin + " (found first) over " + std::to_string(ctx.tie.count) +
               " other curve(s) of equal area, the first " + ctx.tie.first_origin;
  ctx.log.record(std::move(e));
}

// Whether the severed winner holds the whole part of S it cuts off (docs/algorithm.md §5.1). An
// exact zero the kernel cannot decide there (in the winner's own windows, say) does not show
// it: the search then holds the part at every would-be best, where such a candidate is refused
// like any other it cannot decide (§11.1).
template <Kernel K>
bool holds_cut_off_part(const search::SearchContext<K>& ctx, const Candidate<K>& best) {
  try {
    return !search::misses_joint(ctx, best, true);
  } catch (const UndecidableSign&) {
    return false;
  }
}

}  // namespace

template <Kernel K>
std::optional<Candidate<K>> best_candidate(const Mesh<K>& mesh, const Polyline<K>& S, const WindowPropagation<K>& W,
                                           const typename K::FT& delta, const UpperBound<K>& U, int side,
                                           DegeneracyLog& log, CandidateStats& stats,
                                           const CandidateOptions& options, ButterflyCache<K>* cache) {
  search::SearchContext<K> ctx(mesh, S, W, delta, U, side, options, log, stats);
  const std::vector<search::Apex<K>> apexes = search::collect_apexes(mesh, S, U, side);
  search::search_butterflies(ctx, apexes, cache);
  search_straight_runs(ctx);
  if (cache) cache->filled = true;
  // The severed winner holds its corners within δ; the rest of the part of S it cuts off is
  // asked of it now, and only where that fails is the search run again holding the whole part
  // at every would-be best (docs/algorithm.md §5.1): a search that holds it from the start is
  // zoomed differently and changes severed tilings whose winners pass.
  if (options.sever && !options.hold_cut_off_part && ctx.best && !holds_cut_off_part(ctx, *ctx.best)) {
    CandidateOptions whole = options;
    whole.hold_cut_off_part = true;
    return best_candidate(mesh, S, W, delta, U, side, log, stats, whole, cache);
  }
  report_tie(ctx);
  return std::move(ctx.best);
}

#define STRAIGHTSTRIP_INSTANTIATE_CANDIDATES(K)                                                               \
  template std::optional<Candidate<K>> best_candidate<K>(const Mesh<K>&, const Polyline<K>&,                 \
                                                         const WindowPropagation<K>&, const typename K::FT&,  \
                                                         const UpperBound<K>&, int, DegeneracyLog&,           \
                                                         CandidateStats&, const CandidateOptions&,           \
                                                         ButterflyCache<K>*);
STRAIGHTSTRIP_INSTANTIATE_CANDIDATES(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_CANDIDATES(ExactKernel)
#undef STRAIGHTSTRIP_INSTANTIATE_CANDIDATES

}  // namespace straightstrip
