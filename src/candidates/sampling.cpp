// The cone samples and the zoom (thesis 3.3, Fig. 3.4–3.5): directions evenly spread over an
// apex's cone, then the spacing halved round the best one, `refinement_steps` times.
#include "candidates/sampling.h"

#include <algorithm>
#include <vector>

namespace straightstrip::search {
namespace {

// The candidates from A in the direction at fraction t of its cone from u to v (t a double
// turned into a short rational by K::from_double, alike in both kernels).
template <Kernel K>
double at_fraction(SearchContext<K>& ctx, const Apex<K>& A, double t, const std::string& name) {
  using FT = typename K::FT;
  const FT e = K::from_double(t);
  const Vec3<K> w = (FT(1) - e) * A.u + e * A.v;
  return consider(ctx, A.point, A.face, A.to_n > 0 ? w : Vec3<K>(-w), A.name + ", " + name, A.component, A.index,
                  A.ways);
}

// Zoom in on the best sample: the area changes monotonically as the curve turns about the
// apex only between the directions where it stops being valid or sweeps across a mesh vertex
// (where its continuation jumps), and the best candidate of the cone is the limit at one of
// those, which the samples only bracket. Each step's move is decided with the tie rule of
// `best` (kAreaTie): areas equal but for rounding, as on a plateau of the area, keep the
// earlier direction, so that both kernels zoom the same way.
template <Kernel K>
void zoom(SearchContext<K>& ctx, const Apex<K>& A, int n, double t_best, double a_best) {
  for (int step = 0, spacing = 2; step < ctx.options.refinement_steps; ++step, spacing *= 2) {
    const double h = 1.0 / (n + 1) / spacing;
    double t_next = t_best, a_next = a_best;
    for (const double t : {t_best - h, t_best + h}) {
      if (t < 0 || t > 1) continue;
      const double a = at_fraction(ctx, A, t, "direction " + round_trip_text(t * (n + 1)));
      if (a > a_next * (1 + kAreaTie)) t_next = t, a_next = a;
    }
    t_best = t_next, a_best = a_next;
  }
}

}  // namespace

template <Kernel K>
void sample_apex(SearchContext<K>& ctx, const Apex<K>& A, AreaCarry<K>& carry) {
  ctx.area_carry = &carry;
  const int n = std::max(0, ctx.options.directions_per_corner);
  std::vector<double> area(static_cast<size_t>(n) + 2, kRefusedArea);
  for (int j = 0; j <= n + 1; ++j)
    area[static_cast<size_t>(j)] = at_fraction(ctx, A, static_cast<double>(j) / (n + 1), "direction " + std::to_string(j));
  // The best sample, by the tie rule of `best` (the earlier of equal areas).
  size_t top = 0;
  for (size_t j = 1; j < area.size(); ++j)
    if (area[j] > area[top] * (1 + kAreaTie) && area[j] >= 0) top = j;
  if (area[top] >= 0) zoom(ctx, A, n, static_cast<double>(top) / (n + 1), area[top]);
  ctx.area_carry = nullptr;
}

template void sample_apex<DoubleKernel>(SearchContext<DoubleKernel>&, const Apex<DoubleKernel>&,
                                        AreaCarry<DoubleKernel>&);
template void sample_apex<ExactKernel>(SearchContext<ExactKernel>&, const Apex<ExactKernel>&, AreaCarry<ExactKernel>&);

}  // namespace straightstrip::search
