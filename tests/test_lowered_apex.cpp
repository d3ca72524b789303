// The lowered apex (docs/algorithm.md §11.11): the point at a given distance from an apex along
// the geodesic leaving it at right angles to the candidate's direction, towards S, and that
// direction carried there. On developable meshes the geodesic unfolds to a straight segment,
// so the closed forms of the plane and the cylinder are the oracles.
#include "mesh_builders.h"

#include "candidates/lowered_apex.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/incidence.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace straightstrip;
using namespace straightstrip::search;
using namespace straightstrip::test;

namespace {

// A point strictly inside face f: its corners weighted 0.2, 0.3 and 0.5.
template <Kernel K>
SurfacePoint<K> face_point(const Mesh<K>& mesh, int f) {
  const auto& t = mesh.face(f);
  const Vec3<K> x = K::from_double(0.2) * mesh.point(t[0]) + K::from_double(0.3) * mesh.point(t[1]) +
                    K::from_double(0.5) * mesh.point(t[2]);
  return locate_in_face(mesh, f, x);
}

}  // namespace

TEMPLATE_TEST_CASE("the lowered apex on the plane is the point at that distance on d's right, d unchanged",
                   "[candidates][lowered]", DoubleKernel, ExactKernel) {
  using K = TestType;
  const auto mesh = make_mesh<K>(flat_grid(10, 10));  // [0, 1]², normals +z
  const int f = 2 * (5 * 10 + 5);                      // a face near the middle
  const SurfacePoint<K> at = face_point(mesh, f);
  const Vec3<K> d{K::from_double(0.8), K::from_double(0.6), K::from_double(0)};
  DegeneracyLog log;
  const double L = 0.137;
  const auto lowered = lowered_apex(mesh, at, f, d, K::from_double(L), log);
  REQUIRE(lowered);
  // d's right, seen from +z: (0.6, −0.8).
  const auto a = at.xyz.to_double(), b = lowered->point.xyz.to_double();
  CHECK(b[0] - a[0] == Approx(0.6 * L).margin(1e-12));
  CHECK(b[1] - a[1] == Approx(-0.8 * L).margin(1e-12));
  CHECK(b[2] == Approx(0).margin(1e-15));
  const auto e = lowered->direction.to_double();
  const double n = std::hypot(e[0], e[1], e[2]);
  CHECK(e[0] / n == Approx(0.8).margin(1e-12));
  CHECK(e[1] / n == Approx(0.6).margin(1e-12));
  // The point lies in the face the answer names.
  const auto faces = incident_faces(mesh, lowered->point);
  CHECK(std::find(faces.begin(), faces.end(), lowered->face) != faces.end());
}

TEST_CASE("the lowered apex on a cylinder lies at that geodesic distance round it, d still along the axis",
          "[candidates][lowered]") {
  using K = DoubleKernel;
  // A prism of 40 columns over a half turn: the geodesic across the columns unrolls to a
  // straight segment, so the point L round the surface is L along the unrolled strip.
  const double r = 1, span = std::acos(-1.0);
  const int cols = 40;
  const auto mesh = make_mesh<K>(cylinder_prism(r, span, cols, 4, 1));
  const int f = 2 * (2 * cols + 10);  // row 2, column 10
  const SurfacePoint<K> at = face_point(mesh, f);
  const Vec3<K> up{0.0, 0.0, 1.0};  // along the axis
  DegeneracyLog log;
  const double chord = 2 * r * std::sin(span / cols / 2);
  const double L = 3.5 * chord;
  for (const double sign : {+1.0, -1.0}) {
    const auto lowered = lowered_apex(mesh, at, f, Vec3<K>(sign * up), L, log);
    REQUIRE(lowered);
    const auto a = at.xyz.to_double(), b = lowered->point.xyz.to_double();
    CHECK(b[2] == Approx(a[2]).margin(1e-12));  // the perpendicular to the axis stays at one height
    // Unrolled, the prism's columns are chords: the distance across them is L, measured
    // along the polygon of the prism's section.
    const auto column = [&](const std::array<double, 3>& p) {
      const double angle = std::atan2(p[1], p[0]);
      return angle / (span / cols);
    };
    const double moved = std::abs(column(b) - column(a)) * chord;
    // The column coordinate is linear in arclength along a chord only up to the chord's sag:
    // the angle of a point on a chord differs from its arclength share by at most
    // (1 − cos(θ/2)) of the chord, θ = span/cols, 2e-4 here.
    CHECK(moved == Approx(L).margin(2e-4 * chord * 5));
    // d's right with the outward normal: the point moves round in −sign·(angle) direction for
    // the prism's orientation; both ways are taken once, and they are opposite.
    const auto e = lowered->direction.to_double();
    CHECK(std::abs(e[2]) / std::hypot(e[0], e[1], e[2]) == Approx(1).margin(1e-12));
    CHECK(e[2] * sign > 0);
  }
}

TEST_CASE("the lowered apex is refused when the boundary comes first", "[candidates][lowered]") {
  using K = DoubleKernel;
  const auto mesh = make_mesh<K>(flat_grid(10, 10));
  const int f = 2 * (5 * 10 + 5);
  DegeneracyLog log;
  CHECK_FALSE(lowered_apex(mesh, face_point(mesh, f), f, Vec3<K>{1.0, 0.0, 0.0}, 0.9, log));
}
