// Points and vectors of 3-space over a kernel's number type. Mesh geometry stays in 3D:
// an unfolding is never materialised as 2D coordinates (that would chain constructions);
// directions are carried from face to face by the per-edge unfolding map (mesh.h).
#pragma once

#include "kernel/kernel.h"

#include <array>
#include <cmath>

namespace straightstrip {

template <Kernel K>
struct Vec3 {
  using FT = typename K::FT;
  FT x{0}, y{0}, z{0};

  Vec3() = default;
  Vec3(FT x_, FT y_, FT z_) : x(std::move(x_)), y(std::move(y_)), z(std::move(z_)) {}

  friend Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
  friend Vec3 operator*(const FT& s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }

  std::array<double, 3> to_double() const {
    return {K::to_double(x), K::to_double(y), K::to_double(z)};
  }
  // Euclidean norm, roughly: for tolerance scales, never for decisions or output. Under the
  // exact kernel it depends on how far the coordinates' enclosures were narrowed before.
  double approx_norm() const {
    const double a = K::approx(x), b = K::approx(y), c = K::approx(z);
    return std::sqrt(a * a + b * b + c * c);
  }
  // The Euclidean norm of the nearest doubles: the same whatever was asked of the coordinates
  // before, so it may steer the computation (a sampled direction's scale, a reach).
  double nearest_norm() const {
    const auto d = to_double();
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  }
};

// Whether a and b are one point by construction (K::same on every coordinate).
template <Kernel K>
bool same_point(const Vec3<K>& a, const Vec3<K>& b) {
  return K::same(a.x, b.x) && K::same(a.y, b.y) && K::same(a.z, b.z);
}

// Whether v is the zero vector, decided as a sign (exactly by the exact kernel; by the double
// kernel only for coordinates that are exactly 0, since a scale of 0 admits no tolerance). A
// cheap "apart" on any coordinate settles it before a zero proof is asked for.
template <Kernel K>
bool is_zero_vector(const Vec3<K>& v) {
  for (const auto* c : {&v.x, &v.y, &v.z}) {
    const auto apart = K::sign_if_apart(*c, 0.0);
    if (apart && *apart != Sign::zero) return false;
  }
  return K::sign(v.x, 0.0) == Sign::zero && K::sign(v.y, 0.0) == Sign::zero && K::sign(v.z, 0.0) == Sign::zero;
}

template <Kernel K>
typename K::FT dot(const Vec3<K>& a, const Vec3<K>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <Kernel K>
Vec3<K> cross(const Vec3<K>& a, const Vec3<K>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// Orientation of c relative to the directed line a->b inside a plane with normal n:
// positive when c is to the left (counter-clockwise seen from the tip of n).
template <Kernel K>
typename K::FT orientation_value(const Vec3<K>& a, const Vec3<K>& b, const Vec3<K>& c,
                                 const Vec3<K>& n) {
  return dot<K>(cross<K>(b - a, c - a), n);
}

}  // namespace straightstrip
