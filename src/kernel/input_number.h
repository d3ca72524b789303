// Input numbers, read exactly (docs/exactness.md).
//
// A coordinate written `0.1` in a mesh file is the rational 1/10, not the double nearest
// to it: the exact kernel sees 1/10, the double kernel sees the correctly rounded double.
// Both are kept so that one parse serves every kernel.
#pragma once

#include <gmpxx.h>

#include <optional>
#include <string>
#include <string_view>

namespace straightstrip {

struct InputNumber {
  mpq_class exact;     // the value the text denotes, exactly
  double nearest = 0;  // the double nearest to `exact` (correctly rounded)

  static InputNumber from_double(double d);
};

// Parses a decimal number in the C locale's syntax ("-1.25e-3", "7", ".5", "1E4") into the
// rational it denotes, exactly. Returns nullopt for anything else, including "nan", "inf",
// hexadecimal floats and trailing garbage: input files must hold finite decimal numbers.
std::optional<InputNumber> parse_decimal(std::string_view text);

// Writes a rational as the shortest exact decimal when its denominator is 2^a 5^b, otherwise
// as "p/q". Used for exact output fields and for generated meshes.
std::string exact_text(const mpq_class& q);

// Decimal text for a double that reads back to the same double (17 significant digits).
std::string round_trip_text(double d);

}  // namespace straightstrip
