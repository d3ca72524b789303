// The kernels (docs/exactness.md): exact input, canonical radicals, exact signs through every
// stage of ExactReal (rational, double interval, MPFR, CORE), and the Turn arithmetic.
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "kernel/turn.h"
#include "kernel/vector.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace straightstrip;
using K = ExactKernel;
using FT = ExactKernel::FT;

TEST_CASE("decimal text is read as the rational it denotes", "[kernel]") {
  CHECK(parse_decimal("0.1")->exact == mpq_class(1, 10));
  CHECK(parse_decimal("-1.25e-3")->exact == mpq_class(-1, 800));
  CHECK(parse_decimal("7")->exact == 7);
  CHECK(parse_decimal(".5")->exact == mpq_class(1, 2));
  CHECK(parse_decimal("0.1")->nearest == 0.1);
  for (const char* bad : {"nan", "inf", "-inf", "0x1p3", "1e", "1.2.3", "", "+", "1e99999"})
    CHECK_FALSE(parse_decimal(bad).has_value());
  CHECK(exact_text(mpq_class(3, 40)) == "0.075");
  CHECK(exact_text(mpq_class(-1, 3)) == "-1/3");
  CHECK(exact_text(mpq_class(12)) == "12");
}

TEST_CASE("rational arithmetic stays rational and exact", "[kernel]") {
  const FT a = K::from_rational(mpq_class(1, 10)), b = K::from_rational(mpq_class(2, 10));
  const FT c = a + b;
  REQUIRE(c.is_rational());
  CHECK(c.rational() == mpq_class(3, 10));
  CHECK(K::sign(c - K::from_rational(mpq_class(3, 10)), 0) == Sign::zero);
  // The double kernel cannot: 0.1 + 0.2 != 0.3 in binary.
  CHECK(DoubleKernel::from_rational(0.1) + 0.2 != 0.3);
}

TEST_CASE("square roots of rationals are canonical and shared", "[kernel]") {
  const FT r94 = K::sqrt_of_rational(mpq_class(9, 4));
  REQUIRE(r94.is_rational());
  CHECK(r94.rational() == mpq_class(3, 2));
  const std::size_t before = K::radical_count();
  const FT r8 = K::sqrt_of_rational(mpq_class(8));
  const FT r2 = K::sqrt_of_rational(mpq_class(2));
  const FT r_half = K::sqrt_of_rational(mpq_class(1, 2));
  CHECK_FALSE(r2.is_rational());
  CHECK(K::radical_count() <= before + 1);  // 8 = 2²·2 and 1/2 = 2/2² share the radical √2
  CHECK(K::sign(r8 - FT(2) * r2, 0) == Sign::zero);
  CHECK(K::sign(r_half * FT(2) - r2, 0) == Sign::zero);
  CHECK(K::sign(r2 * r2 - FT(2), 0) == Sign::zero);
  CHECK(K::sign(r2 - K::from_rational(mpq_class(14142, 10000)), 0) == Sign::positive);
}

TEST_CASE("a sign the double interval cannot decide is decided by MPFR, not CORE", "[kernel]") {
  // √2 − p/q with p/q the continued-fraction convergent 665857/470832: |difference| ≈ 1.6e-12,
  // then scaled by 1e-20 and pushed through a chain of rotations by 3-4-5 triangles and
  // their inverses, which widens the double interval far past the value.
  const FT r2 = K::sqrt_of_rational(mpq_class(2));
  FT x = (r2 - K::from_rational(mpq_class(665857, 470832))) * K::from_rational(mpq_class(mpz_class(1), mpz_class("100000000000000000000")));
  FT y = FT(0);
  const FT c = K::from_rational(mpq_class(3, 5)), s = K::from_rational(mpq_class(4, 5));
  for (int i = 0; i < 60; ++i) {
    const FT nx = c * x - s * y, ny = s * x + c * y;
    x = c * nx + s * ny;
    y = -s * nx + c * ny;
  }
  const long core_before = FT::core_signs();
  CHECK(K::sign(x, 0) == Sign::negative);  // √2 < 665857/470832
  CHECK(FT::core_signs() == core_before);
  // And the output conversion is accurate despite the wide filter.
  // 665857² − 2·470832² = 1, so √2 − 665857/470832 = −1 / (470832 (665857 + 470832 √2)),
  // which double arithmetic evaluates to full relative precision.
  const double expected = -1e-20 / (470832.0 * (665857.0 + 470832.0 * std::sqrt(2.0)));
  CHECK(K::to_double(x) == Approx(expected).epsilon(1e-9));
}

