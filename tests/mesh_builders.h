// Small meshes built by the tests themselves, independent of the generators, so that each
// test controls the exact coordinates its closed form relies on.
#pragma once

#include "kernel/input_number.h"
#include "mesh/mesh.h"
#include "mesh/raw_mesh.h"
#include "mesh/topology.h"

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace straightstrip::test {

constexpr double kPi = 3.14159265358979323846;

inline InputNumber exact(const std::string& text) { return *parse_decimal(text); }

// The exact value of the 17-digit decimal nearest to d: what a mesh file would hold.
inline InputNumber decimal(double d) { return *parse_decimal(round_trip_text(d)); }

inline InputNumber rational(const mpq_class& q) {
  InputNumber n;
  n.exact = q;
  n.nearest = q.get_d();
  return n;
}

inline RawMesh raw_from(std::vector<std::array<InputNumber, 3>> points, std::vector<std::vector<int>> faces,
                        const std::string& name) {
  RawMesh raw;
  raw.file = name;
  raw.points = std::move(points);
  raw.faces = std::move(faces);
  raw.point_line.assign(raw.points.size(), 0);
  raw.face_line.assign(raw.faces.size(), 0);
  return raw;
}

// Quads (i, j) of an (m+1)×(k+1) vertex grid split along one diagonal, counter-clockwise
// seen from +z when the vertex map is orientation-preserving.
inline std::vector<std::vector<int>> grid_faces(int m, int k) {
  std::vector<std::vector<int>> faces;
  auto id = [&](int i, int j) { return j * (m + 1) + i; };
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < m; ++i) {
      faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return faces;
}

// Flat grid in z = 0 with spacing `spacing` (a decimal, so the grid is exactly regular).
inline RawMesh flat_grid(int m, int k, const std::string& spacing = "0.1") {
  const mpq_class h = exact(spacing).exact;
  std::vector<std::array<InputNumber, 3>> points;
  for (int j = 0; j <= k; ++j)
    for (int i = 0; i <= m; ++i) points.push_back({rational(h * i), rational(h * j), rational(0)});
  return raw_from(std::move(points), grid_faces(m, k), "test:flat_grid");
}

// A prism approximating the cylinder x² + y² = r² over angles [0, span] and z in [0, height]:
// its faces are planar, so it unrolls isometrically onto a strip of width cols·chord.
inline RawMesh cylinder_prism(double r, double span, int cols, int rows, double height) {
  std::vector<std::array<InputNumber, 3>> points;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) {
      const double a = span * i / cols;
      points.push_back({decimal(r * std::cos(a)), decimal(r * std::sin(a)), decimal(height * j / rows)});
    }
  return raw_from(std::move(points), grid_faces(cols, rows), "test:cylinder");
}

// Part of a cone with apex at the origin, axis +z and half-angle `half_angle`, between slant
// distances rho0 and rho1 and angles [0, span]. Generators are edges, so the trapezoids are
// planar and the patch unrolls onto a planar sector.
inline RawMesh cone_patch(double half_angle, double rho0, double rho1, double span, int cols, int rows) {
  std::vector<std::array<InputNumber, 3>> points;
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) {
      const double rho = rho0 + (rho1 - rho0) * j / rows;
      const double a = span * i / cols;
      const double rr = rho * std::sin(half_angle);
      points.push_back({decimal(rr * std::cos(a)), decimal(rr * std::sin(a)), decimal(rho * std::cos(half_angle))});
    }
  return raw_from(std::move(points), grid_faces(cols, rows), "test:cone");
}

