#include "kernel/exact_real.h"

#include "kernel/kernel.h"

#include <CGAL/CORE_Expr.h>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>
#include <stdexcept>
#include <unordered_set>
#include <vector>

namespace straightstrip {
namespace exact_detail {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr long kFirstBits = 128;   // the first MPFR precision tried
constexpr long kLastBits = 4096;   // beyond this a straddling interval is left to CORE
constexpr long kFieldBits = 512;   // past this the multi-quadratic field is tried (step 3½)
// A value the multi-quadratic field proves non-zero is refined up to this precision (a
// value smaller than 2^-(this) is not met in meshes; CORE is asked after it).
constexpr long kLastFieldBits = 1 << 20;
// CORE proves a zero by evaluating to its root bound, whose bit length grows like
// 2^(distinct radicals) times the bit size of the whole expression (BFMSS). Measured here:
// 12 radicals of small integers, about a second; 16, a minute; the exit test at the pole of
// an 800-face hat (a few shared radicals under a nested one, leaves of ~200 bits, hundreds of
// operations) did not finish in two minutes. Past this estimate CORE is not asked.
constexpr double kMaxCorePrecisionEstimate = 65536;  // bits: 2^k · Σ leaf bits

enum class Op : unsigned char { rational, radical, add, sub, mul, div, neg, sqrt };

// An MPFR interval [lo, hi] at some precision.
struct BigInterval {
  mpfr_t lo, hi;
  long bits = 0;
  BigInterval() = default;
  BigInterval(const BigInterval&) = delete;
  BigInterval& operator=(const BigInterval&) = delete;
  ~BigInterval() {
    if (bits > 0) {
      mpfr_clear(lo);
      mpfr_clear(hi);
    }
  }
  void reset(long p) {
    if (bits > 0) {
      mpfr_set_prec(lo, p);
      mpfr_set_prec(hi, p);
    } else {
      mpfr_init2(lo, p);
      mpfr_init2(hi, p);
    }
    bits = p;
  }
  bool contains_zero() const { return mpfr_sgn(lo) <= 0 && mpfr_sgn(hi) >= 0; }
};

struct Node {
  Op op;
  std::shared_ptr<const Node> a, b;
  // rational: the value; radical: the integer radicand; empty for operations (an mpq_class
  // allocates when made, and most nodes are operations).
  std::optional<mpq_class> q;
  // The double enclosure: set when the node is made, narrowed whenever MPFR encloses the
  // node more tightly (mutable for that; both enclose the value, so their intersection does).
  mutable double lo = -kInf, hi = kInf;
  mutable BigInterval big;
  mutable std::unique_ptr<CORE::Expr> core;

  Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;
  // A walk or a window front builds chains hundreds of thousands of nodes deep; destroying
  // them recursively would overflow the stack, so children that die with this node are
  // released from an explicit stack.
  ~Node() {
    std::vector<std::shared_ptr<const Node>> dying;
    auto release = [&dying](std::shared_ptr<const Node>& p) {
      if (p && p.use_count() == 1) dying.push_back(std::move(p));
      p.reset();
    };
    release(a);
    release(b);
    while (!dying.empty()) {
      std::shared_ptr<const Node> n = std::move(dying.back());
      dying.pop_back();
      // Every Node is made non-const (make_shared<Node>), so this const_cast is sound.
      Node& m = const_cast<Node&>(*n);
      release(m.a);
      release(m.b);
    }
  }
};

namespace {

double down(double x) { return std::nextafter(x, -kInf); }
double up(double x) { return std::nextafter(x, kInf); }

// Round-to-nearest results widened by one ulp on each side enclose the exact results, since
// each correctly rounded operation errs by at most half an ulp.
void set_interval(Node& n, double l, double h) {
  if (std::isnan(l) || std::isnan(h)) {
    n.lo = -kInf;
    n.hi = kInf;
  } else {
    n.lo = down(l);
    n.hi = up(h);
  }
}

Enclosure rational_enclosure(const mpq_class& q) {
  if (sgn(q) == 0) return {0, 0};
  const double d = q.get_d();  // truncates towards zero
  if (!std::isfinite(d)) return {};
  return sgn(q) > 0 ? Enclosure{d, up(d)} : Enclosure{down(d), d};
}

void rational_interval(Node& n, const mpq_class& q) {
  const Enclosure e = rational_enclosure(q);
  n.lo = e.lo;
  n.hi = e.hi;
}

void compute_double_interval(Node& n) {
  const Node* a = n.a.get();
  const Node* b = n.b.get();
  switch (n.op) {
    case Op::rational: rational_interval(n, *n.q); break;
    case Op::radical: {
      const double d = n.q->get_d();  // truncated: q ∈ [d, up(d)], or d = ∞ past DBL_MAX
      if (!std::isfinite(d)) {
        // A radicand beyond DBL_MAX (long exact rationals make them): √q > √DBL_MAX. An
        // interval [DBL_MAX, ∞) here once excluded the value and decided signs wrongly.
        n.lo = down(std::sqrt(std::numeric_limits<double>::max()));
        n.hi = kInf;
      } else {
        set_interval(n, std::sqrt(d), std::sqrt(up(d)));
      }
      break;
    }
    case Op::add: set_interval(n, a->lo + b->lo, a->hi + b->hi); break;
    case Op::sub: set_interval(n, a->lo - b->hi, a->hi - b->lo); break;
    case Op::neg:
      n.lo = -a->hi;
      n.hi = -a->lo;
      break;
    case Op::mul: {
      const double p[4] = {a->lo * b->lo, a->lo * b->hi, a->hi * b->lo, a->hi * b->hi};
      set_interval(n, *std::min_element(p, p + 4), *std::max_element(p, p + 4));
      break;
    }
    case Op::div: {
      if (b->lo <= 0 && b->hi >= 0) {
        n.lo = -kInf;
        n.hi = kInf;
        break;
      }
      const double p[4] = {a->lo / b->lo, a->lo / b->hi, a->hi / b->lo, a->hi / b->hi};
      set_interval(n, *std::min_element(p, p + 4), *std::max_element(p, p + 4));
      break;
    }
    case Op::sqrt:
      set_interval(n, std::sqrt(std::max(a->lo, 0.0)), std::sqrt(std::max(a->hi, 0.0)));
      n.lo = std::max(n.lo, 0.0);
      break;
  }
}

void mpfr_minmax4(mpfr_t lo, mpfr_t hi, const BigInterval& x, const BigInterval& y,
                  int (*f)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t), long bits) {
  mpfr_t t;
  mpfr_init2(t, bits);
  bool first = true;
  for (mpfr_srcptr u : {x.lo, x.hi}) {
    for (mpfr_srcptr v : {y.lo, y.hi}) {
      f(t, u, v, MPFR_RNDD);
      if (first || mpfr_less_p(t, lo)) mpfr_set(lo, t, MPFR_RNDD);
      f(t, u, v, MPFR_RNDU);
      if (first || mpfr_greater_p(t, hi)) mpfr_set(hi, t, MPFR_RNDU);
      first = false;
    }
  }
  mpfr_clear(t);
}

// Encloses the node's value at `bits` bits from its children's enclosures (already there).
void compute_at(const Node& n, long bits) {
  n.big.reset(bits);
  mpfr_ptr lo = n.big.lo;
  mpfr_ptr hi = n.big.hi;
  switch (n.op) {
    case Op::rational:
      mpfr_set_q(lo, n.q->get_mpq_t(), MPFR_RNDD);
      mpfr_set_q(hi, n.q->get_mpq_t(), MPFR_RNDU);
      break;
    case Op::radical:
      mpfr_set_q(lo, n.q->get_mpq_t(), MPFR_RNDD);
      mpfr_set_q(hi, n.q->get_mpq_t(), MPFR_RNDU);
      mpfr_sqrt(lo, lo, MPFR_RNDD);
      mpfr_sqrt(hi, hi, MPFR_RNDU);
      break;
    case Op::add: {
      const BigInterval& x = n.a->big;
      const BigInterval& y = n.b->big;
      mpfr_add(lo, x.lo, y.lo, MPFR_RNDD);
      mpfr_add(hi, x.hi, y.hi, MPFR_RNDU);
      break;
    }
    case Op::sub: {
      const BigInterval& x = n.a->big;
      const BigInterval& y = n.b->big;
      mpfr_sub(lo, x.lo, y.hi, MPFR_RNDD);
      mpfr_sub(hi, x.hi, y.lo, MPFR_RNDU);
      break;
    }
    case Op::neg: {
      const BigInterval& x = n.a->big;
      mpfr_neg(lo, x.hi, MPFR_RNDD);
      mpfr_neg(hi, x.lo, MPFR_RNDU);
      break;
    }
    case Op::mul: {
      const BigInterval& x = n.a->big;
      const BigInterval& y = n.b->big;
      mpfr_minmax4(lo, hi, x, y, mpfr_mul, bits);
      break;
    }
    case Op::div: {
      const BigInterval& x = n.a->big;
      const BigInterval& y = n.b->big;
      if (y.contains_zero()) {
        mpfr_set_inf(lo, -1);
        mpfr_set_inf(hi, 1);
      } else {
        mpfr_minmax4(lo, hi, x, y, mpfr_div, bits);
      }
      break;
    }
    case Op::sqrt: {
      const BigInterval& x = n.a->big;
      if (mpfr_sgn(x.lo) < 0) {
        mpfr_set_zero(lo, 1);
      } else {
        mpfr_sqrt(lo, x.lo, MPFR_RNDD);
      }
      if (mpfr_sgn(x.hi) < 0) {
        mpfr_set_zero(hi, 1);
      } else {
        mpfr_sqrt(hi, x.hi, MPFR_RNDU);
      }
      break;
    }
  }
}

// Post-order over the DAG with an explicit stack: chains are far deeper than the call stack.
template <class Done, class Visit>
void post_order(const Node& root, Done done, Visit visit) {
  std::vector<std::pair<const Node*, bool>> stack{{&root, false}};
  while (!stack.empty()) {
    auto& [n, expanded] = stack.back();
    if (done(*n)) {
      stack.pop_back();
      continue;
    }
    if (!expanded) {
      expanded = true;
      const Node* a = n->a.get();
      const Node* b = n->b.get();
      if (a && !done(*a)) stack.push_back({a, false});
      if (b && !done(*b)) stack.push_back({b, false});
      continue;
    }
    const Node* ready = n;
    stack.pop_back();
    visit(*ready);
  }
}

// Narrows n's double enclosure to its MPFR one. Why: a double interval carried through a
// chain of rotations widens geometrically (the wrapping effect), so nodes made from wide
// children need MPFR for every sign. Once MPFR has enclosed a node, nodes made from it later
// start from an enclosure an ulp wide, and most of their signs are decided in double.
void narrow_double_interval(const Node& n) {
  if (mpfr_nan_p(n.big.lo) || mpfr_nan_p(n.big.hi)) return;
  n.lo = std::max(n.lo, mpfr_get_d(n.big.lo, MPFR_RNDD));
  n.hi = std::min(n.hi, mpfr_get_d(n.big.hi, MPFR_RNDU));
}

// The node's value enclosed at `bits` bits of precision (memoised per node).
const BigInterval& evaluate(const Node& root, long bits) {
  post_order(
      root, [bits](const Node& n) { return n.big.bits >= bits; },
      [bits](const Node& n) {
        compute_at(n, bits);
        narrow_double_interval(n);
      });
  return root.big;
}

void make_core(const Node& n) {
  {
    CORE::Expr e;
    switch (n.op) {
      case Op::rational: e = CORE::Expr(CORE::BigRat(n.q->get_mpq_t())); break;
      case Op::radical: e = CORE::sqrt(CORE::Expr(CORE::BigRat(n.q->get_mpq_t()))); break;
      case Op::add: e = *n.a->core + *n.b->core; break;
      case Op::sub: e = *n.a->core - *n.b->core; break;
      case Op::mul: e = *n.a->core * *n.b->core; break;
      case Op::div: e = *n.a->core / *n.b->core; break;
      case Op::neg: e = -*n.a->core; break;
      case Op::sqrt: e = CORE::sqrt(*n.a->core); break;
    }
    n.core = std::make_unique<CORE::Expr>(std::move(e));
  }
}

// 2^(distinct square roots) · (bits of all distinct leaves), or infinity past the limit.
double core_precision_estimate(const Node& root) {
  std::vector<const Node*> stack{&root};
  std::unordered_set<const Node*> visited{&root};
  int radicals = 0;
  double leaf_bits = 1;
  while (!stack.empty()) {
    const Node* n = stack.back();
    stack.pop_back();
    if (n->op == Op::radical || n->op == Op::sqrt) ++radicals;
    if (n->op == Op::radical || n->op == Op::rational) {
      const double bits = static_cast<double>(mpz_sizeinbase(n->q->get_num_mpz_t(), 2) +
                                              mpz_sizeinbase(n->q->get_den_mpz_t(), 2));
      leaf_bits += bits;
    }
    if (std::ldexp(leaf_bits, radicals) > kMaxCorePrecisionEstimate) return kInf;
    for (const Node* c : {n->a.get(), n->b.get()})
      if (c && visited.insert(c).second) stack.push_back(c);
  }
  return std::ldexp(leaf_bits, radicals);
}

const CORE::Expr& to_core(const Node& root) {
  post_order(
      root, [](const Node& n) { return n.core != nullptr; }, [](const Node& n) { make_core(n); });
  return *root.core;
}

std::optional<mpq_class> rational_root(const mpq_class& q) {
  if (sgn(q) < 0) return std::nullopt;
  if (!mpz_perfect_square_p(q.get_num_mpz_t()) || !mpz_perfect_square_p(q.get_den_mpz_t())) return std::nullopt;
  mpz_class n, d;
  mpz_sqrt(n.get_mpz_t(), q.get_num_mpz_t());
  mpz_sqrt(d.get_mpz_t(), q.get_den_mpz_t());
  return mpq_class(n, d);
}

// √(A + B·√b) (b not a square, the value ≥ 0) as u + v·√b with rational u, v, when it is the
// square of one: u² + b·v² = A and 2uv = B give u² = (A ± N)/2 with N² = A² − b·B². The sign
// is then chosen to make the root non-negative. Such squares are common: a squared distance
// between two points of Q(√b)³ along one line.
std::optional<std::pair<mpq_class, mpq_class>> square_root_in_field(const mpq_class& A, const mpq_class& B,
                                                                    const mpz_class& b) {
  const auto N = rational_root(A * A - B * B * b);
  if (!N) return std::nullopt;
  for (const mpq_class& u2 : {mpq_class((A + *N) / 2), mpq_class((A - *N) / 2)}) {
    const auto u = rational_root(u2);
    if (!u || sgn(*u) == 0) continue;
    mpq_class v = B / (2 * *u), w = *u;
    // u + v√b ≥ 0: as u > 0, negative only if v < 0 and v²·b > u².
    if (sgn(v) < 0 && cmp(v * v * b, w * w) > 0) w = -w, v = -v;
    return std::pair{std::move(w), std::move(v)};
  }
  return std::nullopt;
}

// Step 3½: zeros decided in the multi-quadratic field. A DAG whose leaves are rationals and
// radicals √r (r a positive integer) and whose operations are +, −, ×, ÷ (no square root of
// a non-rational) has its value in Q(√r_1, …, √r_k). Split the radicands into a base of
// pairwise coprime non-squares b_1 … b_m (factor refinement by gcds); every value of the
// field is then Σ_T c_T √(Π_{j∈T} b_j) with rational c_T, uniquely: a product of pairwise
// coprime non-squares is not a square, so the √(Π_T b_j) are square roots of integers that
// are pairwise distinct modulo squares, and such roots are linearly independent over Q
// (Besicovitch 1940, "On the linear independence of fractional powers of integers"). A value
// is zero iff every c_T is. This costs polynomial time in the number of terms, where CORE's
// root bound grows like 2^k: it decides the zeros of total angles at flat vertices (a sum of
// six corners has twelve radicals) and of short unfoldings, which CORE is not asked to.
constexpr int kMaxBase = 64;           // base elements: one bit each in a term's mask
constexpr size_t kMaxTerms = 1 << 12;  // terms of one polynomial
constexpr size_t kMaxAllTerms = 1 << 21;  // terms held over the whole DAG at once
// Exact coefficients of a deep DAG grow like its rationals multiplied out (a zoomed walk's
// DAG is thousands of operations deep), which MPFR avoids and this cannot: past these the
// field gives up, and the zero is left to CORE's estimate as before.
constexpr size_t kMaxNodes = 1 << 14;
constexpr size_t kMaxCoefficientBits = 1 << 14;

struct MultiQuadratic {
  std::vector<mpz_class> base;  // pairwise coprime non-squares
  using Poly = std::map<std::uint64_t, mpq_class>;  // mask of base elements → coefficient
  struct Form {
    Poly num, den;  // the value num / den
  };
  std::unordered_map<const Node*, Form> forms;
  size_t all_terms = 0;
  bool failed = false;
  // The tower's roots (QuadraticTower): their bits in a term's mask, and their squares α_j
  // by bit. None here.
  std::uint64_t tower_bits = 0;
  std::vector<Poly> square_of;

