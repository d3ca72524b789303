// The pieces of pieces.h: one part per segment of a strip's inner curve (thesis 3.5), each a
// δ-wide rectangle along it with the trim line w(s) of the strip's width profile (thesis
// Fig. 1.1b; docs/algorithm.md §15).
#include "output/sheets/pieces.h"

#include "output/sheets/strip_labels.h"

#include <algorithm>
#include <cmath>

namespace straightstrip {
namespace {

double along(const Xyz& from, const Xyz& to, const Xyz& unit) {
  return (to[0] - from[0]) * unit[0] + (to[1] - from[1]) * unit[1] + (to[2] - from[2]) * unit[2];
}

Xyz unit_from(const Xyz& a, const Xyz& b) {
  Xyz d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (n > 0)
    for (double& c : d) c /= n;
  return d;
}

// The first point of the polyline at least `reach` from its end along it, for a tangent that
// one short segment next to the boundary does not tilt.
Xyz tangent_at_end(const std::vector<Xyz>& pts, bool at_start, double reach) {
  const Xyz end = at_start ? pts.front() : pts.back();
  Xyz other = end;
  for (size_t k = 1; k < pts.size(); ++k) {
    other = at_start ? pts[k] : pts[pts.size() - 1 - k];
    if (std::hypot(other[0] - end[0], other[1] - end[1], other[2] - end[2]) >= reach) break;
  }
  return unit_from(other, end);  // pointing out of the curve
}

// w at s by linear interpolation of the profile (s within its range).
double profile_at(const std::vector<std::array<double, 2>>& profile, double s) {
  const auto it = std::lower_bound(profile.begin(), profile.end(), std::array<double, 2>{s, -1.0});
  if (it == profile.begin()) return it->at(1);
  if (it == profile.end()) return profile.back()[1];
  const auto& a = *(it - 1);
  const auto& b = *it;
  return b[0] > a[0] ? a[1] + (b[1] - a[1]) * (s - a[0]) / (b[0] - a[0]) : b[1];
}

std::vector<std::array<double, 2>> trim_line(const std::vector<std::array<double, 2>>& profile, double s0, double s1) {
  std::vector<std::array<double, 2>> out;
  if (profile.empty()) return out;
  const double lo = std::max(s0, profile.front()[0]), hi = std::min(s1, profile.back()[0]);
  if (lo > hi) return out;
  out.push_back({lo - s0, profile_at(profile, lo)});
  for (const auto& p : profile)
    if (p[0] > lo && p[0] < hi) out.push_back({p[0] - s0, p[1]});
  if (hi > lo) out.push_back({hi - s0, profile_at(profile, hi)});
  return out;
}

}  // namespace

std::array<double, 2> end_allowance(const WorkshopTiling& tiling, int strip) {
  const WorkshopStrip& s = tiling.strips[strip];
  if (s.outer < 0) return {0, 0};
  const WorkshopCurve& inner = tiling.curves[s.inner];
  const WorkshopCurve& outer = tiling.curves[s.outer];
  const Xyz t0 = tangent_at_end(inner.points.front(), true, tiling.width);
  const Xyz t1 = tangent_at_end(inner.points.back(), false, tiling.width);
  return {std::max(0.0, along(inner.points.front().front(), outer.points.front().front(), t0)),
          std::max(0.0, along(inner.points.back().back(), outer.points.back().back(), t1))};
}

std::vector<PiecePart> cut_pieces(const WorkshopTiling& tiling) {
  std::vector<PiecePart> parts;
  for (size_t i = 0; i < tiling.strips.size(); ++i) {
    const WorkshopStrip& strip = tiling.strips[i];
    const WorkshopCurve& inner = tiling.curves[strip.inner];
    const std::array<double, 2> allowance = end_allowance(tiling, static_cast<int>(i));
    const int n = static_cast<int>(inner.points.size());
    for (int k = 0; k < n; ++k) {
      PiecePart p;
      p.strip = static_cast<int>(i);
      p.part = k + 1;
      p.parts = n;
      p.label = part_label(strip.label, k + 1, n);
      p.s0 = inner.arclength[k].front();
      p.s1 = inner.arclength[k].back();
      p.before = k == 0 ? allowance[0] : 0;
      p.after = k + 1 == n ? allowance[1] : 0;
      p.trim = trim_line(strip.profile, p.s0, p.s1);
      parts.push_back(std::move(p));
    }
  }
  return parts;
}

}  // namespace straightstrip
