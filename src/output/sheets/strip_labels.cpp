// The strip naming rule of strip_labels.h (README, "Workshop"; thesis 3.2 order of growth).
#include "output/sheets/strip_labels.h"

#include <cmath>
#include <cstdio>

namespace straightstrip {

std::string strip_label(int side, int order) {
  std::string label(1, side > 0 ? 'A' : 'B');  // (not "A" + ...: GCC 12 warns, wrongly, -Wrestrict)
  return label + std::to_string(order);
}

std::string part_label(const std::string& strip, int part, int parts) {
  return parts <= 1 ? strip : strip + "." + std::to_string(part);
}

std::array<int, 3> strip_colour(int index) {
  // Hue steps of the golden ratio's fraction never repeat and keep consecutive strips apart;
  // saturation and value stay where the colours read on white and on a grey mesh.
  const double hue = std::fmod(0.13 + 0.6180339887498949 * index, 1.0) * 6;
  const double s = 0.65, v = 0.9;
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const std::array<std::array<double, 3>, 6> rgb{{{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}}};
  std::array<int, 3> out{};
  for (int k = 0; k < 3; ++k) out[k] = static_cast<int>(std::lround(255 * rgb[sector][k]));
  return out;
}

std::string hex_colour(const std::array<int, 3>& rgb) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buf;
}

}  // namespace straightstrip
