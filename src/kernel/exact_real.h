// ExactReal: the exact kernel's number — a GMP rational while the value is rational, and
// otherwise an expression DAG over rationals with +, −, ×, ÷ and √ (docs/exactness.md;
// thesis appendix A).
//
// How a sign is decided, cheapest first:
//  1. a rational: GMP, exactly;
//  2. the node's double interval (outward rounded, computed when the node is made, and
//     narrowed to the MPFR enclosure whenever step 3 encloses the node);
//  3. MPFR intervals of the whole DAG at 128, 256 and 512 bits;
//  3½. what those leave is almost surely zero: a DAG without nested square roots is
//     expanded in the multi-quadratic field of its radicals, where zero is decided in
//     polynomial time (exact_real.cpp says why that is exact); other DAGs go on to MPFR at
//     1024 ... 4096 bits;
//  4. CORE::Expr, whose root bounds decide exact zeros.
// Why not CGAL's Lazy_exact_nt<CORE::Expr> alone. Along a walk every value is carried
// through a chain of rotations; interval arithmetic then widens geometrically (the wrapping
// effect: a 180-face walk left intervals 1e-4 wide around values of size 1), and CORE's own
// bound arithmetic overflows on DAGs that deep ("extLong NaN" warnings), so its answers there
// cannot be trusted. MPFR intervals need only ~2 bits more per rotation, so step 3 decides
// every non-zero sign of a long walk in a few hundred bits; step 4 is left with true zeros,
// which occur at symmetric configurations whose expressions are shallow.
// GMP rationals are reduced after every operation, so on flat meshes (and wherever unfolding
// stays rational) no DAG is built at all. Nor is one where the values lie in one quadratic
// field Q(√r): a flat mesh walked in a direction of irrational length (the unit direction of
// (1, 0.2, 0) is (5, 1, 0)/√26) keeps every value as a + b·√r with GMP rationals a and b, whose
// sign is exact without intervals (a and b·√r of opposite signs compare as a² against b²·r,
// never equal since r is not a square). Only values combining two different radicals, or a
// root of a non-rational, become expression nodes.
#pragma once

#include "kernel/enclosure.h"

#include <gmpxx.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace straightstrip {

namespace exact_detail {
struct Node;
}

class ExactReal {
 public:
  ExactReal() = default;
  ExactReal(int i) : q_(i) {}  // NOLINT: implicit, like a numeric literal
  explicit ExactReal(const mpq_class& q) : q_(q) {}
  explicit ExactReal(mpq_class&& q) : q_(std::move(q)) {}

  bool is_rational() const { return node_ == nullptr && root_ == nullptr; }
  const mpq_class& rational() const { return q(); }  // only when is_rational()
  // Whether the value is held as a + b·√r (rationals a, b ≠ 0, one shared radical √r), with
  // no expression node: see the class comment.
  bool is_quadratic() const { return node_ == nullptr && root_ != nullptr; }
  int sign() const;                                 // exact
  // The sign when the double interval or MPFR (up to 2^-512) separates the value from zero;
  // nullopt when it lies closer to zero than that, where only sign()'s proof decides.
  std::optional<int> sign_if_apart() const;
  // Whether this and o are one value without deciding a sign: the same expression node, or
  // both rational and equal. False says nothing (two expressions may still be equal).
  bool same_as(const ExactReal& o) const {
    return node_ ? node_ == o.node_ : !o.node_ && root_ == o.root_ && q() == o.q() && b() == o.b();
  }
  double to_double() const;  // the nearest double (for output and double-kernel diagnostics)
  double approx() const;     // for tolerance scales: the double interval's midpoint
  // An outward-rounded double interval holding the value, made without GMP arithmetic (for
  // filtered predicates: enclosure.h).
  Enclosure enclosure() const;
  ExactReal sqrt() const;    // of a non-negative value

