// The double kernel: IEEE doubles, fast, with every tolerance named and justified here and
// nowhere else (docs/exactness.md).
#pragma once

#include "kernel/input_number.h"
#include "kernel/kernel.h"

#include <cmath>
#include <optional>
#include <string_view>

namespace straightstrip {

struct DoubleKernel {
  using FT = double;
  using Rational = double;
  static constexpr std::string_view name = "double";
  static constexpr bool is_exact = false;

  // A value is taken as zero when |value| <= kRelativeZero * scale, where `scale` bounds
  // the magnitude of the terms that were summed to make it. Every such value in this code is
  // a short polynomial in input coordinates and in a direction that has been carried
  // through at most a few thousand edge unfoldings, each of which rotates it with a relative
  // rounding error of a few units in the last place (2^-52 ~ 2.2e-16). After 10^4 unfoldings
  // the accumulated relative error is below ~1e-11 with a wide margin, so 1e-10 separates
  // "exactly zero in the exact geometry" from "genuinely non-zero" on every mesh whose
  // features are not themselves smaller than 1e-10 of their size. Decisions this close to
  // zero are reported as degeneracies, where the two kernels may differ.
  static constexpr double kRelativeZero = 1e-10;

  static Rational rational_from_input(const InputNumber& in) { return in.nearest; }
  static Sign rational_sign(Rational q, double scale) { return sign(q, scale); }
  static double rational_to_double(Rational q) { return q; }
  static FT from_input(const InputNumber& in) { return in.nearest; }
  static FT from_rational(Rational q) { return q; }
  static FT from_double(double d) { return d; }  // its round-trip decimal reads back as d
  static FT from_int(long i) { return static_cast<double>(i); }
  static double to_double(FT a) { return a; }
  static double approx(FT a) { return a; }
  static Sign sign(FT a, double scale) {
    if (std::fabs(a) <= kRelativeZero * std::fabs(scale)) return Sign::zero;
    return a < 0 ? Sign::negative : Sign::positive;
  }
  static std::optional<Sign> sign_if_apart(FT a, double scale) { return sign(a, scale); }
  static bool same(FT a, FT b) { return a == b; }
  static FT sqrt(FT a) { return a <= 0 ? 0.0 : std::sqrt(a); }
  static FT sqrt_of_rational(Rational q) { return sqrt(q); }
};

static_assert(Kernel<DoubleKernel>);

}  // namespace straightstrip
