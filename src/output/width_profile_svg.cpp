#include "output/width_profile_svg.h"

#include "output/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace straightstrip {
namespace {

using Sample = std::array<double, 2>;

constexpr double kMargin = 24;      // left and right margin, px
constexpr double kMinRowPx = 48;    // rows thinner than this get an exaggerated vertical scale
constexpr double kLabelPx = 18;     // label line above each row
constexpr double kGapPx = 14;       // gap below each row
// Widths are doubles: under the exact kernel a distance rounded once, under the double kernel
// one it decided to be ≤ δ within DoubleKernel::kRelativeZero (1e-10, relative). An overshoot
// below this is that rounding (the tilings here show up to 4e-15), not a violation, and is
// not drawn as one.
constexpr double kRounding = 1e-9;
// Whether a width (or a ratio to δ, with width 1) is beyond δ by more than that rounding.
bool beyond(double w, double width) { return w > width * (1 + kRounding); }
constexpr const char* kBlue = "#1f5fbf";
constexpr const char* kRed = "#d62020";

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v, const char* format = "%.2f") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

// Maximal runs of the profile that are all within δ or all beyond it; where the profile
// crosses w = δ the crossing point (linear interpolation) ends one run and starts the next.
struct Run {
  bool violation = false;
  std::vector<Sample> points;
};

std::vector<Run> split_runs(const std::vector<Sample>& samples, double width) {
  std::vector<Run> runs;
  for (const Sample& p : samples) {
    const bool bad = beyond(p[1], width);
    if (runs.empty()) {
      runs.push_back({bad, {p}});
    } else if (runs.back().violation == bad) {
      runs.back().points.push_back(p);
    } else {
      const Sample q = runs.back().points.back();
      const double t = (width - q[1]) / (p[1] - q[1]);
      const Sample crossing{q[0] + t * (p[0] - q[0]), width};
      runs.back().points.push_back(crossing);
      runs.push_back({bad, {crossing, p}});
    }
  }
  return runs;
}

std::string row_label(std::size_t index, const StripProfile& strip, double max_ratio, bool has_samples) {
  std::string label = "strip " + std::to_string(index) + ": inner curve " + std::to_string(strip.inner) + " → ";
  label += strip.outer >= 0 ? "outer " + std::to_string(strip.outer) : std::string("boundary");
  label += ", length " + num(strip.inner_length, "%.4g") + ", usage " + num(strip.usage);
  if (has_samples) {
    label += ", max w/δ " + num(max_ratio, "%.3f");
    if (beyond(max_ratio, 1)) label += "  (VIOLATION)";
  } else {
    label += strip.outer < 0 ? ", bounded by the mesh boundary (no profile)" : ", no samples";
  }
  return label;
}

}  // namespace

