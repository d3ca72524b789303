// The lowered apex (docs/algorithm.md §11.12): a candidate through a convex corner of U that
// passes farther than δ from a point of S (where S bends towards the side, at a joint or a
// spherical vertex) is traced again through a point nearer S, in the direction carried there.
#pragma once

#include "kernel/degeneracy.h"
#include "mesh/mesh.h"
#include "mesh/surface_point.h"

#include <optional>

namespace straightstrip::search {

// How often one candidate is lowered again while it still misses S (each step moves the apex
// by the last miss, and the miss shrinks with the step: two steps were enough on the bench).
constexpr int kLoweringSteps = 3;
// The apex is lowered by the miss times this. Moving N by e towards S brings a corner of S
// nearer by e · cos θ only (θ: the angle at N between its normal and the shortest path to the
// corner), so a lowering by the miss alone leaves a residue, far below δ but positive, which
// the exact kernel refuses again; the sixteenth more covers θ up to 20°, and costs area
// e · length(N) / 16.
constexpr double kLoweringOvershoot = 1.0625;

template <Kernel K>
struct LoweredApex {
  SurfacePoint<K> point;
  int face = -1;
  Vec3<K> direction;  // the walking direction carried from the apex along the perpendicular
};

// The point `length` along the geodesic from `at` (in `face`) that leaves at right angles to
// d on d's right (where S lies: the candidate ahead of its apex runs with S on its right),
// with d carried there (the straightest walk keeps angles, so turning its arrival direction
// back by the right angle carries d). Nullopt when that geodesic reaches the boundary first
// or cannot be walked.
template <Kernel K>
std::optional<LoweredApex<K>> lowered_apex(const Mesh<K>& mesh, const SurfacePoint<K>& at, int face,
                                           const Vec3<K>& d, const typename K::FT& length, DegeneracyLog& log);

}  // namespace straightstrip::search