  static Poly constant(const mpq_class& q) {
    Poly p;
    if (sgn(q) != 0) p.emplace(0, q);
    return p;
  }

  Poly add(const Poly& a, const Poly& b, int sign_b) {
    Poly r = a;
    for (const auto& [m, c] : b) {
      auto [it, fresh] = r.emplace(m, sign_b > 0 ? c : mpq_class(-c));
      if (!fresh) {
        it->second += sign_b > 0 ? c : mpq_class(-c);
        if (sgn(it->second) == 0) r.erase(it);
      }
    }
    if (r.size() > kMaxTerms) failed = true;
    check_size(r);
    return r;
  }

  void check_size(const Poly& p) {
    for (const auto& [m, c] : p)
      if (mpz_sizeinbase(c.get_num_mpz_t(), 2) + mpz_sizeinbase(c.get_den_mpz_t(), 2) > kMaxCoefficientBits) {
        failed = true;
        return;
      }
  }

  // Adds c·√B_ma·√B_mb to r: √B_ma·√B_mb = √B_(ma xor mb) times, for each shared bit j,
  // b_j (an integer) or α_j (a polynomial in lower bits, multiplied in).
  void add_product(Poly& r, std::uint64_t ma, std::uint64_t mb, mpq_class c) {
    Poly term;
    std::vector<size_t> towers;
    for (std::uint64_t both = ma & mb; both; both &= both - 1) {
      const size_t j = static_cast<size_t>(__builtin_ctzll(both));
      if (j < base.size()) c *= base[j];
      else towers.push_back(j);
    }
    term.emplace(ma ^ mb, std::move(c));
    for (size_t j : towers) {
      if (failed) return;
      term = mul(term, square_of[j]);
    }
    r = add(r, term, 1);
  }