TEST_CASE("an enclosure MPFR narrowed decides later signs in double, and output is the nearest double",
          "[kernel]") {
  // (√3, 0) turned by 45° (cos = sin = √2/2) 200 times, a whole number of turns: exactly (√3, 0)
  // again. √3 and √2 are two radicals, so the values are expression nodes (one radical alone
  // would keep them in Q(√2), decided exactly without intervals). Each turn widens the double
  // intervals by up to √2 (the wrapping effect), so after 200 they say nothing, and the first
  // sign needs MPFR.
  const FT half_r2 = K::sqrt_of_rational(mpq_class(2)) / FT(2);
  const FT r3 = K::sqrt_of_rational(mpq_class(3));
  FT x = r3, y = FT(0);
  for (int i = 0; i < 200; ++i) {
    const FT nx = half_r2 * x - half_r2 * y, ny = half_r2 * x + half_r2 * y;
    x = nx;
    y = ny;
  }
  REQUIRE_FALSE(x.is_quadratic());
  const long refined = FT::refined_signs();
  CHECK(K::sign(x - K::from_rational(mpq_class(1, 2)), 0) == Sign::positive);
  CHECK(FT::refined_signs() == refined + 1);
  // x's enclosure is now an ulp or two wide, so a value made from it is decided in double.
  CHECK(K::sign(FT(3) * x - FT(2), 0) == Sign::positive);
  CHECK(FT::refined_signs() == refined + 1);
  // The nearest double, whatever was asked of the node before: √3's (std::sqrt is correctly
  // rounded), and exactly 0 (not a tiny or negative zero) for y.
  CHECK(K::to_double(x) == std::sqrt(3.0));
  CHECK(K::to_double(y) == 0.0);
  CHECK_FALSE(std::signbit(K::to_double(y)));
  const FT x45 = half_r2 * x - half_r2 * y;  // one more turn: √6/2, its nearest double std::sqrt(1.5)
  CHECK(K::to_double(x45) == std::sqrt(1.5));
}

TEST_CASE("values of one quadratic field Q(√r) stay a + b√r, and their signs are exact", "[kernel]") {
  // The unit direction of (1, 0.2, 0) is (5, 1, 0)/√26: a flat mesh walked along it keeps every
  // value in Q(√26). Products, quotients and sums stay there, and a sign is exact: a zero is
  // only ever a + b√r with a = b = 0, since r is not a square.
  const FT r26 = K::sqrt_of_rational(mpq_class(26));
  const FT u = FT(5) / r26, v = FT(1) / r26;  // 5√26/26, √26/26
  REQUIRE(u.is_quadratic());
  const FT one = u * u + v * v;
  REQUIRE(one.is_rational());
  CHECK(one.rational() == 1);
  const FT w = (FT(mpq_class(3, 7)) + u) / (FT(2) - v);
  REQUIRE(w.is_quadratic());
  CHECK(K::sign(w * (FT(2) - v) - FT(mpq_class(3, 7)) - u, 0) == Sign::zero);
  // a and b√r of opposite signs, |a| and |b|√r within 2^-200 of each other: decided by a²
  // against b²r, not by the double filter. 1/(x + y√26) for the convergent x/y of √26 close to
  // it: x = 51, y = 10 (51² − 26·10² = 1), so 51 − 10√26 = 1/(51 + 10√26) > 0.
  mpq_class x = 51, y = 10;
  for (int i = 0; i < 4; ++i) {  // (x + y√26)² is another solution of x² − 26y² = 1
    const mpq_class nx = x * x + 26 * y * y, ny = 2 * x * y;
    x = nx, y = ny;
  }
  const FT gap = FT(x) - FT(y) * r26;
  REQUIRE(gap.is_quadratic());
  CHECK(K::sign(gap, 0) == Sign::positive);
  CHECK(K::sign(-gap, 0) == Sign::negative);
  CHECK(K::to_double(gap) == Approx(1.0 / (K::to_double(FT(x)) * 2)).epsilon(1e-9));
  // Two radicals are two fields: their combination is an expression node.
  CHECK_FALSE((r26 + K::sqrt_of_rational(mpq_class(2))).is_quadratic());
}

