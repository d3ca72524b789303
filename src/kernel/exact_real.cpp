#include "kernel/exact_real.h"

#include <stdexcept>

namespace straightstrip {

ExactReal::Expr ExactReal::expr() const {
  if (!rational_) return e_;
  return Expr(CORE::Expr(CORE::BigRat(q_.get_mpq_t())));
}

int ExactReal::sign() const {
  if (rational_) return sgn(q_);
  return static_cast<int>(CGAL::sign(e_));
}

double ExactReal::to_double() const {
  if (rational_) return q_.get_d();
  // The filter interval's midpoint, never a refinement: CGAL::to_double would evaluate the
  // CORE expression whenever the interval is relatively wide (a coordinate near zero), and
  // doubles are only wanted for output and for the double kernel's tolerance scales.
  return CGAL::to_double(e_.approx());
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
