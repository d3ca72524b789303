// The degeneracy hook (thesis appendix A; Liu, Zhou & Hu 2007; docs/algorithm.md §8).
//
// Every predicate whose answer can be "exactly on" reports its degenerate outcome here with
// the mesh elements involved and the decision the algorithm took. The catalogue of
// window-on-vertex degeneracies and the double/exact divergence report are built on these
// records; algorithms never print.
//
// The log knows no stage: each stage declares the kinds it records beside its own predicates
// (walk.h, windows.h, upper_bound.h, candidates/degeneracy_kinds.h), as constants in the
// namespace DegeneracyKind, which every one of those headers extends (a namespace, unlike an
// enum, is open), so that a call site reads DegeneracyKind::walk_through_vertex.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace straightstrip {

// A kind of degenerate event: a code, unique over all stages, which a checkpoint stores
// (tiling/checkpoint.cpp lists every stage's kinds by it), and the name reports and the
// tiling file write. Code 4 is retired (a flat vertex, Θ exactly 2π, was never recorded:
// the mesh classifies it, and the stages branch on the class).
struct DegeneracyKindValue {
  std::uint8_t code = 0;
  std::string_view name;
  friend constexpr bool operator==(const DegeneracyKindValue& a, const DegeneracyKindValue& b) {
    return a.code == b.code;
  }
};

namespace DegeneracyKind {}  // extended by each stage's header

inline std::string_view to_string(const DegeneracyKindValue& kind) { return kind.name; }

struct DegeneracyEvent {
  DegeneracyKindValue kind;
  std::vector<int> vertices;  // mesh vertex ids involved
  std::vector<int> faces;     // mesh face ids involved
  std::string decision;       // what the algorithm did with it, in words
};

class DegeneracyLog {
 public:
  void record(DegeneracyEvent event) { events_.push_back(std::move(event)); }
  const std::vector<DegeneracyEvent>& events() const { return events_; }
  std::size_t count(const DegeneracyKindValue& kind) const;
  std::size_t size() const { return events_.size(); }

 private:
  std::vector<DegeneracyEvent> events_;
};

}  // namespace straightstrip
