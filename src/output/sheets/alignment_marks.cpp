// The alignment marks of alignment_marks.h (thesis Fig. 1.1b: panels along their inner
// curves, neighbours sharing a curve).
#include "output/sheets/alignment_marks.h"

#include <cmath>

namespace straightstrip {
namespace {

// A mark's foot at an end of the other piece's inner curve is the clamp of the nearest-point
// search, not a foot: the curve is beyond that end there.
constexpr double kEndClearance = 1e-9;
// Straight-line distances are at most the geodesic ones that `check` holds to δ; beyond δ by
// more than rounding the mark is off the neighbouring piece.
constexpr double kRounding = 1e-9;

struct Placement {
  int part = -1;
  double x = 0, y = 0;
  bool inner_edge = true;
};

// The part of strip `strip` holding arclength s of its inner curve (its last part for an s
// rounded past the curve's end).
int part_at(const std::vector<PiecePart>& parts, int strip, double s) {
  int found = -1;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].strip != strip || s < parts[i].s0) continue;
    found = static_cast<int>(i);
    if (s <= parts[i].s1) break;
  }
  return found;
}

// Where the mark at arclength s of curve `c` falls on each strip that touches c.
std::vector<Placement> placements(const WorkshopTiling& tiling, const std::vector<PiecePart>& parts, int c, double s) {
  std::vector<Placement> out;
  const Xyz x = point_at(tiling.curves[c], s);
  for (size_t i = 0; i < tiling.strips.size(); ++i) {
    const WorkshopStrip& strip = tiling.strips[i];
    if (strip.inner == c) {
      const int p = part_at(parts, static_cast<int>(i), s);
      if (p < 0) return {};
      out.push_back({p, s - parts[p].s0, 0, true});
    } else if (strip.outer == c) {
      const WorkshopCurve& inner = tiling.curves[strip.inner];
      const CurveFoot foot = nearest_on_curve(inner, x);
      if (foot.s <= kEndClearance * inner.length || foot.s >= (1 - kEndClearance) * inner.length) return {};
      if (foot.distance > tiling.width * (1 + kRounding)) return {};
      const int p = part_at(parts, static_cast<int>(i), foot.s);
      if (p < 0) return {};
      out.push_back({p, foot.s - parts[p].s0, foot.distance, false});
    }
  }
  return out;
}

}  // namespace

long place_alignment_marks(const WorkshopTiling& tiling, std::vector<PiecePart>& parts, double every) {
  long pairs = 0;
  for (size_t c = 0; c < tiling.curves.size(); ++c) {
    const WorkshopCurve& curve = tiling.curves[c];
    if (curve.name.empty()) continue;  // the inner curve of no strip: no piece is laid along it
    for (long k = 1; static_cast<double>(k) * every < curve.length; ++k) {
      const std::vector<Placement> at = placements(tiling, parts, static_cast<int>(c), static_cast<double>(k) * every);
      if (at.size() != 2) continue;  // no neighbour across this curve here: no partner
      const std::string name = curve.name + ":" + std::to_string(k);
      const int m0 = static_cast<int>(parts[at[0].part].marks.size());
      const int m1 = static_cast<int>(parts[at[1].part].marks.size()) + (at[0].part == at[1].part ? 1 : 0);
      parts[at[0].part].marks.push_back({name, at[0].x, at[0].y, at[0].inner_edge, at[1].part, m1});
      parts[at[1].part].marks.push_back({name, at[1].x, at[1].y, at[1].inner_edge, at[0].part, m0});
      ++pairs;
    }
  }
  return pairs;
}

}  // namespace straightstrip