  Poly mul(const Poly& a, const Poly& b) {
    if (a.size() * b.size() > kMaxTerms * 4) {
      failed = true;
      return {};
    }
    Poly r;
    for (const auto& [ma, ca] : a)
      for (const auto& [mb, cb] : b) {
        if (ma & mb & tower_bits) {  // a tower root squared: a polynomial, not a term
          add_product(r, ma, mb, ca * cb);
          if (failed) return {};
          continue;
        }
        mpq_class c = ca * cb;
        for (std::uint64_t both = ma & mb; both; both &= both - 1) c *= base[static_cast<size_t>(__builtin_ctzll(both))];
        auto [it, fresh] = r.emplace(ma ^ mb, c);
        if (!fresh) {
          it->second += c;
          if (sgn(it->second) == 0) r.erase(it);
        }
      }
    if (r.size() > kMaxTerms) failed = true;
    check_size(r);
    return r;
  }

  // Keeps denominators rational where one multiplication can: c·√B is cleared by √B.
  Form normal(Poly num, Poly den) {
    if (den.size() == 1 && den.begin()->first != 0) {
      const Poly root{{den.begin()->first, mpq_class(1)}};
      num = mul(num, root);
      den = mul(den, root);
    }
    if (den.size() == 1 && den.begin()->first == 0) {
      const mpq_class d = den.begin()->second;
      for (auto& [m, c] : num) c /= d;
      den = constant(1);
    }
    return Form{std::move(num), std::move(den)};
  }

