// The straight strip tiling (thesis 3.2–3.4; docs/algorithm.md §4 and §6): from the source
// geodesic S, on each side in turn, propagate windows, trace the upper bound U, choose the valid
// candidate neighbour of largest enclosed area (candidates.h), make it the next source, and go
// on until R reaches the boundary everywhere on that side; the last strip is bounded by the
// boundary. Then the other side.
//
// Strips (docs/algorithm.md §6): one between each curve and the next one outward, or the
// boundary. A strip consumes δ · length(inner curve); usage = area / (δ · inner length); the
// material usage of the tiling is area(M) / (δ · Σ inner lengths) (S counts twice, once per
// side). The width profile samples, along the inner curve, the distance across the strip: at
// each point y of the outer curve, d(y, inner) from the inner curve's windows, placed at the
// arclength of its foot on the inner curve (linear windows only: a vertex window's sample is
// left out, its foot not being tracked; docs/algorithm.md §15).
//
// Severing (thesis 3.5; docs/algorithm.md §5), on unless switched off: when no valid candidate
// exists, the search is repeated admitting geodesic segments with one or both ends on the
// source. The chosen segment N, with the parts of the source it does not cut off, is the
// next source: a chain from boundary to boundary (SeveredChain::joints marks where N meets the
// source), written as that curve's several segments (docs/format.md). Its upper bound is the
// union of its segments' (windows.h: the strips of the segments meeting at a joint overlap).
// A strip's inner curve is the whole chain, so the parts shared with the previous curve
// count again in the material used, as a panel laid along them would.
//
// Failure: no valid candidate even so stops with TilingError naming the side, the curve and
// U's convex corners.
#pragma once

#include "candidates/candidates.h"
#include "kernel/degeneracy.h"
#include "mesh/mesh.h"
#include "tiling/severed_chain.h"
#include "upper_bound/upper_bound.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace straightstrip {

class TilingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <Kernel K>
struct TilingCurve {
  int id = 0;
  int parent = -1;  // −1: the initial source
  int side = 0;     // 0 for S, else ±1
  SeveredChain<K> curve;  // oriented along S; joints and level points only when severed
  double length = 0;
  std::string origin;  // how it was chosen (candidates.h)
};

struct TilingStrip {
  int inner = -1;
  int outer = -1;  // −1: bounded by the mesh boundary
  int side = 0;
  double area = 0;
  double inner_length = 0;
  double usage = 0;
  double max_width = 0;  // over the profile; 0 when it has no samples
  std::vector<std::array<double, 2>> width_profile;  // (s along the inner curve, w)
};

struct TilingStats {
  long windows = 0;
  long pseudo_sources = 0;
  long convex_corners = 0;
  long candidates_traced = 0;
  long candidates_valid = 0;
  long areas_summed = 0;   // candidate areas summed face by face
  long areas_carried = 0;  // ... and carried within butterfly windows (thesis Fig. 3.5)
  long butterfly_windows = 0;
  long severed_curves = 0;
  double seconds = 0;
  // The exact kernel's sign work (ExactReal's counters) on this side over all the runs that
  // made it, as the command counted it: a side run in another process or resumed from a
  // checkpoint is not in this process's counters. Zero under the double kernel.
  long exact_refined_signs = 0;
  long exact_field_zeros = 0;
  long exact_core_signs = 0;

  // Every field once, as f(name, member pointer), in the order checkpoint.cpp writes and reads
  // them; the tiling file's "stats" names them (docs/format.md, stats). A field added here is
  // checkpointed, summed over the sides and written with nothing else to change (but the
  // checkpoint's version: an older file has one number fewer).
  template <class F>
  static void fields(F&& f) {
    f("windows", &TilingStats::windows);
    f("pseudo_sources", &TilingStats::pseudo_sources);
    f("convex_corners", &TilingStats::convex_corners);
    f("candidates_traced", &TilingStats::candidates_traced);
    f("candidates_valid", &TilingStats::candidates_valid);
    f("areas_summed", &TilingStats::areas_summed);
    f("areas_carried", &TilingStats::areas_carried);
    f("butterfly_windows", &TilingStats::butterfly_windows);
    f("severed_curves", &TilingStats::severed_curves);
    f("exact_refined_signs", &TilingStats::exact_refined_signs);
    f("exact_field_zeros", &TilingStats::exact_field_zeros);
    f("exact_core_signs", &TilingStats::exact_core_signs);
    f("seconds", &TilingStats::seconds);
  }
  // Field by field: one side's counts added to another's (the tiling's are its sides' sums).
  TilingStats& operator+=(const TilingStats& other) {
    fields([&](const char*, auto member) { this->*member += other.*member; });
    return *this;
  }
};

