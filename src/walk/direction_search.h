// Directions through the user's point whose source geodesic S does not cross itself (thesis
// 3.1 takes S as given; docs/algorithm.md §2: S must span the mesh without meeting itself).
// When S crosses itself the user needs the nearest directions that work, and `--direction
// auto` needs the one that gives the longest S: both come from tracing S every few degrees
// in the tangent plane at the point.
#pragma once

#include "walk/walk.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace straightstrip {

// The search's step, in degrees: 36 directions through the point (θ and θ + 180° give the
// same S), fine enough that one in a range of good directions several steps wide is found.
inline constexpr int kDirectionStepDegrees = 5;

struct DirectionTrial {
  int degrees = 0;                    // from the reference direction, counter-clockwise about N, in (−90, 90]
  std::array<double, 3> direction{};  // unit, in the tangent plane at the point
  bool crosses = false;               // S crosses itself (or fails otherwise) along it
  double length = 0;                  // S's length when it does not
};

// S traced along every kDirectionStepDegrees from `reference` (projected into the tangent
// plane at the snapped point: the plane of the face S starts in along `reference`).
template <Kernel K>
std::vector<DirectionTrial> scan_directions(const Mesh<K>& mesh, const std::array<InputNumber, 3>& point,
                                            const std::array<InputNumber, 3>& reference);

// The trials that do not cross, nearest first by angle: the nearest counter-clockwise (+)
// and the nearest clockwise (−) one, when there are such.
std::vector<DirectionTrial> nearest_good_directions(const std::vector<DirectionTrial>& trials);

// "nearest directions whose S does not cross itself: +15° (x,y,z), −20° (x,y,z)", or a
// sentence saying that none of the searched directions works.
std::string good_directions_text(const std::vector<DirectionTrial>& trials);

// The trial with the longest S that does not cross itself (the smallest |angle| on ties,
// then the positive one); nullopt when every direction crosses.
std::optional<DirectionTrial> longest_good_direction(const std::vector<DirectionTrial>& trials);

// trace_source_geodesic, but a SelfCrossing is rethrown with the nearest good directions
// appended to its message (same crossing point, face and passes).
template <Kernel K>
SourceGeodesic<K> trace_source_geodesic_or_suggest(const Mesh<K>& mesh, const std::array<InputNumber, 3>& point,
                                                   const std::array<InputNumber, 3>& direction, DegeneracyLog& log,
                                                   const WalkOptions& options = {});

}  // namespace straightstrip
