// The degeneracy hook (thesis appendix A; Liu, Zhou & Hu 2007; ALGORITHM.md §8).
//
// Every predicate whose answer can be "exactly on" reports its degenerate outcome here with
// the mesh elements involved and the decision the algorithm took. The catalogue of
// window-on-vertex degeneracies and the double/exact divergence report are built on these
// records; algorithms never print.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace straightstrip {

enum class DegeneracyKind : std::uint8_t {
  user_point_on_vertex,    // the snapped user point is a mesh vertex
  user_point_on_edge,      // the snapped user point lies on an edge
  walk_through_vertex,     // a walk meets a vertex exactly
  walk_along_edge,         // a walk leaves a vertex along one of its edges
  flat_vertex,             // a vertex's total angle is exactly 2*pi
  window_edge_through_vertex,
  zero_width_window,
  upper_bound_corner_on_vertex,
  upper_bound_corner_on_edge,
  candidate_tangent,
  equal_area_tie,
};

std::string_view to_string(DegeneracyKind kind);

struct DegeneracyEvent {
  DegeneracyKind kind;
  std::vector<int> vertices;  // mesh vertex ids involved
  std::vector<int> faces;     // mesh face ids involved
  std::string decision;       // what the algorithm did with it, in words
};

class DegeneracyLog {
 public:
  void record(DegeneracyEvent event) { events_.push_back(std::move(event)); }
  const std::vector<DegeneracyEvent>& events() const { return events_; }
  std::size_t count(DegeneracyKind kind) const;
  std::size_t size() const { return events_.size(); }

 private:
  std::vector<DegeneracyEvent> events_;
};

}  // namespace straightstrip