  // The base from the radicands: split any two sharing a factor into their gcd and cofactors
  // until all are pairwise coprime; squares among them are rational and leave the base.
  bool make_base(std::vector<mpz_class> radicands) {
    std::vector<mpz_class> parts;
    for (auto& r : radicands)
      if (r > 1) parts.push_back(r);
    for (bool split = true; split;) {
      split = false;
      std::sort(parts.begin(), parts.end());
      parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
      for (size_t i = 0; i < parts.size() && !split; ++i)
        for (size_t j = i + 1; j < parts.size() && !split; ++j) {
          mpz_class g;
          mpz_gcd(g.get_mpz_t(), parts[i].get_mpz_t(), parts[j].get_mpz_t());
          if (g == 1) continue;
          const mpz_class a = parts[i] / g, b = parts[j] / g;
          parts.erase(parts.begin() + static_cast<long>(j));
          parts.erase(parts.begin() + static_cast<long>(i));
          for (const mpz_class& x : {g, a, b})
            if (x > 1) parts.push_back(x);
          split = true;
        }
      if (parts.size() > 4 * static_cast<size_t>(kMaxBase)) return false;
    }
    for (auto& x : parts)
      if (!mpz_perfect_square_p(x.get_mpz_t())) base.push_back(x);
    squares.clear();
    for (auto& x : parts)
      if (mpz_perfect_square_p(x.get_mpz_t())) squares.push_back(x);
    return base.size() <= static_cast<size_t>(kMaxBase);
  }
  std::vector<mpz_class> squares;  // base parts that are perfect squares

  // √r as c·√(Π_T b_j).
  Poly radical(const mpz_class& radicand) {
    mpz_class rest = radicand;
    mpq_class c = 1;
    std::uint64_t mask = 0;
    auto take = [&](const mpz_class& b, bool square, size_t bit) {
      mpz_class bb = b;
      const unsigned long e = mpz_remove(rest.get_mpz_t(), rest.get_mpz_t(), bb.get_mpz_t());
      if (e == 0) return;
      if (square) {
        mpz_class root;
        mpz_sqrt(root.get_mpz_t(), b.get_mpz_t());
        for (unsigned long i = 0; i < e; ++i) c *= root;
        return;
      }
      for (unsigned long i = 0; i < e / 2; ++i) c *= b;
      if (e % 2) mask |= std::uint64_t{1} << bit;
    };
    for (size_t j = 0; j < base.size(); ++j) take(base[j], false, j);
    for (const auto& s : squares) take(s, true, 0);
    if (rest != 1) failed = true;  // cannot happen: the base divides every radicand
    return Poly{{mask, c}};
  }

