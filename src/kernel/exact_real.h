// ExactReal: the exact kernel's number — a GMP rational while the value is rational, a CORE
// expression (behind CGAL's interval-filtered lazy evaluation) once a square root that is
// not rational has entered it (design card; ALGORITHM.md §7; thesis appendix A).
//
// Why two representations. CORE decides the sign of an expression from a root bound that it
// derives from the expression's shape, not its value. Along a walk every crossing point is
// a rational function of the previous one, so that bound doubles in bit length per crossing
// even when the true value is a small rational: an exact zero test 40 faces down a flat grid
// did not finish. GMP rationals are reduced after every operation, so their size is the
// value's own; on flat meshes (and wherever unfolding stays rational) no CORE expression is
// ever built.
#pragma once

#include <CGAL/CORE_Expr.h>
#include <CGAL/Lazy_exact_nt.h>
#include <gmpxx.h>

namespace straightstrip {

class ExactReal {
 public:
  using Expr = CGAL::Lazy_exact_nt<CORE::Expr>;

  ExactReal() : rational_(true) {}
  ExactReal(int i) : rational_(true), q_(i) {}  // NOLINT: numeric literal conversions
  explicit ExactReal(const mpq_class& q) : rational_(true), q_(q) {}
  explicit ExactReal(const Expr& e) : rational_(false), e_(e) {}

  bool is_rational() const { return rational_; }
  const mpq_class& rational() const { return q_; }  // only when is_rational()
  Expr expr() const;                                // any value, as an expression
  int sign() const;                                 // exact
  double to_double() const;  // for output: within a few ulps (refines the filter if need be)
  double approx() const;     // for tolerance scales: the filter's midpoint, never refined
  ExactReal sqrt() const;                           // of a non-negative value

  friend ExactReal operator+(const ExactReal& a, const ExactReal& b);
  friend ExactReal operator-(const ExactReal& a, const ExactReal& b);
  friend ExactReal operator*(const ExactReal& a, const ExactReal& b);
  friend ExactReal operator/(const ExactReal& a, const ExactReal& b);
  friend ExactReal operator-(const ExactReal& a);
  ExactReal& operator+=(const ExactReal& b) { return *this = *this + b; }
  ExactReal& operator-=(const ExactReal& b) { return *this = *this - b; }
  ExactReal& operator*=(const ExactReal& b) { return *this = *this * b; }

 private:
  bool rational_;
  mpq_class q_;
  Expr e_;
};

}  // namespace straightstrip
