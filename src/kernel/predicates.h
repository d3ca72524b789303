// The geometric predicates every stage asks (thesis 3.1-3.3, App. A): signs of turns and
// orientations in a face's plane, each with the scale its terms have. They are the only place
// that builds a sign from a cross product, so that a tolerance (double kernel) or an exact
// decision (exact kernel) is taken the same way everywhere (docs/exactness.md).
#pragma once

#include "kernel/vector.h"

namespace straightstrip {

// Sign of the turn from direction a to direction b seen from the tip of the normal n:
// positive when b is counter-clockwise of a. The scale is |a| |b| |n|.
template <Kernel K>
Sign turn_sign(const Vec3<K>& a, const Vec3<K>& b, const Vec3<K>& n) {
  return K::sign(dot<K>(cross<K>(a, b), n), a.approx_norm() * b.approx_norm() * n.approx_norm());
}

// turn_sign with the scale the caller has already (the same |a| |b| |n|, or a bound of it
// computed once for several turns).
template <Kernel K>
Sign turn_sign(const Vec3<K>& a, const Vec3<K>& b, const Vec3<K>& n, double scale) {
  return K::sign(dot<K>(cross<K>(a, b), n), scale);
}

// Orientation of c relative to the directed line a->b in the plane with normal n: positive
// when c is to the left (counter-clockwise seen from the tip of n). The scale is
// |b - a| |c - a| |n|.
template <Kernel K>
Sign orientation(const Vec3<K>& a, const Vec3<K>& b, const Vec3<K>& c, const Vec3<K>& n) {
  return K::sign(orientation_value<K>(a, b, c, n), (b - a).approx_norm() * (c - a).approx_norm() * n.approx_norm());
}

}  // namespace straightstrip
