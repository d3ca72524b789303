// Points on the mesh and polylines through them, in docs/format.md's three shapes: a vertex, a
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

// Geometry only: what a stage knows about a curve beyond its points (where a severed source
// bends, which of its points lie on its strips' level lines) is that stage's, and is passed to
// the next explicitly (tiling/severed_chain.h).
template <Kernel K>
struct Polyline {
  std::vector<SurfacePoint<K>> points;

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