void write_width_profiles_svg(const std::string& path, const std::vector<StripProfile>& strips, double width,
                              const std::string& title, double width_px) {
  if (!(width > 0) || !std::isfinite(width))
    throw std::runtime_error("write_width_profiles_svg: width must be positive, writing " + path);
  width_px = std::max(width_px, 200.0);

  // One horizontal scale for all rows; vertical the same unless rows get too thin.
  double max_length = 0;
  for (const StripProfile& s : strips)
    if (std::isfinite(s.inner_length)) max_length = std::max(max_length, s.inner_length);
  if (!(max_length > 0)) max_length = 1;
  const double sx = (width_px - 2 * kMargin) / max_length;
  const double exaggeration = width * sx < kMinRowPx ? kMinRowPx / (width * sx) : 1.0;
  const double sy = sx * exaggeration;
  const double row_px = width * sy;

  std::ostringstream body;
  double y = 0;  // top of the next block, px

  // Title, caption and legend.
  y += 26;
  body << "<text x='" << kMargin << "' y='" << y << "' font-size='18' font-weight='bold'>" << escape(title)
       << "</text>\n";
  y += 20;
  std::string caption = "δ = " + num(width, "%.4g") + "; " + std::to_string(strips.size()) + (strips.size() == 1 ? " strip; " : " strips; ");
  caption += exaggeration > 1 ? "vertical scale ×" + num(exaggeration, "%.3g") + " (exaggerated for readability)"
                              : std::string("horizontal and vertical scales equal");
  body << "<text x='" << kMargin << "' y='" << y << "' font-size='12'>" << escape(caption) << "</text>\n";
  y += 20;
  {
    double x = kMargin;
    body << "<rect x='" << x << "' y='" << y - 10 << "' width='22' height='12' fill='#f3ead2' stroke='#8a7a55' "
         << "stroke-width='0.8'/>\n";
    x += 28;
    body << "<text x='" << x << "' y='" << y << "' font-size='12'>material piece, δ wide</text>\n";
    x += 150;
    body << "<line x1='" << x << "' y1='" << y - 4 << "' x2='" << x + 22 << "' y2='" << y - 4 << "' stroke='"
         << kBlue << "' stroke-width='1.8'/>\n";
    x += 28;
    body << "<text x='" << x << "' y='" << y << "' font-size='12'>w(s) ≤ δ</text>\n";
    x += 70;
    body << "<line x1='" << x << "' y1='" << y - 4 << "' x2='" << x + 22 << "' y2='" << y - 4 << "' stroke='"
         << kRed << "' stroke-width='1.8'/>\n";
    x += 28;
    body << "<text x='" << x << "' y='" << y << "' font-size='12'>w(s) &gt; δ (violation)</text>\n";
    x += 150;
    body << "<text x='" << x << "' y='" << y << "' font-size='12' fill='#555'>"
         << "s = arclength along the inner curve, left to right</text>\n";
  }
  y += 14;

  for (std::size_t i = 0; i < strips.size(); ++i) {
    const StripProfile& strip = strips[i];
    std::vector<Sample> samples;
    double max_w = 0;
    for (const Sample& p : strip.profile) {
      if (!std::isfinite(p[0]) || !std::isfinite(p[1])) continue;
      samples.push_back(p);
      max_w = std::max(max_w, p[1]);
    }
    const bool has_samples = !samples.empty();

    // Room above the rectangle for the part of the profile beyond δ (capped; the label
    // gives the true maximum).
    const double headroom = has_samples ? std::min((max_w - width) * sy, 0.6 * row_px + 12) : 0.0;
    const double over_px = std::max(0.0, headroom);

    y += kLabelPx;
    body << "<text x='" << kMargin << "' y='" << y - 5 << "' font-size='12'"
         << (has_samples && beyond(max_w, width) ? " fill='" + std::string(kRed) + "'" : std::string()) << ">"
         << escape(row_label(i, strip, max_w / width, has_samples)) << "</text>\n";
    y += over_px > 0 ? over_px + 6 : 0.0;  // a little air between label and overshoot
    const double top = y, bottom = y + row_px;
    const double length_px = std::max(0.0, std::isfinite(strip.inner_length) ? strip.inner_length * sx : 0.0);
    body << "<rect x='" << kMargin << "' y='" << num(top) << "' width='" << num(length_px) << "' height='"
         << num(row_px) << "' fill='#f3ead2' stroke='#8a7a55' stroke-width='0.8'/>\n";

    const double w_cap = width + over_px / sy;  // samples beyond this are drawn at the cap
    auto px = [&](const Sample& p) {
      const double w = std::clamp(p[1], 0.0, w_cap);
      return num(kMargin + p[0] * sx) + "," + num(bottom - w * sy);
    };
    for (const Run& run : split_runs(samples, width)) {
      const char* colour = run.violation ? kRed : kBlue;
      if (run.points.size() == 1) {
        const std::string xy = px(run.points[0]);
        const std::size_t comma = xy.find(',');
        body << "<circle cx='" << xy.substr(0, comma) << "' cy='" << xy.substr(comma + 1) << "' r='2.2' fill='"
             << colour << "'/>\n";
        continue;
      }
      body << "<polyline fill='none' stroke='" << colour << "' stroke-width='1.6' stroke-linejoin='round' points='";
      for (std::size_t k = 0; k < run.points.size(); ++k) body << (k ? " " : "") << px(run.points[k]);
      body << "'/>\n";
    }
    // Each violating sample also gets a red dot: a small overshoot is thinner than a pixel.
    for (const Sample& p : samples)
      if (beyond(p[1], width)) {
        const std::string xy = px(p);
        const std::size_t comma = xy.find(',');
        body << "<circle cx='" << xy.substr(0, comma) << "' cy='" << xy.substr(comma + 1) << "' r='2.6' fill='"
             << kRed << "'/>\n";
      }
    y = bottom + kGapPx;
  }
  y += 8;

  write_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version='1.0' encoding='UTF-8'?>\n"
        << "<svg xmlns='http://www.w3.org/2000/svg' width='" << num(width_px) << "' height='" << num(y)
        << "' viewBox='0 0 " << num(width_px) << " " << num(y) << "' font-family='sans-serif'>\n"
        << "<rect x='0' y='0' width='" << num(width_px) << "' height='" << num(y) << "' fill='white'/>\n"
        << body.str() << "</svg>\n";
  });
}

}  // namespace straightstrip
