// The geometric predicates every stage asks (thesis 3.1-3.3, App. A): signs of turns and
// orientations in a face's plane, each with the scale its terms have. They are the only place
// that builds a sign from a cross product, so that a tolerance (double kernel) or an exact
// decision (exact kernel) is taken the same way everywhere (docs/exactness.md).
#pragma once

#include "kernel/enclosure.h"
#include "kernel/vector.h"

#include <optional>

namespace straightstrip {

namespace predicates_detail {
// K::sign(value, scale()), the scale computed only for a kernel that uses it: an exact kernel
// decides without one, and the norms cost it an enclosure each.
template <Kernel K, class Scale>
Sign sign_at(const typename K::FT& value, Scale&& scale) {
  if constexpr (K::is_exact) {
    return K::sign(value, 0.0);
  } else {
    return K::sign(value, scale());
  }
}
}  // namespace predicates_detail

// A vector's coordinates' double enclosures (exact kernels only: K::enclose).
template <Kernel K>
Enclosure3 enclose(const Vec3<K>& v) {
  return {K::enclose(v.x), K::enclose(v.y), K::enclose(v.z)};
}

// The sign of the turn from a to b seen from n when the enclosures decide it, before any exact
// value is made; nullopt when they do not, and always for an inexact kernel (whose sign has a
// tolerance that a filter would bypass).
inline std::optional<Sign> enclosed_turn_sign(const Enclosure3& a, const Enclosure3& b, const Enclosure3& n) {
  const auto s = dot(cross(a, b), n).sign();
  return s ? std::optional<Sign>(static_cast<Sign>(*s)) : std::nullopt;
}
template <Kernel K>
std::optional<Sign> enclosed_turn_sign(const Vec3<K>& a, const Vec3<K>& b, const Vec3<K>& n) {
  if constexpr (K::is_exact) return enclosed_turn_sign(enclose<K>(a), enclose<K>(b), enclose<K>(n));
  return std::nullopt;
}

// Sign of the turn from direction a to direction b seen from the tip of the normal n:
// positive when b is counter-clockwise of a. The scale is |a| |b| |n|.
template <Kernel K>
Sign turn_sign(const Vec3<K>& a, const Vec3<K>& b, const Vec3<K>& n) {
  if (const auto s = enclosed_turn_sign<K>(a, b, n)) return *s;
  return predicates_detail::sign_at<K>(dot<K>(cross<K>(a, b), n),
                                       [&] { return a.approx_norm() * b.approx_norm() * n.approx_norm(); });
}

// turn_sign with the scale the caller has already (the same |a| |b| |n|, or a bound of it
// computed once for several turns).
template <Kernel K>
Sign turn_sign(const Vec3<K>& a, const Vec3<K>& b, const Vec3<K>& n, double scale) {
  if (const auto s = enclosed_turn_sign<K>(a, b, n)) return *s;
  return K::sign(dot<K>(cross<K>(a, b), n), scale);
}

// Orientation of c relative to the directed line a->b in the plane with normal n: positive
// when c is to the left (counter-clockwise seen from the tip of n). The scale is
// |b - a| |c - a| |n|.
template <Kernel K>
Sign orientation(const Vec3<K>& a, const Vec3<K>& b, const Vec3<K>& c, const Vec3<K>& n) {
  if constexpr (K::is_exact) {
    const Enclosure3 ea = enclose<K>(a);
    if (const auto s = enclosed_turn_sign(enclose<K>(b) - ea, enclose<K>(c) - ea, enclose<K>(n))) return *s;
  }
  return predicates_detail::sign_at<K>(orientation_value<K>(a, b, c, n), [&] {
    return (b - a).approx_norm() * (c - a).approx_norm() * n.approx_norm();
  });
}

}  // namespace straightstrip
