#include "kernel/exact_real.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace straightstrip {
namespace {

// A rational leaf of the lazy DAG whose filter interval comes straight from GMP: mpq_get_d
// truncates towards zero, so the value lies within one ulp of it on the far side. CGAL would
// otherwise get the interval by asking CORE to approximate the quotient, which cost more
// than the rest of a walk together.
struct RationalLeaf final : CGAL::Lazy_exact_nt_rep<CORE::Expr> {
  RationalLeaf(const CGAL::Interval_nt<false>& i, CORE::Expr&& e)
      : CGAL::Lazy_exact_nt_rep<CORE::Expr>(i, std::move(e)) {}
  void update_exact() const override {}
};

CGAL::Interval_nt<false> enclosing_interval(const mpq_class& q) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double d = q.get_d();
  if (!std::isfinite(d)) return CGAL::Interval_nt<false>(-inf, inf);
  if (sgn(q) >= 0) return CGAL::Interval_nt<false>(d, std::nextafter(d, inf));
  return CGAL::Interval_nt<false>(std::nextafter(d, -inf), d);
}

}  // namespace

ExactReal::Expr ExactReal::expr() const {
  if (!rational_) return e_;
  if (sgn(q_) == 0) return Expr(0);
  return Expr(new RationalLeaf(enclosing_interval(q_), CORE::Expr(CORE::BigRat(q_.get_mpq_t()))));
}

int ExactReal::sign() const {
  if (rational_) return sgn(q_);
  return static_cast<int>(CGAL::sign(e_));
}

double ExactReal::approx() const {
  if (rational_) return q_.get_d();
  return CGAL::to_double(e_.approx());
}

double ExactReal::to_double() const {
  if (rational_) return q_.get_d();
  // Interval filters widen along long chains of unfoldings (the wrapping effect of interval
  // arithmetic under repeated rotations), so the midpoint alone can be far off; refine
  // through CORE only then.
  const auto i = e_.approx();
  const double mid = CGAL::to_double(i);
  if (i.sup() - i.inf() <= 1e-15 * std::max(std::fabs(i.inf()), std::fabs(i.sup()))) return mid;
  return e_.exact().doubleValue();
}

ExactReal ExactReal::sqrt() const {
  if (sign() < 0) throw std::domain_error("square root of a negative number");
  return ExactReal(CGAL::sqrt(expr()));
}

ExactReal operator+(const ExactReal& a, const ExactReal& b) {
  if (a.rational_ && b.rational_) return ExactReal(mpq_class(a.q_ + b.q_));
  return ExactReal(a.expr() + b.expr());
}
ExactReal operator-(const ExactReal& a, const ExactReal& b) {
  if (a.rational_ && b.rational_) return ExactReal(mpq_class(a.q_ - b.q_));
  return ExactReal(a.expr() - b.expr());
}
ExactReal operator*(const ExactReal& a, const ExactReal& b) {
  if (a.rational_ && b.rational_) return ExactReal(mpq_class(a.q_ * b.q_));
  // 0 · anything is 0, and keeping it rational keeps later sums rational.
  if ((a.rational_ && a.q_ == 0) || (b.rational_ && b.q_ == 0)) return ExactReal(0);
  return ExactReal(a.expr() * b.expr());
}
ExactReal operator/(const ExactReal& a, const ExactReal& b) {
  if (b.sign() == 0) throw std::domain_error("division by zero");
  if (a.rational_ && b.rational_) return ExactReal(mpq_class(a.q_ / b.q_));
  if (a.rational_ && a.q_ == 0) return ExactReal(0);
  return ExactReal(a.expr() / b.expr());
}
ExactReal operator-(const ExactReal& a) {
  if (a.rational_) return ExactReal(mpq_class(-a.q_));
  return ExactReal(-a.e_);
}

}  // namespace straightstrip
