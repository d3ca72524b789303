// The state of one candidate search (thesis 3.2–3.3, Fig. 3.4): what every step reads (mesh,
// S, W, δ, U, the side, the options, R and the crossing indexes) and what it updates (the
// best candidate, its ties, the area carry of the apex being sampled, the statistics), and
// the step every candidate takes: traced from a point, validated, measured and offered.
#pragma once

#include "candidates/area.h"
#include "candidates/region.h"
#include "candidates/severing.h"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace straightstrip::search {

// Areas are sums in double over the faces between two curves (both kernels: the area is a
// measurement, not a decision). One curve reached from two apexes (a bitangent from either
// end), or two candidates of equal area, differ only by that rounding, some 1e-15 relative
// over a few thousand faces; a candidate must beat the best so far by more than this to
// replace it, so ties go to the earlier candidate under both kernels alike.
constexpr double kAreaTie = 1e-12;

// The area `offer` and `consider` answer for a refused candidate (a valid one's is ≥ 0).
constexpr double kRefusedArea = -1.0;

// What "no index" reads as in a candidate's point indices (SharedEnd, the touching point).
constexpr size_t kNoPoint = static_cast<size_t>(-1);

// Valid candidates whose area ties the best's under kAreaTie, the best being kept (it came
// first): reported once per search as an equal_area_tie (thesis appendix A).
struct Tie {
  long count = 0;
  std::string first_origin;
};

// A second point the candidate shares by construction, with U (an end of U, or a corner it
// passes through) or with S (an end of S).
struct SharedEnd {
  size_t index = kNoPoint;             // in the candidate
  int component = -1, u_index = -1;    // on U, or −1
  long s_index = -1;                   // on S, or −1
};

// A bitangent's target: on the boundary (an end of U or of S), the walk towards it ends on
// its boundary edge, at it (the direction was made to reach it through the window holding
// it: exactly under the exact kernel, to rounding under the double kernel), so that end is
// replaced by the target itself and counted as shared, not compared with itself. A corner of
// U as the target (`through`): the curve passes through it, a point of U; it is put into the
// curve there and counted as shared with U likewise, so that nothing asks whether the curve
// meets U at it (an exact zero whose proof, under the exact kernel, runs through the whole
// chain of unfoldings).
template <Kernel K>
struct EndTarget {
  SurfacePoint<K> point;
  int component = -1, u_index = -1;  // on U
  long s_index = -1;                 // on S
  bool through = false;
};

template <Kernel K>
struct SearchContext {
  SearchContext(const Mesh<K>& mesh, const Polyline<K>& S, const WindowPropagation<K>& W,
                const typename K::FT& delta, const UpperBound<K>& U, int side, const CandidateOptions& options,
                DegeneracyLog& log, CandidateStats& stats);

  const Mesh<K>& mesh;
  const Polyline<K>& S;
  const WindowPropagation<K>& W;  // S's windows on the side up to δ (U's own)
  const typename K::FT& delta;
  const UpperBound<K>& U;
  const int side;
  const CandidateOptions& options;
  DegeneracyLog& log;
  CandidateStats& stats;

  const Region<K> region;
  std::vector<Polyline<K>> components;  // U as one polyline per component
  std::vector<std::map<int, std::vector<int>>> components_by_face;
  std::map<int, std::vector<int>> s_by_face;
  SourcePassages s_passages;
  // The region between S and a valid N lies in R, whose area on one side is δ·length(S) on a
  // developable surface, plus end caps of at most πδ²/2 each, and differs from that by a
  // factor 1 + O(κδ) on a curved one. A face-by-face sum above twice that bound has escaped
  // the region between the curves (the flood fill in double leaks where N runs within
  // rounding of S, e.g. out of S's end along S): that candidate is refused, not trusted.
  double region_area_bound = 0;

  std::optional<Candidate<K>> best;
  Tie tie;
  AreaCarry<K>* area_carry = nullptr;  // the apex group being sampled, or null
  // The last candidate offered was refused because a joint of S lies this far beyond δ from
  // it (mesh units, in double; misses_joint), or nullopt. `lowerings`: how many lowered
  // apexes (lowered_apex.h) the candidate being considered has been traced through.
  std::optional<double> missed_joint_by;
  int lowerings = 0;
};

// Validates c (touching U at its point `touch`, on U's component `skip_component` at its
// point `skip_index`; `end` a second shared point), measures it and keeps it when it is the
// best so far. Returns its area, kRefusedArea when it is refused.
template <Kernel K>
double offer(SearchContext<K>& ctx, Candidate<K> c, size_t touch, int skip_component, int skip_index,
             SharedEnd end = {});

// Puts a pass-through target into the curve (see EndTarget) and counts it as the curve's
// point shared with U (`touch`, the apex's index, moves past it).
template <Kernel K>
void share_through(const Mesh<K>& mesh, Polyline<K>& curve, const EndTarget<K>& T, size_t& touch, SharedEnd& end);

// Replaces the walk's last point by the target's when both lie on one boundary edge.
template <Kernel K>
bool snap_to(Polyline<K>& walked, const EndTarget<K>& T);

// The candidates through `at` in walking direction d from `face`. `ways`: 0 both ways from
// `at`; +1 only ahead (`at` starts N), −1 only behind (`at` ends it). Each direction twice:
// straightest through the vertices it meets, and bending towards S at each of them along the
// edge of its exit cone (the candidate ahead of `at` runs along U with S on its right, the one
// behind against it). `target_ahead`: the target ends the walk ahead of `at` (else the one
// behind). Returns the larger area of the valid variants, kRefusedArea when neither is valid.
template <Kernel K>
double consider(SearchContext<K>& ctx, const SurfacePoint<K>& at, int face, const Vec3<K>& d, const std::string& origin,
                int skip_component, int skip_index, int ways = 0, const EndTarget<K>* target = nullptr,
                bool target_ahead = true);

}  // namespace straightstrip::search