  // The DAG's integer radicands; nullopt past kMaxNodes, for a radicand that is not a positive
  // integer, or (unless `roots`) for a square root of a non-rational; `has_root` says whether
  // there was one.
  std::optional<std::vector<mpz_class>> radicands_of(const Node& root, bool roots) {
    std::vector<mpz_class> radicands;
    std::vector<const Node*> stack{&root};
    std::unordered_set<const Node*> seen{&root};
    while (!stack.empty()) {
      const Node* n = stack.back();
      stack.pop_back();
      if (n->op == Op::sqrt) {
        if (!roots) return std::nullopt;
        has_root = true;
      }
      if (n->op == Op::radical) {
        if (n->q->get_den() != 1 || sgn(*n->q) <= 0) return std::nullopt;
        radicands.push_back(n->q->get_num());
      }
      for (const Node* c : {n->a.get(), n->b.get()})
        if (c && seen.insert(c).second) stack.push_back(c);
      if (seen.size() > kMaxNodes) return std::nullopt;
    }
    return radicands;
  }
  bool has_root = false;

  // num of the root's form, or nullopt past the budget or outside the field.
  std::optional<Poly> numerator(const Node& root) {
    auto radicands = radicands_of(root, false);  // a nested radical: outside this field
    if (!radicands || !make_base(std::move(*radicands))) return std::nullopt;
    post_order(
        root, [&](const Node& n) { return failed || forms.count(&n) > 0; },
        [&](const Node& n) {
          Form f;
          auto child = [&](const std::shared_ptr<const Node>& c) -> const Form& { return forms.at(c.get()); };
          switch (n.op) {
            case Op::rational: f = Form{constant(*n.q), constant(1)}; break;
            case Op::radical: f = Form{radical(n.q->get_num()), constant(1)}; break;
            case Op::neg: {
              const Form& a = child(n.a);
              f = Form{add({}, a.num, -1), a.den};
              break;
            }
            case Op::add:
            case Op::sub: {
              const Form& a = child(n.a);
              const Form& b = child(n.b);
              const int s = n.op == Op::add ? 1 : -1;
              if (a.den == b.den) f = Form{add(a.num, b.num, s), a.den};
              else f = normal(add(mul(a.num, b.den), mul(b.num, a.den), s), mul(a.den, b.den));
              break;
            }
            case Op::mul: {
              const Form& a = child(n.a);
              const Form& b = child(n.b);
              f = normal(mul(a.num, b.num), mul(a.den, b.den));
              break;
            }
            case Op::div: {
              const Form& a = child(n.a);
              const Form& b = child(n.b);
              f = normal(mul(a.num, b.den), mul(a.den, b.num));
              break;
            }
            case Op::sqrt: failed = true; break;
          }
          all_terms += f.num.size() + f.den.size();
          if (all_terms > kMaxAllTerms) failed = true;
          forms.emplace(&n, std::move(f));
        });
    if (failed) return std::nullopt;
    return forms.at(&root).num;
  }
};

// The field extended by square roots of its own values (a tower), for DAGs with such roots
// over at most kMaxTowerBase integer radicands: a flat mesh walked in a direction of irrational
// length, whose vertex-window distances √|x − q|² are roots of values of Q(√r). Bits
// 0 … base.size()−1 of a term's mask stand for the integer base, later bits for the roots
// t_j = √α_j of the DAG's sqrt nodes, α_j a polynomial in earlier bits. Curved meshes (many
// radicands) are left to MPFR and CORE as before: there the expansion would only cost.
constexpr size_t kMaxTowerBase = 2;

struct QuadraticTower : MultiQuadratic {
  bool unique = true;            // no root of a non-rational: the normal form is unique
  std::unordered_map<const Node*, Poly> polys;

  // a / b with a rational denominator: b's highest root is cleared by its conjugate,
  // (b0 + b1·√x)(b0 − b1·√x) = b0² − b1²·x, until b is a rational. The denominator's value is
  // not zero (division asked its sign); a polynomial that still reduces to 0 means the
  // tower's roots are dependent (an α_j that is a square below it): the field gives up.
  Poly divide(Poly a, Poly b) {
    while (!failed && !b.empty() && b.rbegin()->first != 0) {
      const int j = 63 - __builtin_clzll(b.rbegin()->first);
      const std::uint64_t bit = std::uint64_t{1} << j;
      Poly conjugate;
      for (const auto& [m, c] : b) conjugate.emplace(m, (m & bit) ? mpq_class(-c) : c);
      a = mul(a, conjugate);
      b = mul(b, conjugate);
    }
    if (failed || b.empty()) {
      failed = true;
      return {};
    }
    const mpq_class d = b.begin()->second;
    for (auto& [m, c] : a) c /= d;
    return a;
  }

  // √x of a polynomial x ≥ 0 (the node's value): a new tower root t with t² = x. The map
  // sending each t to the non-negative root of its α's value is a ring homomorphism from the
  // polynomials reduced by t² = α onto the DAG's values, so a value whose polynomial reduces
  // to 0 is zero; a non-zero polynomial proves nothing (α may be a square below it).
  Poly tower_root(Poly x) {
    if (x.empty()) return {};
    if (auto root = denested_root(x)) return *root;
    if (square_of.size() >= 64) {
      failed = true;
      return {};
    }
    unique = false;
    square_of.push_back(std::move(x));
    return Poly{{std::uint64_t{1} << (square_of.size() - 1), mpq_class(1)}};
  }

  // √x when x = A + B·√b (b an integer of the base, or B = 0) is a square of Q(√b).
  std::optional<Poly> denested_root(const Poly& x) {
    std::uint64_t mask = 0;
    for (const auto& [m, c] : x) mask |= m;
    if (mask != 0 && (__builtin_popcountll(mask) != 1 || (mask & tower_bits))) return std::nullopt;
    const mpq_class A = x.count(0) ? x.at(0) : mpq_class(0);
    if (mask == 0) {
      const auto u = rational_root(A);
      return u ? std::optional<Poly>(constant(*u)) : std::nullopt;
    }
    const auto root = square_root_in_field(A, x.at(mask), base[static_cast<size_t>(__builtin_ctzll(mask))]);
    if (!root) return std::nullopt;
    Poly r = constant(root->first);
    r.emplace(mask, root->second);
    return r;
  }

