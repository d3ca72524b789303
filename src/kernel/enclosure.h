// Double enclosures of exact values, for filtered predicates (docs/exactness.md §3.2; thesis
// appendix A): a sign of a short polynomial in exact coordinates is read off the polynomial
// evaluated on the coordinates' outward-rounded double enclosures whenever that excludes
// zero, so that no GMP value of the polynomial is made; only a sign it cannot decide is
// computed exactly.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

namespace straightstrip {

// [lo, hi] ∋ the value. Each operation's round-to-nearest results are widened by one ulp each
// side, which encloses the exact results (each errs by at most half an ulp); NaN (∞ − ∞) gives
// the whole line.
struct Enclosure {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();

  static Enclosure widened(double l, double h) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (std::isnan(l) || std::isnan(h)) return {};
    return {std::nextafter(l, -inf), std::nextafter(h, inf)};
  }
  friend Enclosure operator+(const Enclosure& a, const Enclosure& b) { return widened(a.lo + b.lo, a.hi + b.hi); }
  friend Enclosure operator-(const Enclosure& a, const Enclosure& b) { return widened(a.lo - b.hi, a.hi - b.lo); }
  friend Enclosure operator-(const Enclosure& a) { return {-a.hi, -a.lo}; }
  friend Enclosure operator*(const Enclosure& a, const Enclosure& b) {
    const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return widened(*std::min_element(p, p + 4), *std::max_element(p, p + 4));
  }
  // The sign when the enclosure excludes zero (or is the point 0); nullopt otherwise.
  std::optional<int> sign() const {
    if (lo > 0) return 1;
    if (hi < 0) return -1;
    if (lo == 0 && hi == 0) return 0;
    return std::nullopt;
  }
};

using Enclosure3 = std::array<Enclosure, 3>;

inline Enclosure3 operator-(const Enclosure3& a, const Enclosure3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Enclosure dot(const Enclosure3& a, const Enclosure3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Enclosure3 cross(const Enclosure3& a, const Enclosure3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace straightstrip
