// Points on the mesh and polylines through them, in FORMAT.md's three shapes: a vertex, a
// point on an edge, a point inside a face. Every curve of the pipeline (source geodesic S,
// upper bound U, candidates N) is a sequence of these with exact coordinates.
#pragma once

#include "kernel/kernel.h"
#include "kernel/vector.h"

#include <array>
#include <cmath>
#include <utility>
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

// A point of a polyline that lies, by construction, on the line of one face's plane at
// distance δ (the strip width) from the line through `source_point` with normal `axis`
// (|axis| = 1/inv_norm), on the side it points to: the level line of a window of a previous
// step (upper_bound.h). Kept as that window's own numbers, so that a window of the next step
// developed the same way (the same expressions) is known to hold the point.
template <Kernel K>
struct LevelPoint {
  std::size_t index = 0;  // in Polyline::points
  int face = -1;
  Vec3<K> source_point, axis;
  typename K::FT inv_norm{0};
};

// A segment of a severed chain that is part of a segment of the curve it was severed from:
// the line it lies on, as that curve's two points (their own numbers), so that the windows
// of its strip are the very expressions the earlier curve's were (windows.cpp).
template <Kernel K>
struct SegmentLine {
  std::size_t segment = 0;  // points[segment] to points[segment + 1]
  Vec3<K> from, to;         // on its line, in its direction
};

template <Kernel K>
struct Polyline {
  std::vector<SurfacePoint<K>> points;
  // A severed source (thesis 3.5; ALGORITHM.md §5) is a chain of geodesic segments: the
  // indices of the points where two of them join (where the chain bends: inside a face, on
  // an edge the parent ran along, or at one of the parent's vertices).
  // Empty for a geodesic. Kept in increasing order.
  std::vector<size_t> joints;
  // A severed source's points on its own strips' level lines (upper_bound.cpp says why).
  // Empty for a geodesic.
  std::vector<LevelPoint<K>> level_points;
  // Segments that lie on a longer segment of an earlier curve (a severed chain's), in
  // increasing order. Empty for a geodesic.
  std::vector<SegmentLine<K>> segment_lines;
  // The line segment i lies on, as two of its points in its direction.
  std::pair<const Vec3<K>*, const Vec3<K>*> line_of(std::size_t i) const {
    for (const SegmentLine<K>& l : segment_lines)
      if (l.segment == i) return {&l.from, &l.to};
    return {&points[i].xyz, &points[i + 1].xyz};
  }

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
