// Fuzz target: the exact decimal parser (docs/exactness.md: input numbers are read exactly).
//
// Besides never failing, an accepted text must mean what it says: its double is strtod's
// (correctly rounded), and the exact value written back by exact_text reads back to itself.
#include "fuzz_target.h"

#include "kernel/input_number.h"

#include <cmath>
#include <cstdlib>

namespace ss = straightstrip;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = ss::fuzz::as_text(data, size);
  const auto parsed = ss::parse_decimal(text);
  if (!parsed) return 0;
  if (!std::isfinite(parsed->nearest)) ss::fuzz::finding("accepted a non-finite number: " + text);
  if (parsed->nearest != std::strtod(text.c_str(), nullptr))
    ss::fuzz::finding("the double of '" + text + "' is not strtod's");
  const std::string written = ss::exact_text(parsed->exact);
  const auto again = ss::parse_decimal(written);
  if (!again || again->exact != parsed->exact)
    ss::fuzz::finding("'" + text + "' is written as '" + written + "', which does not read back to it");
  return 0;
}