  // The root's polynomial, or nullopt past the budget.
  std::optional<Poly> numerator(const Node& root) {
    auto radicands = radicands_of(root, true);
    if (!radicands || !has_root || !make_base(std::move(*radicands)) || base.size() > kMaxTowerBase) return std::nullopt;
    square_of.assign(base.size(), Poly{});
    tower_bits = base.size() >= 64 ? 0 : ~std::uint64_t{0} << base.size();
    post_order(
        root, [&](const Node& n) { return failed || polys.count(&n) > 0; },
        [&](const Node& n) {
          Poly f;
          auto child = [&](const std::shared_ptr<const Node>& c) -> const Poly& { return polys.at(c.get()); };
          switch (n.op) {
            case Op::rational: f = constant(*n.q); break;
            case Op::radical: f = radical(n.q->get_num()); break;
            case Op::neg: f = add({}, child(n.a), -1); break;
            case Op::add: f = add(child(n.a), child(n.b), 1); break;
            case Op::sub: f = add(child(n.a), child(n.b), -1); break;
            case Op::mul: f = mul(child(n.a), child(n.b)); break;
            case Op::div: f = divide(child(n.a), child(n.b)); break;
            case Op::sqrt: f = tower_root(child(n.a)); break;
          }
          all_terms += f.size();
          if (all_terms > kMaxAllTerms) failed = true;
          polys.emplace(&n, std::move(f));
        });
    if (failed) return std::nullopt;
    return polys.at(&root);
  }
};

long g_refined_signs = 0;
long g_core_signs = 0;
long g_field_zeros = 0;

std::shared_ptr<const Node> make(Op op, std::shared_ptr<const Node> a, std::shared_ptr<const Node> b) {
  auto n = std::make_shared<Node>();
  n->op = op;
  n->a = std::move(a);
  n->b = std::move(b);
  compute_double_interval(*n);
  return n;
}

}  // namespace
}  // namespace exact_detail

using exact_detail::Node;
using exact_detail::Op;

const mpq_class& ExactReal::q() const {
  static const mpq_class zero;
  return q_ ? *q_ : zero;
}

const mpq_class& ExactReal::b() const {
  static const mpq_class zero;
  return b_ ? *b_ : zero;
}

namespace {
std::shared_ptr<const Node> rational_node(const mpq_class& q) {
  auto n = std::make_shared<Node>();
  n->op = Op::rational;
  n->q = q;
  exact_detail::compute_double_interval(*n);
  return n;
}

// One leaf per radicand, for the program's lifetime: quadratic values point at it, and the
// nodes made from them share it (the field and CORE count one radical once).
std::shared_ptr<const Node> radical_leaf(const mpz_class& radicand) {
  static std::map<mpz_class, std::shared_ptr<const Node>> leaves;
  auto it = leaves.find(radicand);
  if (it != leaves.end()) return it->second;
  auto n = std::make_shared<Node>();
  n->op = Op::radical;
  n->q = mpq_class(radicand);
  exact_detail::compute_double_interval(*n);
  return leaves.emplace(radicand, std::move(n)).first->second;
}

std::shared_ptr<const Node> leaf_of(const Node* root) { return radical_leaf(root->q->get_num()); }
}  // namespace

ExactReal ExactReal::quadratic(mpq_class a, mpq_class b, const Node* root) {
  ExactReal x(std::move(a));
  if (root && sgn(b) != 0) {
    x.b_ = std::move(b);
    x.root_ = root;
  }
  return x;
}

// a + b·√r as the nodes it would have been made of: b·leaf, plus a.
std::shared_ptr<const Node> ExactReal::as_node() const {
  if (node_) return node_;
  if (!root_) return rational_node(q());
  if (memo_) return memo_;
  std::shared_ptr<const Node> surd = leaf_of(root_);
  if (b() != 1) surd = exact_detail::make(Op::mul, rational_node(b()), std::move(surd));
  memo_ = sgn(q()) == 0 ? std::move(surd) : exact_detail::make(Op::add, rational_node(q()), std::move(surd));
  return memo_;
}

ExactReal ExactReal::radical(const mpz_class& radicand) {
  if (sgn(radicand) <= 0) throw std::domain_error("a radicand is a positive integer");
  if (mpz_perfect_square_p(radicand.get_mpz_t())) {
    mpz_class root;
    mpz_sqrt(root.get_mpz_t(), radicand.get_mpz_t());
    return ExactReal(mpq_class(root));
  }
  return quadratic(mpq_class(0), mpq_class(1), radical_leaf(radicand).get());
}

// The sign of a + b·√r (b ≠ 0, r not a square): a double filter first, then exactly, by
// comparing a² with b²·r when the two terms have opposite signs. Never zero: a² = b²·r would
// make r the square of a/b.
int ExactReal::quadratic_sign() const {
  const int sa = sgn(q()), sb = sgn(b());
  if (sa == 0 || sa == sb) return sb;
  // Each of da, dt is within a few ulps of its term (get_d truncates; the root and the
  // product round once each), far inside the margin, unless a term under- or overflows.
  const double da = q().get_d(), dt = b().get_d() * std::sqrt(root_->q->get_d());
  if (std::isfinite(da) && std::isfinite(dt) && da != 0 && dt != 0) {
    const double sum = da + dt, margin = 1e-12 * (std::abs(da) + std::abs(dt));
    if (sum > margin) return 1;
    if (sum < -margin) return -1;
  }
  const int c = cmp(q() * q(), b() * b() * *root_->q);
  return c > 0 ? sa : sb;
}

namespace {
// The sign of n once MPFR at some precision from `from` to `to` bits separates it from zero;
// 0 when it still straddles zero.
int refined_sign(const exact_detail::Node& n, long from, long to) {
  for (long bits = from; bits <= to; bits *= 2) {
    const auto& i = exact_detail::evaluate(n, bits);
    if (mpfr_sgn(i.lo) > 0) return 1;
    if (mpfr_sgn(i.hi) < 0) return -1;
  }
  return 0;
}
}  // namespace

