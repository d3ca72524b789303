// Numerical sanity of an input mesh, checked before any work starts (docs/algorithm.md §0:
// bad input is refused with a message naming the element; docs/exactness.md on what doubles
// can tell apart).
//
// A mesh can be a valid disk and still be absurd: one coordinate typed in the wrong unit, or
// corrupted into −8e11, makes a spike whose corner angles no double resolves, and the double
// kernel then fails deep inside a walk. These checks refuse such meshes up front, naming the
// vertex or face and the numbers; a user who means it can skip them (`--allow-extreme-geometry`).
#pragma once

#include "mesh/raw_mesh.h"
#include "mesh/topology.h"

namespace straightstrip {

struct GeometryLimits {
  // A vertex is out of scale when its distance from the median vertex (the coordinate-wise
  // median) exceeds this many times the median of all vertices' distances from it. Not a
  // tolerance: no mesh an exporter writes comes near it (a graded mesh refined a thousandfold
  // still does not), while a coordinate in the wrong unit or corrupted does.
  double outlier_factor = 1e6;
  // Corner angles below this many radians are refused for the double kernel, which takes
  // values below DoubleKernel::kRelativeZero of their scale for zero (docs/exactness.md): such
  // an angle is one it cannot tell from no angle at all. 0 skips the check (the exact kernel
  // resolves every angle exactly).
  double min_corner_angle = 0;
};

// The limit for kernel K's corner angles: DoubleKernel::kRelativeZero for doubles, none
// for the exact kernel.
double min_corner_angle_for(bool exact_kernel);

// Throws InputError for the first vertex out of scale (the outlier farthest out), then for
// the smallest corner angle below the limit, naming the vertex or face and the numbers.
void check_geometry_scale(const RawMesh& mesh, const Topology& topology, const GeometryLimits& limits);

}  // namespace straightstrip
