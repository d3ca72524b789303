// The shared predicates (kernel/predicates.h; thesis appendix A, docs/exactness.md): turn and
// orientation signs on a hand-made triangle in a tilted plane, under both kernels, with an exact
// zero that is not a double, and the scale that only the double kernel reads.
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "kernel/predicates.h"

#include <catch2/catch.hpp>

using namespace straightstrip;

namespace {
template <Kernel K>
Vec3<K> vec(long x, long y, long z) {
  return {K::from_int(x), K::from_int(y), K::from_int(z)};
}
}  // namespace

TEMPLATE_TEST_CASE("turn and orientation signs on a triangle, with an exact zero", "[kernel][predicates]",
                   DoubleKernel, ExactKernel) {
  using K = TestType;
  using FT = typename K::FT;
  // A = 0, B = (2, 0, 1), C = (0, 3, 1): (B − A) × (C − A) = (−3, −2, 6) = n, |n|² = 49, so A, B,
  // C run counter-clockwise seen from the tip of n.
  const Vec3<K> A = vec<K>(0, 0, 0), B = vec<K>(2, 0, 1), C = vec<K>(0, 3, 1), n = vec<K>(-3, -2, 6);
  CHECK(orientation<K>(A, B, C, n) == Sign::positive);
  CHECK(orientation<K>(A, C, B, n) == Sign::negative);
  CHECK(orientation<K>(B, C, A, n) == Sign::positive);  // cyclic
  CHECK(orientation<K>(A, B, C, -n) == Sign::negative);  // seen from the other side
  CHECK(turn_sign<K>(B - A, C - A, n) == Sign::positive);
  CHECK(turn_sign<K>(C - A, B - A, n) == Sign::negative);
  // M = A + (B − A)/3 = (2/3, 0, 1/3) lies on line AB: exactly under the exact kernel; in
  // doubles its coordinates are rounded, and the value is within the tolerance of zero.
  const FT third = K::from_int(1) / K::from_int(3);
  const Vec3<K> M = A + third * (B - A);
  CHECK(orientation<K>(A, B, M, n) == Sign::zero);
  CHECK(orientation<K>(A, M, C, n) == Sign::positive);  // A → M runs along A → B
  CHECK(turn_sign<K>(B - A, M - A, n) == Sign::zero);
  CHECK(turn_sign<K>(B - A, A - B, n) == Sign::zero);  // opposite directions do not turn
  // The given scale: |n|² = 49 against 10^12, below the double kernel's relative tolerance
  // (1e-10) and so zero there; the exact kernel reads no scale.
  CHECK(turn_sign<K>(B - A, C - A, n, 1e12) == (K::is_exact ? Sign::positive : Sign::zero));
  CHECK(turn_sign<K>(B - A, C - A, n, 1.0) == Sign::positive);
}
