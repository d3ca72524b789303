// The Kernel concept: the one parameter of every geometric template (docs/exactness.md;
// thesis appendix A on why the arithmetic matters).
//
// A kernel supplies a field number type `FT` with a square root, conversions from the exact
// input rationals, and a three-way sign. Algorithms never compare numbers directly: they ask
// `K::sign(value, scale)`, so that the degenerate answer (`Sign::zero`) is decided in one
// place — exactly by the exact kernel, within a named tolerance by the double kernel — and
// the algorithm handles it as its own branch.
//
// Concept, informally:
//   K::FT                          field type: + - * / and unary -, copyable
//   K::Rational                    where input-derived quantities (squared lengths, face
//                                  normals' squared norms) are computed before any radical:
//                                  mpq_class for the exact kernel, double for the double one
//   K::rational_from_input(in)     an input coordinate as a Rational
//   K::rational_sign(q, scale), K::rational_to_double(q)
//   K::name, K::is_exact           "double" / "exact"; whether sign() is exact
//   K::from_input(InputNumber)     an input coordinate (exact rational or nearest double)
//   K::from_rational(Rational)     a Rational as an FT
//   K::from_double(double)         a double computed by the algorithm (a sampled direction's
//                                  scale, a reach) as an FT: the rational of its 17-digit
//                                  decimal (round_trip_text), which reads back as the same
//                                  double, so both kernels start from one number
//   K::from_int(long)
//   K::to_double(FT)               for output (a few ulps from the value)
//   K::approx(FT)                  for tolerance scales only (cheap, possibly coarse)
//   K::sign(FT, scale)             sign of a value whose terms have magnitude <= scale
//   K::sign_if_apart(FT, scale)    std::optional<Sign>: the sign when it is decided without
//                                  proving a zero (the exact kernel: the value is apart from
//                                  zero at 512 bits; the double kernel: always, as sign()),
//                                  nullopt when only sign()'s zero proof would decide. For
//                                  conjunctions: a cheap "apart" in any term settles them
//   K::same(FT, FT)                true only when the two are one value by construction (one
//                                  copied expression, equal rationals or equal doubles);
//                                  false says nothing. Never a sign decision: it lets an
//                                  algorithm see a zero it made without paying to prove it
//   K::sqrt(FT)                    square root of a non-negative FT
//   K::sqrt_of_rational(Rational)  square root of a non-negative Rational; the exact
//                                  kernel returns a rational when there is one and shares
//                                  one radical per square-free part (see exact_kernel.h)
#pragma once

#include <concepts>
#include <optional>
#include <stdexcept>
#include <string_view>

namespace straightstrip {

// An input coordinate (input_number.h). Only named here: the concept takes it by reference, and
// the kernels that read it include its header, so that generic code does not pull in GMP.
struct InputNumber;

enum class Sign : int { negative = -1, zero = 0, positive = 1 };

// An exact kernel that cannot decide a sign within its budget throws this rather than guess
// or hang: deciding that a value is exactly zero costs time exponential in the number of
// distinct square roots it involves (thesis appendix A's degeneracies, met at a symmetric
// configuration deep inside a long walk). Callers add where it happened.
class UndecidableSign : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline Sign operator-(Sign s) { return static_cast<Sign>(-static_cast<int>(s)); }
inline Sign operator*(Sign a, Sign b) {
  return static_cast<Sign>(static_cast<int>(a) * static_cast<int>(b));
}
inline int to_int(Sign s) { return static_cast<int>(s); }

template <class K>
concept Kernel = requires(const typename K::FT& a, const typename K::FT& b,
                          const typename K::Rational& q, const InputNumber& in, double scale,
                          long i) {
  { K::rational_from_input(in) } -> std::same_as<typename K::Rational>;
  { K::rational_sign(q, scale) } -> std::same_as<Sign>;
  { K::rational_to_double(q) } -> std::same_as<double>;
  { K::name } -> std::convertible_to<std::string_view>;
  { K::is_exact } -> std::convertible_to<bool>;
  { K::from_input(in) } -> std::same_as<typename K::FT>;
  { K::from_rational(q) } -> std::same_as<typename K::FT>;
  { K::from_double(scale) } -> std::same_as<typename K::FT>;
  { K::from_int(i) } -> std::same_as<typename K::FT>;
  { K::to_double(a) } -> std::same_as<double>;
  { K::approx(a) } -> std::same_as<double>;
  { K::sign(a, scale) } -> std::same_as<Sign>;
  { K::sign_if_apart(a, scale) } -> std::same_as<std::optional<Sign>>;
  { K::same(a, b) } -> std::same_as<bool>;
  { K::sqrt(a) } -> std::same_as<typename K::FT>;
  { K::sqrt_of_rational(q) } -> std::same_as<typename K::FT>;
  { a + b } -> std::convertible_to<typename K::FT>;
  { a - b } -> std::convertible_to<typename K::FT>;
  { a * b } -> std::convertible_to<typename K::FT>;
  { a / b } -> std::convertible_to<typename K::FT>;
  { -a } -> std::convertible_to<typename K::FT>;
};

// Conveniences written once over the concept.
template <Kernel K>
Sign compare(const typename K::FT& a, const typename K::FT& b, double scale) {
  return K::sign(a - b, scale);
}

template <Kernel K>
typename K::FT abs_value(const typename K::FT& a, double scale) {
  return K::sign(a, scale) == Sign::negative ? typename K::FT(-a) : a;
}

}  // namespace straightstrip
