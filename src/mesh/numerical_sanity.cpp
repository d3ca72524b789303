// Numerical sanity of an input mesh (numerical_sanity.h; docs/algorithm.md §0).
#include "mesh/numerical_sanity.h"

#include "kernel/double_kernel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

namespace straightstrip {
namespace {

using P3 = std::array<double, 3>;

P3 xyz(const RawMesh& mesh, int v) {
  const auto& p = mesh.points[v];
  return {p[0].nearest, p[1].nearest, p[2].nearest};
}

double distance(const P3& a, const P3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

double median(std::vector<double> values) {
  const auto mid = values.begin() + static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

void check_outliers(const RawMesh& mesh, double factor) {
  const int nv = static_cast<int>(mesh.points.size());
  P3 centre;
  for (int k = 0; k < 3; ++k) {
    std::vector<double> c(nv);
    for (int v = 0; v < nv; ++v) c[v] = mesh.points[v][k].nearest;
    centre[k] = median(std::move(c));
  }
  std::vector<double> d(nv);
  for (int v = 0; v < nv; ++v) d[v] = distance(xyz(mesh, v), centre);
  const double typical = median(d);
  const int far = static_cast<int>(std::max_element(d.begin(), d.end()) - d.begin());
  // Also catches a distance that overflowed to infinity: coordinates near 1e308 are finite.
  if (!(d[far] <= factor * typical))
    throw InputError(mesh.file + ": " + mesh.vertex_name(far) + " is out of scale with the rest of the mesh: " +
                     number(d[far]) + " from the median vertex, " + number(d[far] / typical) +
                     " times the median distance " + number(typical) + " of all vertices (limit " + number(factor) +
                     " times; a coordinate in another unit, or corrupt?); --allow-extreme-geometry skips this check");
}

// The corner angle of face f at its corner i, in double (atan2 of |e1 × e2| and e1 · e2).
double corner_angle(const RawMesh& mesh, const std::array<int, 3>& f, int i) {
  const P3 a = xyz(mesh, f[i]), b = xyz(mesh, f[(i + 1) % 3]), c = xyz(mesh, f[(i + 2) % 3]);
  const P3 e1{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const P3 n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  return std::atan2(std::hypot(n[0], n[1], n[2]), e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]);
}

void check_corner_angles(const RawMesh& mesh, const Topology& topology, double min_angle) {
  double smallest = min_angle;
  int face = -1, corner = -1;
  for (int f = 0; f < topology.num_faces(); ++f)
    for (int i = 0; i < 3; ++i)
      if (const double angle = corner_angle(mesh, topology.faces[f], i); !(angle >= smallest)) {
        smallest = angle;
        face = f;
        corner = i;
      }
  if (face < 0) return;
  const int v = topology.faces[face][corner];
  // After --triangulate the ids are the triangles' (docs/format.md), which have no line of their own.
  const bool as_read = topology.num_faces() == static_cast<int>(mesh.faces.size());
  const std::string name = as_read ? mesh.face_name(face) : "triangle " + std::to_string(face);
  throw InputError(mesh.file + ": " + name + " has a corner angle of " + number(smallest) +
                   " rad at " + mesh.vertex_name(v) + ", below " + number(min_angle) +
                   " rad, which the double kernel cannot tell from zero (a spike or a sliver): --kernel exact "
                   "resolves it, or --allow-extreme-geometry skips this check");
}

}  // namespace

double min_corner_angle_for(bool exact_kernel) { return exact_kernel ? 0 : DoubleKernel::kRelativeZero; }

void check_geometry_scale(const RawMesh& mesh, const Topology& topology, const GeometryLimits& limits) {
  if (mesh.points.empty()) return;
  check_outliers(mesh, limits.outlier_factor);
  if (limits.min_corner_angle > 0) check_corner_angles(mesh, topology, limits.min_corner_angle);
}

}  // namespace straightstrip