std::optional<int> ExactReal::sign_if_apart() const {
  if (!node_) return root_ ? quadratic_sign() : sgn(q());
  if (node_->lo > 0) return 1;
  if (node_->hi < 0) return -1;
  ++exact_detail::g_refined_signs;
  if (const int s = refined_sign(*node_, exact_detail::kFirstBits, exact_detail::kFieldBits)) return s;
  return std::nullopt;
}

int ExactReal::sign() const {
  if (const auto s = sign_if_apart()) return *s;
  auto refine = [this](long from, long to) { return refined_sign(*node_, from, to); };
  // Still within 2^-kFieldBits of zero: almost surely zero, which the field decides at the
  // cost of one expansion where the remaining MPFR steps would cost the most.
  {
    exact_detail::MultiQuadratic field;
    exact_detail::QuadraticTower tower;
    if (const auto num = field.numerator(*node_)) {
      if (num->empty()) {
        ++exact_detail::g_field_zeros;
        return 0;
      }
      // Proved non-zero: enough precision separates it from zero.
      if (const int s = refine(2 * exact_detail::kFieldBits, exact_detail::kLastFieldBits)) return s;
    } else if (const auto poly = tower.numerator(*node_); poly && poly->empty()) {
      ++exact_detail::g_field_zeros;
      return 0;
    } else if (const int s = refine(2 * exact_detail::kFieldBits, exact_detail::kLastBits)) {
      return s;
    }
  }
  ++exact_detail::g_core_signs;
  if (exact_detail::core_precision_estimate(*node_) > exact_detail::kMaxCorePrecisionEstimate) {
    throw UndecidableSign("the exact kernel cannot decide whether a value is exactly zero: it is within 2^-" +
                          std::to_string(exact_detail::kLastBits) +
                          " of zero, and proving it zero would take CORE more than " +
                          std::to_string(static_cast<long>(exact_detail::kMaxCorePrecisionEstimate)) +
                          " bits of precision");
  }
  return exact_detail::to_core(*node_).sign();
}

double ExactReal::nearest(const mpq_class& q) {
  // mpq_get_d truncates; output wants the nearest double (3 - 10^-30 must print as 3).
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN);
  const double d = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return d;
}

Enclosure ExactReal::enclosure() const {
  if (node_) return {node_->lo, node_->hi};
  const Enclosure a = exact_detail::rational_enclosure(q());
  if (!root_) return a;
  return a + exact_detail::rational_enclosure(b()) * Enclosure{root_->lo, root_->hi};
}

double ExactReal::approx() const {
  if (!node_) return root_ ? q().get_d() + b().get_d() * std::sqrt(root_->q->get_d()) : q().get_d();
  if (std::isfinite(node_->lo) && std::isfinite(node_->hi)) return 0.5 * (node_->lo + node_->hi);
  return to_double();
}

double ExactReal::to_double() const {
  if (!node_ && !root_) return nearest(q());
  if (!node_) return ExactReal(as_node()).to_double();
  if (node_->lo == node_->hi) return node_->lo;
  // The double nearest to the value, whatever this node's history: its double enclosure
  // narrows as signs are asked of it, and output must not depend on which were.
  for (long bits = exact_detail::kFirstBits;; bits *= 2) {
    const auto& i = exact_detail::evaluate(*node_, bits);
    const double l = mpfr_get_d(i.lo, MPFR_RNDN), h = mpfr_get_d(i.hi, MPFR_RNDN);
    if (l == h) return l + 0.0;  // + 0.0: a zero is +0, not −0
    // Output only: an enclosure this narrow that still straddles a rounding boundary means the
    // value is (within 2^-4096) half-way between two doubles; the lower is as good.
    if (bits >= exact_detail::kLastBits) return l + 0.0;
  }
}

ExactReal ExactReal::sqrt() const {
  if (node_ ? node_->hi < 0 : *sign_if_apart() < 0) throw std::domain_error("square root of a negative number");
  // A square of Q(√r) keeps its root there, so the values made from it build no DAG.
  if (is_quadratic()) {
    if (auto root = exact_detail::square_root_in_field(q(), b(), root_->q->get_num()))
      return quadratic(std::move(root->first), std::move(root->second), root_);
  }
  return ExactReal(exact_detail::make(Op::sqrt, as_node(), nullptr));
}

// Values of one field Q(√r) (or rationals) combine there; others become nodes.
ExactReal operator+(const ExactReal& a, const ExactReal& b) {
  if (same_field(a, b)) return ExactReal::quadratic(a.q() + b.q(), a.b() + b.b(), a.root_ ? a.root_ : b.root_);
  if (a.is_zero_rational()) return b;
  if (b.is_zero_rational()) return a;
  return ExactReal(exact_detail::make(Op::add, a.as_node(), b.as_node()));
}
ExactReal operator-(const ExactReal& a, const ExactReal& b) {
  if (same_field(a, b)) return ExactReal::quadratic(a.q() - b.q(), a.b() - b.b(), a.root_ ? a.root_ : b.root_);
  if (b.is_zero_rational()) return a;
  return ExactReal(exact_detail::make(Op::sub, a.as_node(), b.as_node()));
}
ExactReal operator*(const ExactReal& a, const ExactReal& b) {
  if (same_field(a, b)) {
    // (p + q√r)(s + t√r) = (ps + qt·r) + (pt + qs)√r
    const Node* root = a.root_ ? a.root_ : b.root_;
    if (!root) return ExactReal(mpq_class(a.q() * b.q()));
    mpq_class rational = a.q() * b.q();
    if (a.root_ && b.root_) rational += a.b() * b.b() * *root->q;
    return ExactReal::quadratic(std::move(rational), a.q() * b.b() + a.b() * b.q(), root);
  }
  // 0 · anything is 0, and keeping it rational keeps later sums rational.
  if (a.is_zero_rational() || b.is_zero_rational()) return ExactReal(0);
  if (a.is_one_rational()) return b;
  if (b.is_one_rational()) return a;
  return ExactReal(exact_detail::make(Op::mul, a.as_node(), b.as_node()));
}
ExactReal operator/(const ExactReal& a, const ExactReal& b) {
  if (b.sign() == 0) throw std::domain_error("division by zero");
  if (same_field(a, b)) {
    if (!b.root_) return ExactReal::quadratic(a.q() / b.q(), a.b() / b.q(), a.root_);
    // a / (s + t√r) = a · (s − t√r) / (s² − t²·r); the norm is not zero (r is not a square).
    const mpq_class norm = b.q() * b.q() - b.b() * b.b() * *b.root_->q;
    const ExactReal p = a * ExactReal::quadratic(b.q(), -b.b(), b.root_);
    return ExactReal::quadratic(p.q() / norm, p.b() / norm, p.root_);
  }
  if (a.is_zero_rational()) return ExactReal(0);
  return ExactReal(exact_detail::make(Op::div, a.as_node(), b.as_node()));
}
ExactReal operator-(const ExactReal& a) {
  if (!a.node_) return ExactReal::quadratic(-a.q(), -a.b(), a.root_);
  return ExactReal(exact_detail::make(Op::neg, a.node_, nullptr));
}

