// Points on the mesh and polylines through them, in FORMAT.md's three shapes: a vertex, a
// point on an edge, a point inside a face. Every curve of the pipeline (source geodesic S,
// upper bound U, candidates N) is a sequence of these with exact coordinates.
#pragma once

#include "kernel/kernel.h"
#include "kernel/vector.h"

#include <array>
#include <cmath>
#include <vector>

namespace straightstrip {

enum class PointKind { vertex, edge, face };

template <Kernel K>
struct SurfacePoint {
  using FT = typename K::FT;
  PointKind kind = PointKind::face;
  int vertex = -1;    // kind == vertex
  int halfedge = -1;  // kind == edge: the point (1−t)·source + t·target, 0 < t < 1
  FT t{0};
  int face = -1;      // kind == face (and, for the other kinds, some incident face)
  std::array<FT, 3> bary{FT(0), FT(0), FT(0)};  // kind == face, over face(f)'s corners
  Vec3<K> xyz;        // exact position
};

// A point of a severed chain that lies, by construction, exactly δ (the strip width) from
// the line of one of its own segments, as developed into some face: it was a point of the
// upper bound of the curve the chain was severed from, on the level line of a window of a
// segment the chain keeps (or of one on the same straight run). The development is the one
// the window engine makes: from `face` (where the segment lies) across `crossings` (entry
// halfedges, in order), so a window of the chain's propagation reached that way has a level
// line through the point, which the upper bound need not prove (upper_bound.cpp).
struct LevelPoint {
  std::size_t index = 0;    // in Polyline::points
  std::size_t segment = 0;  // points[segment] to points[segment + 1]
  int face = -1;            // the segment's face
  std::vector<int> crossings;
};

template <Kernel K>
struct Polyline {
  std::vector<SurfacePoint<K>> points;
  // A severed source (thesis 3.5; ALGORITHM.md §5) is a chain of geodesic segments: the
  // indices of the points where two of them join (where the chain bends: inside a face, on
  // an edge the parent ran along, or at one of the parent's vertices).
  // Empty for a geodesic. Kept in increasing order.
  std::vector<size_t> joints;
  // A severed source's points on its own strips' level lines. Empty for a geodesic.
  std::vector<LevelPoint> level_points;

  // Euclidean length of the polyline (each segment lies in one face, so this is its length
  // on the mesh), in double.
  double length() const {
    double total = 0;
    for (size_t i = 1; i < points.size(); ++i) {
      const auto a = points[i - 1].xyz.to_double(), b = points[i].xyz.to_double();
      total += std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
    }
    return total;
  }
};

}  // namespace straightstrip