  friend ExactReal operator+(const ExactReal& a, const ExactReal& b);
  friend ExactReal operator-(const ExactReal& a, const ExactReal& b);
  friend ExactReal operator*(const ExactReal& a, const ExactReal& b);
  friend ExactReal operator/(const ExactReal& a, const ExactReal& b);
  friend ExactReal operator-(const ExactReal& a);

  // The square root of a positive integer, √r (rational when r is a square). One leaf is kept
  // per radicand, so values with the same radicand share it and stay in Q(√r).
  static ExactReal radical(const mpz_class& radicand);

  // The double nearest to q (ties to even).
  static double nearest(const mpq_class& q);

  friend class ExactRealTable;

  // How many signs needed MPFR (step 3), were zeros proved in the multi-quadratic field
  // (step 3½) and needed CORE (step 4) so far: for stats and tests.
  static long refined_signs();
  static long field_zeros();
  static long core_signs();

 private:
  explicit ExactReal(std::shared_ptr<const exact_detail::Node> n) : node_(std::move(n)) {}
  // a + b·√r with r the radicand of `root`: rational when b is zero.
  static ExactReal quadratic(mpq_class a, mpq_class b, const exact_detail::Node* root);
  std::shared_ptr<const exact_detail::Node> as_node() const;
  // For values without a node: a and b of a + b·√r (b zero for a rational).
  const mpq_class& b() const;
  bool is_zero_rational() const { return is_rational() && sgn(q()) == 0; }
  bool is_one_rational() const { return is_rational() && q() == 1; }
  int quadratic_sign() const;
  friend bool same_field(const ExactReal& x, const ExactReal& y) {
    return !x.node_ && !y.node_ && (!x.root_ || !y.root_ || x.root_ == y.root_);
  }

  // The value when node_ is null, empty meaning 0; empty too when node_ is set (an mpq_class
  // allocates when made, and most numbers of a long computation are DAG nodes).
  std::optional<mpq_class> q_;
  const mpq_class& q() const;
  // Quadratic values: the coefficient b and the radical's leaf (owned by the table of leaves
  // in exact_real.cpp, which lives as long as the program).
  std::optional<mpq_class> b_;
  const exact_detail::Node* root_ = nullptr;
  // A quadratic value's nodes, made once (as_node) and shared by the copies made after, so
  // that a value of the mesh (an unfolding factor) used in many expressions is one subtree.
  mutable std::shared_ptr<const exact_detail::Node> memo_;
  std::shared_ptr<const exact_detail::Node> node_;
};

// Values written down as the expression DAGs that made them, and rebuilt from that text
// (the tiling's checkpoints): each shared node once, children before their parents, so that a
// rebuilt value is the same expression, not merely the same number (the same signs are then
// asked of the same trees, and nodes the written values shared are shared again; nodes shared
// with values not written come back as copies). One entry per line:
//   q <rational>    r <radicand>    + i j   - i j   * i j   / i j   n i (negation)   s i (√)
// with i, j earlier entries' indices.
class ExactRealTable {
 public:
  // Writing: the entry of x, adding the entries of its nodes not yet in the table.
  std::size_t add(const ExactReal& x);
  const std::vector<std::string>& lines() const { return lines_; }

  // Reading: appends the entry one line describes; a radical's leaf is `radical(radicand)`,
  // so that it can be the canonical shared one. Throws std::invalid_argument for a malformed
  // line or an index not yet defined.
  void read(const std::string& line, const std::function<ExactReal(const mpz_class&)>& radical);
  const ExactReal& value(std::size_t i) const;
  std::size_t size() const { return values_.size(); }

 private:
  std::size_t entry(std::string line) {
    lines_.push_back(std::move(line));
    return lines_.size() - 1;
  }
  std::unordered_map<const exact_detail::Node*, std::size_t> index_;
  std::vector<std::string> lines_;
  std::vector<ExactReal> values_;
};

}  // namespace straightstrip