std::size_t ExactRealTable::add(const ExactReal& x) {
  if (x.is_rational()) {
    lines_.push_back("q " + x.q().get_str());
    return lines_.size() - 1;
  }
  if (x.is_quadratic()) {
    // The lines of as_node()'s nodes, in the order they would be listed (a, b, the radical,
    // then the product and the sum), the radical's leaf once per table.
    std::optional<std::size_t> a, b;
    if (sgn(x.q()) != 0) a = entry("q " + x.q().get_str());
    if (x.b() != 1) b = entry("q " + x.b().get_str());
    auto leaf = index_.find(x.root_);
    if (leaf == index_.end()) leaf = index_.emplace(x.root_, entry("r " + x.root_->q->get_str())).first;
    std::size_t surd = leaf->second;
    if (b) surd = entry("* " + std::to_string(*b) + " " + std::to_string(surd));
    return a ? entry("+ " + std::to_string(*a) + " " + std::to_string(surd)) : surd;
  }
  // Post-order without recursion: the DAGs of a long walk are far deeper than the stack.
  std::vector<std::pair<const Node*, bool>> stack{{x.node_.get(), false}};
  while (!stack.empty()) {
    auto [n, children_done] = stack.back();
    stack.pop_back();
    if (index_.count(n)) continue;
    if (!children_done) {
      stack.push_back({n, true});
      for (const Node* c : {n->b.get(), n->a.get()})
        if (c && !index_.count(c)) stack.push_back({c, false});
      continue;
    }
    auto at = [this](const std::shared_ptr<const Node>& c) { return std::to_string(index_.at(c.get())); };
    std::string line;
    switch (n->op) {
      case Op::rational: line = "q " + n->q->get_str(); break;
      case Op::radical: line = "r " + n->q->get_str(); break;
      case Op::add: line = "+ " + at(n->a) + " " + at(n->b); break;
      case Op::sub: line = "- " + at(n->a) + " " + at(n->b); break;
      case Op::mul: line = "* " + at(n->a) + " " + at(n->b); break;
      case Op::div: line = "/ " + at(n->a) + " " + at(n->b); break;
      case Op::neg: line = "n " + at(n->a); break;
      case Op::sqrt: line = "s " + at(n->a); break;
    }
    index_.emplace(n, lines_.size());
    lines_.push_back(std::move(line));
  }
  return index_.at(x.node_.get());
}

void ExactRealTable::read(const std::string& line, const std::function<ExactReal(const mpz_class&)>& radical) {
  auto bad = [&line](const std::string& why) { return std::invalid_argument(why + ": \"" + line + "\""); };
  if (line.size() < 3 || line[1] != ' ') throw bad("not a number entry");
  const std::string rest = line.substr(2);
  auto entry = [&](const std::string& text) -> const ExactReal& {
    std::size_t used = 0;
    unsigned long i = 0;
    try {
      i = std::stoul(text, &used);
    } catch (const std::exception&) {
      throw bad("not an entry index");
    }
    if (used != text.size() || i >= values_.size()) throw bad("entry index out of range");
    return values_[i];
  };
  auto two = [&]() -> std::pair<const ExactReal*, const ExactReal*> {
    const auto space = rest.find(' ');
    if (space == std::string::npos) throw bad("two entry indices expected");
    return {&entry(rest.substr(0, space)), &entry(rest.substr(space + 1))};
  };
  switch (line[0]) {
    case 'q':
    case 'r': {
      mpq_class q;
      if (q.set_str(rest, 10) != 0) throw bad("not a rational");
      if (q.get_den() == 0) throw bad("a zero denominator");  // canonicalize would divide by it
      q.canonicalize();
      if (line[0] == 'q') {
        values_.emplace_back(q);
      } else {
        if (q.get_den() != 1 || sgn(q) <= 0) throw bad("a radicand is a positive integer");
        values_.push_back(radical(q.get_num()));
      }
      return;
    }
    case '+': { auto [a, b] = two(); values_.push_back(*a + *b); return; }
    case '-': { auto [a, b] = two(); values_.push_back(*a - *b); return; }
    case '*': { auto [a, b] = two(); values_.push_back(*a * *b); return; }
    case '/': { auto [a, b] = two(); values_.push_back(*a / *b); return; }
    case 'n': values_.push_back(-entry(rest)); return;
    case 's': values_.push_back(entry(rest).sqrt()); return;
    default: throw bad("unknown entry kind");
  }
}

const ExactReal& ExactRealTable::value(std::size_t i) const {
  if (i >= values_.size()) throw std::invalid_argument("number entry " + std::to_string(i) + " is not defined");
  return values_[i];
}

long ExactReal::refined_signs() { return exact_detail::g_refined_signs; }
long ExactReal::core_signs() { return exact_detail::g_core_signs; }
long ExactReal::field_zeros() { return exact_detail::g_field_zeros; }

}  // namespace straightstrip
