// The area between S and a neighbour N (thesis 3.3; docs/algorithm.md §12), summed face by
// face, against areas written out by hand on a flat 2 × 1 rectangle meshed as a 20 × 10 grid,
// under both kernels (the sum is in double under both: the two must agree to rounding).
#include "mesh_builders.h"

#include "candidates/candidates.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "walk/walk.h"

#include <catch2/catch.hpp>

using namespace straightstrip;
using namespace straightstrip::test;

namespace {

template <Kernel K>
struct Rectangle {
  Mesh<K> mesh = make_mesh<K>(flat_grid(20, 10, "0.1"));  // [0, 2] × [0, 1]
  DegeneracyLog log;
  Polyline<K> line(const char* x, const char* y, const char* dx, const char* dy) {
    return trace_source_geodesic(mesh, triple(x, y, "0"), triple(dx, dy, "0"), log).curve;
  }
};

}  // namespace

TEMPLATE_TEST_CASE("area: the rectangle between two parallel lines", "[area]", DoubleKernel, ExactKernel) {
  Rectangle<TestType> R;
  const auto S = R.line("1", "0.25", "1", "0");
  // Side +1 (above S), N along +x as the search orients it: 2 × (0.75 − 0.25).
  CHECK(area_between(R.mesh, S, R.line("1", "0.75", "1", "0"), +1) == Approx(1.0).epsilon(1e-12));
  // Side −1 (below S), N along −x: 2 × (0.25 − 0.05).
  CHECK(area_between(R.mesh, S, R.line("1", "0.05", "-1", "0"), -1) == Approx(0.4).epsilon(1e-12));
}

TEMPLATE_TEST_CASE("area: the trapezoid under a sloping line", "[area]", DoubleKernel, ExactKernel) {
  Rectangle<TestType> R;
  const auto S = R.line("1", "0.25", "1", "0");
  // N: y = 0.5 + 0.1 x, through grid vertices; 0.25 above S at x = 0 and 0.45 at x = 2, so
  // 2 × (0.25 + 0.45)/2.
  CHECK(area_between(R.mesh, S, R.line("1", "0.6", "1", "0.1"), +1) == Approx(0.7).epsilon(1e-12));
}

TEMPLATE_TEST_CASE("area: a neighbour along S encloses nothing", "[area]", DoubleKernel, ExactKernel) {
  Rectangle<TestType> R;
  const auto S = R.line("1", "0.25", "1", "0");
  CHECK(area_between(R.mesh, S, S, +1) == Approx(0).margin(1e-12));
}