template <Kernel K>
struct Tiling {
  std::vector<TilingCurve<K>> curves;
  std::vector<TilingStrip> strips;
  double material_usage = 0;
  TilingStats stats;
};

struct TilingOptions {
  CandidateOptions candidates;
  int max_strips_per_side = 10000;
  bool severing = true;  // thesis 3.5
  // With severing: when the thesis' candidates and their severed pieces give none, pieces
  // through points inside R (docs/algorithm.md §4.3; candidates/cross_pieces.h). Off by
  // default: on the 1K ladder subset it finishes few sides (docs/algorithm.md §4.3).
  bool fallback = false;
  // Called after each strip with (strips so far, an estimate of the total): for a progress line.
  std::function<void(int, int)> progress;
};

// About how many strips a tiling of width δ has, both sides together: the mesh's area over δ
// times S's length, plus one per side. The progress line's total, and what `tile --max-strips`
// compares before the work starts. A double, so that an absurd δ gives a large number, not an
// overflowed int.
double estimated_strips(double area, double delta, double source_length);

template <Kernel K>
Tiling<K> tile(const Mesh<K>& mesh, const SourceGeodesic<K>& source, const typename K::FT& delta, DegeneracyLog& log,
               const TilingOptions& options = {});

// Why a side stopped before it was finished (docs/format.md §2, partial tilings): the failure
// class, the message, the curve (side-local number) beyond which no next curve was found, and
// that curve's upper bound U when the failure came after U was traced.
template <Kernel K>
struct SideFailure {
  std::string failure_class;  // kFailureClasses below
  std::string message;
  int curve = 0;
  std::vector<std::vector<UpperBoundPoint<K>>> upper_bound;
};

// The failure classes (docs/algorithm.md §4.1): U closes off the boundary (a pocket that
// severed chains nearly enclose), every candidate refused for where its ends lie (the last
// curves near the boundary), any other refusal of every candidate, and the stages that throw.
namespace FailureClass {
inline constexpr const char* bound_closed = "bound_closed";
inline constexpr const char* ends_beyond_bound = "ends_beyond_bound";
inline constexpr const char* no_valid_candidate = "no_valid_candidate";
inline constexpr const char* exact_degenerate = "exact_degenerate";
inline constexpr const char* walk_failed = "walk_failed";
inline constexpr const char* unsupported_vertex = "unsupported_vertex";
inline constexpr const char* not_converging = "not_converging";
}  // namespace FailureClass

// One side of a tiling, finished or stopped after some of its strips. The two sides are
// independent given S (each grows outward from S alone), so they can be computed apart, in
// two processes, and a long run can stop after any strip and go on from there
// (checkpoint.h). Curves are numbered within the side: curve i (from 1) is the i-th out
// from S, its parent i − 1 (0: S); strips' inner and outer use those numbers.
template <Kernel K>
struct TilingSide {
  int side = 0;
  std::vector<TilingCurve<K>> curves;
  std::vector<TilingStrip> strips;
  TilingStats stats;  // seconds: spent on this side, over all the runs that made it
  DegeneracyLog log;  // what this side's stages recorded
  bool finished = false;
  std::optional<SideFailure<K>> failure;  // set when tile_side stopped it by throwing
};

// Strips on `state.side` (set by the caller) from where `state` stopped until the side is
// finished, calling `after_strip` (when set) after each strip, progress with this side's count.
template <Kernel K>
void tile_side(const Mesh<K>& mesh, const SourceGeodesic<K>& source, const typename K::FT& delta,
               TilingSide<K>& state, const TilingOptions& options,
               const std::function<void(const TilingSide<K>&)>& after_strip = {});

// The tiling from its two finished sides (+1, then −1), numbered as tile numbers them; their
// degeneracy records are appended to `log`. Throws TilingError when the strips' areas do not
// add up to the mesh's.
template <Kernel K>
Tiling<K> join_sides(const Mesh<K>& mesh, const SourceGeodesic<K>& source, const typename K::FT& delta,
                     const TilingSide<K>& left, const TilingSide<K>& right, DegeneracyLog& log);

// The curves and strips of both sides so far (finished or not), numbered as join_sides numbers
// them, for a partial tiling file: no area check, material_usage 0 (nothing to measure it by).
template <Kernel K>
Tiling<K> partial_tiling(const SourceGeodesic<K>& source, const TilingSide<K>& left, const TilingSide<K>& right);

// "curve 3 out from S on side -1", or "S on side 1": how messages name a side's curve.
std::string side_curve_name(int side, int curve);

}  // namespace straightstrip
