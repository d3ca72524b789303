#include "kernel/degeneracy.h"

#include <algorithm>

namespace straightstrip {

std::string_view to_string(DegeneracyKind kind) {
  switch (kind) {
    case DegeneracyKind::user_point_on_vertex: return "user_point_on_vertex";
    case DegeneracyKind::user_point_on_edge: return "user_point_on_edge";
    case DegeneracyKind::walk_through_vertex: return "walk_through_vertex";
    case DegeneracyKind::walk_along_edge: return "walk_along_edge";
    case DegeneracyKind::flat_vertex: return "flat_vertex";
    case DegeneracyKind::window_edge_through_vertex: return "window_edge_through_vertex";
    case DegeneracyKind::zero_width_window: return "zero_width_window";
    case DegeneracyKind::upper_bound_corner_on_vertex: return "upper_bound_corner_on_vertex";
    case DegeneracyKind::upper_bound_corner_on_edge: return "upper_bound_corner_on_edge";
    case DegeneracyKind::candidate_tangent: return "candidate_tangent";
    case DegeneracyKind::equal_area_tie: return "equal_area_tie";
  }
  return "unknown";
}

std::size_t DegeneracyLog::count(DegeneracyKind kind) const {
  return static_cast<std::size_t>(std::count_if(
      events_.begin(), events_.end(), [kind](const DegeneracyEvent& e) { return e.kind == kind; }));
}

}  // namespace straightstrip