TEST_CASE("the square root of a square of Q(√r) is taken in Q(√r)", "[kernel]") {
  // A squared distance between two points of Q(√26)³ along one line: 27 ± 2√26 = (√26 ± 1)².
  // Its root stays a + b√r (no expression node, so nothing built from it needs a proof), and
  // it is the non-negative one: √(27 − 2√26) = √26 − 1, not 1 − √26.
  const FT r26 = K::sqrt_of_rational(mpq_class(26));
  const long refined_before = FT::refined_signs();
  for (int s : {1, -1}) {
    const FT d = K::sqrt(FT(27) + FT(2 * s) * r26);
    REQUIRE(d.is_quadratic());
    CHECK(K::sign(d - r26 - FT(s), 0) == Sign::zero);
  }
  CHECK(FT::refined_signs() == refined_before);
  // 3 + √26 is not a square there (3² − 26 < 0): its root is a node.
  CHECK_FALSE(K::sqrt(FT(3) + r26).is_quadratic());
}

TEST_CASE("a zero behind the square root of a non-rational is decided in the tower of fields", "[kernel]") {
  // A squared distance 27 + 2√26 = (1 + √26)² made as an expression (through a second radical
  // that cancels, coprime to 26), so that its root is a node: the tower denests it, and
  // √(27 + 2√26) − 1 − √26 is proved zero without CORE.
  const FT r26 = K::sqrt_of_rational(mpq_class(26));
  const FT r3 = K::sqrt_of_rational(mpq_class(3));
  const FT d2 = FT(27) + FT(2) * ((r26 + r3) - r3);
  REQUIRE_FALSE(d2.is_quadratic());
  const FT d = K::sqrt(d2);
  REQUIRE_FALSE(d.is_quadratic());
  const long core_before = FT::core_signs(), field_before = FT::field_zeros();
  CHECK(K::sign(d - FT(1) - r26, 0) == Sign::zero);
  CHECK(FT::field_zeros() == field_before + 1);
  // A root outside the field (3 + √26 is not a square there: 3² − 26 < 0): a tower symbol t
  // with t² = 3 + √26 still proves t·t − (3 + √26) zero, and a non-zero difference is not
  // called zero.
  const FT e2 = FT(3) + r26, e = K::sqrt(e2);
  CHECK(K::sign(e * e - e2, 0) == Sign::zero);
  CHECK(FT::field_zeros() == field_before + 2);
  CHECK(K::sign(e * e - e2 + FT(mpq_class(1, 1000000)), 0) == Sign::positive);
  CHECK(FT::core_signs() == core_before);
}

TEST_CASE("an exact zero behind nested radicals is decided by CORE", "[kernel]") {
  const FT r2 = K::sqrt_of_rational(mpq_class(2));
  const FT r3 = K::sqrt_of_rational(mpq_class(3));
  // sqrt(5 + 2√6) = √2 + √3.
  const FT nested = K::sqrt(FT(5) + FT(2) * r2 * r3);
  CHECK(K::sign(nested - r2 - r3, 0) == Sign::zero);
  CHECK(K::sign(nested - r2 - r3 - K::from_rational(mpq_class(1, 1000000)), 0) == Sign::negative);
}

TEST_CASE("exact zeros among many radicals are decided in their multi-quadratic field, not by CORE", "[kernel]") {
  // Π √p_i − √(Π p_i) over the first sixteen primes: zero, with seventeen distinct radicals,
  // past what CORE's root bound can afford (2^17 times the leaves' bits).
  const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
  FT product = FT(1);
  mpz_class all = 1;
  for (int p : primes) {
    product = product * K::sqrt_of_rational(mpq_class(p));
    all *= p;
  }
  const FT whole = K::sqrt_of_rational(mpq_class(all));
  const long core_before = FT::core_signs(), field_before = FT::field_zeros();
  CHECK(K::sign(product - whole, 0) == Sign::zero);
  CHECK(FT::field_zeros() == field_before + 1);
  CHECK(FT::core_signs() == core_before);
  // A non-zero value of the same shape is not called zero: 2^-5000 apart, beyond every MPFR
  // precision tried, so the field proves it non-zero and CORE is left to give its sign.
  const FT tiny = K::from_rational(mpq_class(mpz_class(1), mpz_class(1) << 5000));
  CHECK(K::sign(product - whole + tiny, 0) == Sign::positive);
  // Radicands that share factors without being equal: √6·√10·√15 = 30, and
  // (√2 + √3)² = 5 + 2√6, with a denominator that is not rational: 1/(√3 − √2) = √3 + √2.
  const FT r2 = K::sqrt_of_rational(mpq_class(2)), r3 = K::sqrt_of_rational(mpq_class(3));
  const FT r6 = K::sqrt_of_rational(mpq_class(6)), r10 = K::sqrt_of_rational(mpq_class(10)),
           r15 = K::sqrt_of_rational(mpq_class(15));
  CHECK(K::sign(r6 * r10 * r15 - FT(30), 0) == Sign::zero);
  CHECK(K::sign((r2 + r3) * (r2 + r3) - FT(5) - FT(2) * r6, 0) == Sign::zero);
  CHECK(K::sign(FT(1) / (r3 - r2) - r3 - r2, 0) == Sign::zero);
  CHECK(K::sign(FT(1) / (r3 - r2) - r3 - r2 - tiny, 0) == Sign::negative);
}