// An apex vertex 0 over a ring of n vertices of radius 1 at heights z_i (alternating
// ±saddle_amplitude when that is non-zero): spherical when apex_height > 0 and the ring is
// flat; saddle when the ring alternates and the apex sits at 0.
inline RawMesh vertex_star(int n, double apex_height, double saddle_amplitude) {
  std::vector<std::array<InputNumber, 3>> points;
  points.push_back({rational(0), rational(0), decimal(apex_height)});
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    const double z = saddle_amplitude * (i % 2 == 0 ? 1 : -1);
    points.push_back({decimal(std::cos(a)), decimal(std::sin(a)), decimal(z)});
  }
  std::vector<std::vector<int>> faces;
  for (int i = 0; i < n; ++i) faces.push_back({0, 1 + i, 1 + (i + 1) % n});
  return raw_from(std::move(points), faces, "test:star");
}

// The 10×10 grid of spacing 0.1 with its diagonals mirrored about the column x = 0.5 (so that
// the mesh is symmetric under x ↦ 1 − x) and vertex (i, j) at height `heights[{i, j}]` (0 elsewhere).
inline RawMesh mirrored_grid(const std::map<std::pair<int, int>, std::string>& heights) {
  const int m = 10;
  const mpq_class h(1, 10);
  std::vector<std::array<InputNumber, 3>> points;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i) {
      const auto z = heights.find({i, j});
      points.push_back({rational(h * i), rational(h * j), z != heights.end() ? exact(z->second) : rational(mpq_class(0))});
    }
  std::vector<std::vector<int>> faces;
  auto id = [&](int i, int j) { return j * (m + 1) + i; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      if (i < m / 2) {
        faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        faces.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        faces.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  return raw_from(std::move(points), std::move(faces), "test:mirrored_grid");
}
// ... with vertex (i, j) alone raised by `height`.
inline RawMesh mirrored_grid(int raised_i, int raised_j, const std::string& height) {
  return mirrored_grid({{{raised_i, raised_j}, height}});
}

// The valley z = (y − 0.5)² sampled on mirrored_grid: developable (every vertex flat; the rows
// y = const and the columns x = const are geodesics), its rows of faces tilted differently
// (face normals with several irrational lengths, so an exact zero between two of its lines
// needs a proof, not a rational compare).
inline RawMesh valley_grid() {
  std::map<std::pair<int, int>, std::string> heights;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) heights[{i, j}] = ((j - 5) * (j - 5) < 10 ? "0.0" : "0.") + std::to_string((j - 5) * (j - 5));
  return mirrored_grid(heights);
}

// The id of vertex (i, j) of mirrored_grid.
inline int mirrored_grid_vertex(int i, int j) { return j * 11 + i; }

// A generic curved mesh: a 16×12 grid, rows sheared by a small irregular offset and lifted by
// a smooth bump (no flat vertices, no symmetry): where the two kernels must agree.
inline RawMesh bump_grid() {
  std::vector<std::array<InputNumber, 3>> points;
  const int m = 16, k = 12;
  for (int j = 0; j <= k; ++j)
    for (int i = 0; i <= m; ++i) {
      const double x = i / 8.0, y = j / 8.0;
      points.push_back({decimal(x + 0.013 * std::sin(7.0 * j)), decimal(y), decimal(0.2 * std::sin(x) * std::cos(1.3 * y))});
    }
  return raw_from(std::move(points), grid_faces(m, k), "test:bump");
}

// The exact value of a double as the kernel's number.
template <Kernel K>
typename K::FT from_double(double d) {
  if constexpr (K::is_exact) {
    return typename K::FT(mpq_class(d));
  } else {
    return d;
  }
}

template <Kernel K>
Mesh<K> make_mesh(const RawMesh& raw) {
  RawMesh copy = raw;
  Topology topology = build_disk_topology(copy);
  return Mesh<K>(std::move(copy), std::move(topology));
}

inline std::array<InputNumber, 3> triple(double x, double y, double z) {
  return {decimal(x), decimal(y), decimal(z)};
}
inline std::array<InputNumber, 3> triple(const std::string& x, const std::string& y, const std::string& z) {
  return {exact(x), exact(y), exact(z)};
}

}  // namespace straightstrip::test
