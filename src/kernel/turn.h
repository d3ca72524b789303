// Exact angles without trigonometry: an angle φ ≥ 0 is kept as a count of half turns and a
// unit complex number z with arg z in [0, π), φ = half_turns·π + arg z. Sums, differences,
// halving and comparison then need only field operations, signs and square roots, so total
// angles Θ(v), the exit cones of quasi-geodesics (docs/algorithm.md §1; thesis Fig. 3.3) and the
// Polthier–Schmies rule θl = θr are decided exactly by the exact kernel.
#pragma once

#include "kernel/kernel.h"

#include <cmath>

namespace straightstrip {

template <Kernel K>
struct Turn {
  using FT = typename K::FT;
  long half_turns = 0;
  FT c{1}, s{0};  // cos and sin of the part in [0, π): s > 0, or s == 0 and c > 0

  static Turn zero() { return {}; }
  static Turn half() { return Turn{1, FT(1), FT(0)}; }
  static Turn full() { return Turn{2, FT(1), FT(0)}; }

  double approx_radians() const;
};

namespace turn_detail {
// Unit complex numbers have components of magnitude at most 1; products of a few of them
// stay at that scale, which is the tolerance scale the double kernel needs.
constexpr double kUnitScale = 1.0;

// Does the unit complex (c, s) have its argument in [π, 2π)?
template <Kernel K>
bool in_lower_half(const typename K::FT& c, const typename K::FT& s) {
  const Sign ss = K::sign(s, kUnitScale);
  return ss == Sign::negative || (ss == Sign::zero && K::sign(c, kUnitScale) == Sign::negative);
}
}  // namespace turn_detail

template <Kernel K>
Turn<K> operator+(const Turn<K>& a, const Turn<K>& b) {
  using FT = typename K::FT;
  FT c = a.c * b.c - a.s * b.s;
  FT s = a.c * b.s + a.s * b.c;
  long h = a.half_turns + b.half_turns;
  if (turn_detail::in_lower_half<K>(c, s)) {
    c = -c;
    s = -s;
    ++h;
  }
  return Turn<K>{h, c, s};
}

// a − b, for a ≥ b.
template <Kernel K>
Turn<K> operator-(const Turn<K>& a, const Turn<K>& b) {
  using FT = typename K::FT;
  FT c = a.c * b.c + a.s * b.s;
  FT s = a.s * b.c - a.c * b.s;
  long h = a.half_turns - b.half_turns;
  if (turn_detail::in_lower_half<K>(c, s)) {
    c = -c;
    s = -s;
    --h;
  }
  return Turn<K>{h, c, s};
}

template <Kernel K>
Sign compare(const Turn<K>& a, const Turn<K>& b) {
  if (a.half_turns != b.half_turns) return a.half_turns < b.half_turns ? Sign::negative : Sign::positive;
  // Both arguments lie in [0, π): arg a < arg b exactly when a × b > 0.
  return -K::sign(a.c * b.s - a.s * b.c, turn_detail::kUnitScale);
}

// φ / 2. Needs square roots of non-rational numbers: the one nested radical in this code.
template <Kernel K>
Turn<K> half_of(const Turn<K>& a) {
  using FT = typename K::FT;
  const FT ch = K::sqrt((FT(1) + a.c) / FT(2));  // cos(arg/2) >= 0 since arg/2 in [0, π/2)
  const FT sh = K::sqrt((FT(1) - a.c) / FT(2));  // sin(arg/2) >= 0
  if (a.half_turns % 2 == 0) return Turn<K>{a.half_turns / 2, ch, sh};
  // (2m+1)π/2 + arg/2 = mπ + (π/2 + arg/2): multiply by i.
  return Turn<K>{a.half_turns / 2, -sh, ch};
}

template <Kernel K>
double Turn<K>::approx_radians() const {
  constexpr double kPi = 3.14159265358979323846;
  double arg = std::atan2(K::to_double(s), K::to_double(c));
  if (arg < 0) arg = 0;  // rounding of an argument that is exactly 0
  return static_cast<double>(half_turns) * kPi + arg;
}

}  // namespace straightstrip
