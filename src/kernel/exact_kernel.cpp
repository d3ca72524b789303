#include "kernel/exact_kernel.h"

#include <map>
#include <stdexcept>

namespace straightstrip {
namespace {

// Primes whose squares are divided out of a radicand before it is looked up; larger square
// factors are caught by the perfect-square test of what remains.
constexpr unsigned kSmallPrimes[] = {2,  3,  5,  7,  11, 13, 17, 19, 23, 29, 31, 37, 41, 43,
                                     47, 53, 59, 61, 67, 71, 73, 79, 83, 89, 97};

struct Radicals {
  std::map<mpz_class, ExactKernel::FT> by_square_free_part;
};

Radicals& radicals() {
  static Radicals r;
  return r;
}

}  // namespace

ExactKernel::FT ExactKernel::from_rational(const mpq_class& q) { return FT(q); }

ExactKernel::FT ExactKernel::from_double(double d) {
  const auto in = parse_decimal(round_trip_text(d));
  if (!in) throw std::domain_error("from_double: " + round_trip_text(d) + " is not a finite number");
  return from_input(*in);
}

ExactKernel::FT ExactKernel::sqrt_of_rational(const mpq_class& q) {
  if (q < 0) throw std::domain_error("square root of a negative rational");
  if (q == 0) return FT(0);
  // sqrt(n/d) = sqrt(n*d) / d; write n*d = s^2 * r.
  mpz_class r = q.get_num() * q.get_den();
  mpz_class s = 1;
  for (unsigned p : kSmallPrimes) {
    const unsigned long p2 = static_cast<unsigned long>(p) * p;
    while (mpz_divisible_ui_p(r.get_mpz_t(), p2)) {
      r /= p2;
      s *= p;
    }
  }
  if (mpz_perfect_square_p(r.get_mpz_t())) {
    mpz_class root;
    mpz_sqrt(root.get_mpz_t(), r.get_mpz_t());
    mpq_class value(s * root, q.get_den());
    value.canonicalize();  // GMP's arithmetic requires canonical fractions
    return from_rational(value);
  }
  auto& table = radicals().by_square_free_part;
  auto it = table.find(r);
  if (it == table.end()) {
    it = table.emplace(r, ExactReal::radical(r)).first;
  }
  mpq_class factor(s, q.get_den());
  factor.canonicalize();
  return from_rational(factor) * it->second;
}

std::size_t ExactKernel::radical_count() { return radicals().by_square_free_part.size(); }

}  // namespace straightstrip
