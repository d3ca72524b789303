// Validity of a candidate neighbour (thesis 3.2, Fig. 3.4; docs/algorithm.md §11): N spans the
// side from boundary to boundary within U's ends, lies in R but where it touches U, and
// crosses neither S, nor itself, nor U; severing (thesis 3.5) first cuts it where it crosses S.
// Each rule is one function answering why and where it refuses; `validate` applies them in
// the search's order.
#pragma once

#include "candidates/search.h"

#include <array>
#include <optional>
#include <vector>

namespace straightstrip::search {

enum class Refusal {
  grazing,              // double kernel: consecutive points within rounding (a vertex grazed)
  not_traceable,        // the walk failed, or an exact tie the kernel could not afford
  no_touching_point,    // severing: the curve has no point where it touches U
  not_severed,          // severing: the curve does not cross S on either side of the touch
  bound_closed,         // U's ends are off the boundary, and not both ends of N are on S
  end_off_boundary,     // an end (not on S) is not on the mesh boundary
  beyond_source_ends,   // an end lies off the boundary arc between S's ends that holds U's
  against_bound_order,  // the ends come in the opposite order to U's along that arc
  past_bound_end,       // an end lies past U's end on its side, farther along the boundary from S
  against_source_order,  // severed: N's ends on S come against S's order (a loop back along S)
  turns_away,           // severed: the next chain would turn away from the side at an end on S
  outside_region,       // a point (not a shared one) lies beyond δ from S
  crosses_source,
  crosses_itself,
  crosses_bound,
  area_escaped,         // the face-by-face area exceeds what R can hold
  missed_joint,         // a joint of a severed S lies farther than δ from the candidate
};

// Why and where: `point` is the candidate's point index (for a crossing: the index of its
// segment, from that point to the next; −1 for the curve as a whole), `face` the face holding
// a crossing (−1 otherwise), `excess` for outside_region the (d − δ)/δ there, in double.
struct RefusalAt {
  Refusal why;
  long point = -1;
  int face = -1;
  double excess = 0;
};
using Verdict = std::optional<RefusalAt>;  // nullopt: the rule holds

// The rules, in the order `validate` applies them.
template <Kernel K>
Verdict grazes_vertex(const SearchContext<K>& ctx, const Polyline<K>& curve);
// Asked first by spans_side: a severed piece's two ends on S come in S's order.
template <Kernel K>
Verdict follows_source_order(const SearchContext<K>& ctx, const Polyline<K>& curve,
                             const std::array<long, 2>& on_source);
template <Kernel K>
Verdict spans_side(const SearchContext<K>& ctx, const Polyline<K>& curve, const std::array<long, 2>& on_source);
// Asked after spans_side: the next chain turns towards the side at each end of the piece on S
// (the window propagation's condition at a joint).
template <Kernel K>
Verdict turns_towards_side(const SearchContext<K>& ctx, const Polyline<K>& curve, const std::array<long, 2>& on_source);
// Every point but the touching one, the shared end and ends on S lies in R.
template <Kernel K>
Verdict lies_in_region(const SearchContext<K>& ctx, const Candidate<K>& c, size_t touch, size_t shared);
// `on_s`: (index in the candidate, a point of S's segment there) for points shared with S.
template <Kernel K>
Verdict crosses_source(const SearchContext<K>& ctx, const Polyline<K>& curve,
                       const std::vector<std::array<long, 2>>& on_s);
template <Kernel K>
Verdict crosses_itself(const SearchContext<K>& ctx, const Polyline<K>& curve);
// The segments meeting at the touching point (U's component `skip_component`, its point
// `skip_index`) and at `end` are not tested against U's there (they share that point).
template <Kernel K>
Verdict crosses_bound(const SearchContext<K>& ctx, const Polyline<K>& curve, size_t touch, int skip_component,
                      int skip_index, const SharedEnd& end);
template <Kernel K>
Verdict area_escapes(const SearchContext<K>& ctx, double area);
// The width bound at a severed S's joints (docs/algorithm.md §11.11): every joint of S that
// faces c (all of them, or for a severed c those on the part of S it cuts off) lies within δ
// of c, by the distance of c's own windows towards S. `point` names the joint (index in S),
// `excess` its (d − δ)/δ in double (−1 where no window of c reaches it). With `whole_part`
// (a severed c only), every point of the part of S it cuts off is held so, not only the
// corners there (docs/algorithm.md §5.1).
template <Kernel K>
Verdict misses_joint(const SearchContext<K>& ctx, const Candidate<K>& c, bool whole_part = false);

// Severing: cuts c at its first crossing with S on each side of `touch`, moving `touch` and
// `end` into the piece kept and filling `on_s` and c.on_source for its ends on S.
template <Kernel K>
Verdict sever_at_source(SearchContext<K>& ctx, Candidate<K>& c, size_t& touch, SharedEnd& end,
                        std::vector<std::array<long, 2>>& on_s);

// The rules up to the crossings, in order (the area rule follows the measurement). Severs c
// first when the search severs (counting the cut in the statistics).
template <Kernel K>
Verdict validate(SearchContext<K>& ctx, Candidate<K>& c, size_t& touch, int skip_component, int skip_index,
                 SharedEnd& end);

// The statistics' counter for a refusal.
void tally(CandidateStats& stats, const RefusalAt& r);

}  // namespace straightstrip::search