TEMPLATE_TEST_CASE("turns add, subtract, halve and compare like angles", "[kernel]", DoubleKernel, ExactKernel) {
  using KK = TestType;
  using T = Turn<KK>;
  // 3-4-5 angle: cos 3/5, sin 4/5 (≈ 0.9273 rad), rational in both kernels.
  const T a{0, KK::from_rational(typename KK::Rational(3) / 5), KK::from_rational(typename KK::Rational(4) / 5)};
  T sum = T::zero();
  for (int i = 0; i < 7; ++i) sum = sum + a;  // ≈ 6.491 rad: past one full turn
  CHECK(sum.half_turns == 2);
  CHECK(sum.approx_radians() == Approx(7 * std::atan2(4.0, 3.0)).epsilon(1e-12));
  CHECK(compare(sum, T::full()) == Sign::positive);
  const T back = sum - a - a - a - a - a - a;
  CHECK(compare(back, a) == Sign::zero);
  const T h = half_of(sum);
  CHECK(h.approx_radians() == Approx(3.5 * std::atan2(4.0, 3.0)).epsilon(1e-12));
  CHECK(compare(h + h, sum) == Sign::zero);
}

TEST_CASE("a very deep expression is built, decided and destroyed without exhausting the stack", "[kernel]") {
  const FT r2 = K::sqrt_of_rational(mpq_class(2));
  FT x = r2;
  for (int i = 0; i < 1000000; ++i) x = x + r2;  // (10^6 + 1)·√2, a million nodes deep
  CHECK(K::sign(x, 0) == Sign::positive);         // decided by the double interval
  CHECK(K::to_double(x) == Approx(1000001 * std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("a radical of a radicand beyond the double range keeps an enclosing interval", "[kernel]") {
  // 2^2000 + 1 is not a square; its root lies between 2^1000 and 2^1000 + 1. Such radicands
  // arise from long exact rationals (an exact segment's squared length, numerator times
  // denominator); their filter interval once excluded the value and decided a sign wrongly.
  mpz_class big = 1;
  big <<= 2000;
  const FT r = K::sqrt_of_rational(mpq_class(big + 1));
  REQUIRE_FALSE(r.is_rational());
  mpz_class root = 1;
  root <<= 1000;
  CHECK(K::sign(r - K::from_rational(mpq_class(root)), 0) == Sign::positive);
  CHECK(K::sign(r - K::from_rational(mpq_class(root + 1)), 0) == Sign::negative);
  CHECK(K::sign(K::from_rational(mpq_class(1, 10)) - r, 0) == Sign::negative);
}

TEST_CASE("K::same sees one value by construction and never decides a sign", "[kernel]") {
  const FT r2 = K::sqrt_of_rational(mpq_class(2)), r3 = K::sqrt_of_rational(mpq_class(3));
  const FT x = r2 * r3 + FT(1);
  const FT copy = x;
  CHECK(K::same(x, copy));                                    // one expression, copied
  CHECK(K::same(FT(mpq_class(1, 3)), FT(2) / FT(6)));  // equal rationals
  CHECK_FALSE(K::same(FT(mpq_class(1, 3)), FT(mpq_class(1, 4))));
  // Equal, but two expressions: `same` says nothing, and the sign is left to decide it.
  const FT other = K::sqrt_of_rational(mpq_class(6)) + FT(1);
  CHECK_FALSE(K::same(x, other));
  CHECK(K::sign(x - other, 0) == Sign::zero);
  CHECK_FALSE(K::same(x, FT(1)));
  CHECK(DoubleKernel::same(0.5, 0.5));
  CHECK_FALSE(DoubleKernel::same(0.5, std::nextafter(0.5, 1.0)));
}

TEST_CASE("K::sign_if_apart decides only what needs no zero proof", "[kernel]") {
  const FT r2 = K::sqrt_of_rational(mpq_class(2)), r3 = K::sqrt_of_rational(mpq_class(3));
  const FT r6 = K::sqrt_of_rational(mpq_class(6));
  CHECK(K::sign_if_apart(r2 - r3, 0) == Sign::negative);
  CHECK(K::sign_if_apart(FT(mpq_class(1, 3)) - FT(mpq_class(1, 3)), 0) == Sign::zero);  // rational: exact
  // Zero, but as an expression: only the field's proof can say so, and it is not asked.
  const long field_before = FT::field_zeros();
  CHECK_FALSE(K::sign_if_apart(r2 * r3 - r6, 0).has_value());
  CHECK(FT::field_zeros() == field_before);
  // Apart by 2^-400: separated at 512 bits, no proof needed either.
  const FT tiny = K::from_rational(mpq_class(mpz_class(1), mpz_class(1) << 400));
  CHECK(K::sign_if_apart(r2 * r3 - r6 + tiny, 0) == Sign::positive);
  // The double kernel decides every sign as sign() does, its tolerance included.
  CHECK(DoubleKernel::sign_if_apart(1e-20, 1.0) == Sign::zero);
  CHECK(DoubleKernel::sign_if_apart(-0.5, 1.0) == Sign::negative);
}

TEST_CASE("a zero vector is decided as signs, not from an approximate norm", "[kernel]") {
  const FT r2 = K::sqrt_of_rational(mpq_class(2)), r3 = K::sqrt_of_rational(mpq_class(3));
  const FT r6 = K::sqrt_of_rational(mpq_class(6));
  // Zero in every coordinate, but as expressions whose enclosures straddle 0.
  const Vec3<K> zero{r2 * r3 - r6, r2 * r2 - FT(2), FT(0)};
  CHECK(is_zero_vector<K>(zero));
  // 2^-1100 is below the smallest double: its approximation, and so approx_norm(), is 0.
  const FT below_doubles = K::from_rational(mpq_class(mpz_class(1), mpz_class(1) << 1100));
  const Vec3<K> tiny{FT(0), below_doubles, FT(0)};
  CHECK(tiny.approx_norm() == 0);
  CHECK_FALSE(is_zero_vector<K>(tiny));
  CHECK_FALSE(is_zero_vector<K>(Vec3<K>{FT(0), r2 * r3 - r6 + below_doubles, FT(0)}));
  // The double kernel: exactly zero coordinates only, no tolerance (1e-200 squared underflows).
  CHECK(is_zero_vector<DoubleKernel>(Vec3<DoubleKernel>{0.0, -0.0, 0.0}));
  const Vec3<DoubleKernel> small{1e-200, 0.0, 0.0};
  CHECK(small.approx_norm() == 0);
  CHECK_FALSE(is_zero_vector<DoubleKernel>(small));
}

TEST_CASE("an expression written to an ExactRealTable is rebuilt as the same expression", "[kernel][checkpoint]") {
  // x = √2·(1/3) + 5/(7 − √3) and y = x·x − √2, with x shared by y: the table lists x's nodes
  // once; read back, x is x and y − x·x + √2 is exactly zero, and writing the rebuilt values
  // gives the same table (the same expressions, node for node).
  const FT r2 = K::sqrt_of_rational(2), r3 = K::sqrt_of_rational(3);
  const FT x = r2 * FT(mpq_class(1, 3)) + FT(5) / (FT(7) - r3);
  const FT y = x * x - r2;
  ExactRealTable out;
  const std::size_t ix = out.add(x), iy = out.add(y), iq = out.add(FT(mpq_class(-4, 9)));
  const std::size_t entries = out.lines().size();
  CHECK(out.add(x) == ix);  // already there: nothing added
  CHECK(out.lines().size() == entries);
  ExactRealTable in;
  auto radical = [](const mpz_class& r) { return K::sqrt_of_rational(mpq_class(r)); };
  for (const std::string& line : out.lines()) in.read(line, radical);
  REQUIRE(in.size() == entries);
  const FT& x2 = in.value(ix);
  const FT& y2 = in.value(iy);
  CHECK(K::sign(x2 - x, 1.0) == Sign::zero);
  CHECK(K::sign(y2 - x2 * x2 + K::sqrt_of_rational(2), 1.0) == Sign::zero);
  CHECK(in.value(iq).is_rational());
  CHECK(in.value(iq).rational() == mpq_class(-4, 9));
  ExactRealTable again;
  again.add(x2);
  again.add(y2);
  again.add(in.value(iq));
  CHECK(again.lines() == out.lines());
  // Malformed entries are refused, naming the line.
  for (const std::string bad : {"+ 0", "* 0 99", "x 1", "q 1/0x", "r -2", "s"})
    CHECK_THROWS_AS(in.read(bad, radical), std::invalid_argument);
}
