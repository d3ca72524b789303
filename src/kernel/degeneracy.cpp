#include "kernel/degeneracy.h"

#include <algorithm>

namespace straightstrip {

std::size_t DegeneracyLog::count(const DegeneracyKindValue& kind) const {
  return static_cast<std::size_t>(std::count_if(
      events_.begin(), events_.end(), [&kind](const DegeneracyEvent& e) { return e.kind == kind; }));
}

}  // namespace straightstrip
