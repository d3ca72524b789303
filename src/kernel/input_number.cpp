#include "kernel/input_number.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace straightstrip {

InputNumber InputNumber::from_double(double d) {
  InputNumber n;
  n.exact = mpq_class(d);  // exact: every finite double is a dyadic rational
  n.nearest = d;
  return n;
}

std::optional<InputNumber> parse_decimal(std::string_view text) {
  size_t i = 0;
  const size_t n = text.size();
  bool negative = false;
  if (i < n && (text[i] == '+' || text[i] == '-')) negative = text[i++] == '-';
  std::string digits;  // mantissa digits without the point
  long fraction_digits = 0;
  bool any_digit = false;
  while (i < n && text[i] >= '0' && text[i] <= '9') { digits += text[i++]; any_digit = true; }
  if (i < n && text[i] == '.') {
    ++i;
    while (i < n && text[i] >= '0' && text[i] <= '9') {
      digits += text[i++];
      ++fraction_digits;
      any_digit = true;
    }
  }
  if (!any_digit) return std::nullopt;
  long exponent = 0;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    bool exp_negative = false;
    if (i < n && (text[i] == '+' || text[i] == '-')) exp_negative = text[i++] == '-';
    bool any_exp = false;
    while (i < n && text[i] >= '0' && text[i] <= '9') {
      if (exponent < 100000) exponent = exponent * 10 + (text[i] - '0');
      ++i;
      any_exp = true;
    }
    if (!any_exp) return std::nullopt;
    if (exp_negative) exponent = -exponent;
  }
  if (i != n) return std::nullopt;
  // A decimal exponent this large cannot be a sensible mesh coordinate, and 10^100000 would
  // only waste memory; such text is refused like "inf".
  const long scale = exponent - fraction_digits;
  if (scale > 4000 || scale < -4000) return std::nullopt;

  mpz_class mantissa(digits.empty() ? std::string("0") : digits, 10);
  mpz_class power;
  mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(scale < 0 ? -scale : scale));
  InputNumber out;
  out.exact = scale >= 0 ? mpq_class(mantissa * power) : mpq_class(mantissa, power);
  out.exact.canonicalize();
  if (negative) out.exact = -out.exact;
  // strtod rounds correctly (glibc), which mpq_get_d (truncating) does not.
  const std::string copy(text);
  out.nearest = std::strtod(copy.c_str(), nullptr);
  if (!std::isfinite(out.nearest)) return std::nullopt;
  return out;
}

std::string exact_text(const mpq_class& q) {
  mpz_class den = q.get_den();
  unsigned long twos = 0, fives = 0;
  while (mpz_divisible_ui_p(den.get_mpz_t(), 2)) { den /= 2; ++twos; }
  while (mpz_divisible_ui_p(den.get_mpz_t(), 5)) { den /= 5; ++fives; }
  if (den != 1) return q.get_str();
  const unsigned long places = twos > fives ? twos : fives;
  mpz_class ten_pow;
  mpz_ui_pow_ui(ten_pow.get_mpz_t(), 10, places);
  mpz_class scaled = q.get_num() * ten_pow / q.get_den();  // exact division
  const bool negative = scaled < 0;
  if (negative) scaled = -scaled;
  const std::string digits = scaled.get_str();
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on string insert and on `"-" + s`.
  std::string out;
  if (negative) out.push_back('-');
  if (places == 0) {
    out.append(digits);
  } else if (digits.size() <= places) {
    out.append("0.");
    out.append(places - digits.size(), '0');
    out.append(digits);
  } else {
    out.append(digits, 0, digits.size() - places);
    out.push_back('.');
    out.append(digits, digits.size() - places, places);
  }
  return out;
}

std::string round_trip_text(double d) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", d);
  return buffer;
}

}  // namespace straightstrip
