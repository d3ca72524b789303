// Directions through the user's point whose source geodesic does not cross itself
// (thesis 3.1; docs/algorithm.md §2). See direction_search.h.
#include "walk/direction_search.h"

#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/mesh_instantiations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

namespace straightstrip {
namespace {

using D3 = std::array<double, 3>;

// A reference direction within this angle (radians) of the face normal gives no usable
// angle origin, so an edge of the face is taken instead. It only chooses where the angles
// in the messages start; no geometry is decided by it.
constexpr double kNormalToFace = 1e-9;

D3 unit(const D3& v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}
D3 cross_d(const D3& a, const D3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

std::string direction_text(const DirectionTrial& t) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%+d° (%.4g,%.4g,%.4g)", t.degrees, t.direction[0], t.direction[1],
                t.direction[2]);
  return buffer;
}

}  // namespace

template <Kernel K>
std::vector<DirectionTrial> scan_directions(const Mesh<K>& mesh, const std::array<InputNumber, 3>& point,
                                            const std::array<InputNumber, 3>& reference) {
  // The tangent frame: N the unit normal of the face the point snaps to, and the reference
  // projected into that plane (an edge of the face when the reference is normal to it).
  DegeneracyLog scratch;
  const SnappedPoint<K> snapped = snap_to_mesh(mesh, point, scratch);
  const int face = snapped.point.face;
  const D3 normal = unit(mesh.normal(face).to_double());
  const D3 r{reference[0].nearest, reference[1].nearest, reference[2].nearest};
  const double rn = r[0] * normal[0] + r[1] * normal[1] + r[2] * normal[2];
  D3 along{r[0] - rn * normal[0], r[1] - rn * normal[1], r[2] - rn * normal[2]};
  const double r_norm = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  if (std::sqrt(along[0] * along[0] + along[1] * along[1] + along[2] * along[2]) <= kNormalToFace * r_norm)
    along = mesh.edge_vector(3 * face).to_double();
  along = unit(along);
  const D3 across = cross_d(normal, along);
  std::vector<DirectionTrial> trials;
  for (int degrees = -90 + kDirectionStepDegrees; degrees <= 90; degrees += kDirectionStepDegrees) {
    const double a = degrees * std::numbers::pi / 180;
    DirectionTrial t;
    t.degrees = degrees;
    for (int k = 0; k < 3; ++k) t.direction[k] = std::cos(a) * along[k] + std::sin(a) * across[k];
    if (degrees == 0) t.direction = along;
    const std::array<InputNumber, 3> d{InputNumber::from_double(t.direction[0]),
                                       InputNumber::from_double(t.direction[1]),
                                       InputNumber::from_double(t.direction[2])};
    try {
      DegeneracyLog log;
      t.length = trace_source_geodesic(mesh, point, d, log).curve.length();
    } catch (const WalkError&) {
      t.crosses = true;
    } catch (const InputError&) {  // a direction the launch cannot place (a folded vertex star)
      t.crosses = true;
    }
    trials.push_back(t);
  }
  return trials;
}

std::vector<DirectionTrial> nearest_good_directions(const std::vector<DirectionTrial>& trials) {
  const DirectionTrial* plus = nullptr;
  const DirectionTrial* minus = nullptr;
  for (const DirectionTrial& t : trials) {
    if (t.crosses || t.degrees == 0) continue;
    const DirectionTrial*& best = t.degrees > 0 ? plus : minus;
    if (!best || std::abs(t.degrees) < std::abs(best->degrees)) best = &t;
  }
  std::vector<DirectionTrial> out;
  if (plus) out.push_back(*plus);
  if (minus) out.push_back(*minus);
  std::stable_sort(out.begin(), out.end(),
                   [](const DirectionTrial& a, const DirectionTrial& b) { return std::abs(a.degrees) < std::abs(b.degrees); });
  return out;
}

std::string good_directions_text(const std::vector<DirectionTrial>& trials) {
  const std::vector<DirectionTrial> good = nearest_good_directions(trials);
  if (good.empty())
    return "no direction through the point, every " + std::to_string(kDirectionStepDegrees) +
           "°, gives an S that does not cross itself: choose another point";
  std::string text = "nearest directions whose S does not cross itself: ";
  for (size_t i = 0; i < good.size(); ++i) text += (i ? ", " : "") + direction_text(good[i]);
  return text;
}

std::optional<DirectionTrial> longest_good_direction(const std::vector<DirectionTrial>& trials) {
  std::optional<DirectionTrial> best;
  for (const DirectionTrial& t : trials) {
    if (t.crosses) continue;
    const bool better = !best || t.length > best->length ||
                        (t.length == best->length && (std::abs(t.degrees) < std::abs(best->degrees) ||
                                                      (std::abs(t.degrees) == std::abs(best->degrees) && t.degrees > 0)));
    if (better) best = t;
  }
  return best;
}

template <Kernel K>
SourceGeodesic<K> trace_source_geodesic_or_suggest(const Mesh<K>& mesh, const std::array<InputNumber, 3>& point,
                                                   const std::array<InputNumber, 3>& direction, DegeneracyLog& log,
                                                   const WalkOptions& options) {
  try {
    return trace_source_geodesic(mesh, point, direction, log, options);
  } catch (const SelfCrossing& e) {
    SelfCrossing explained(std::string(e.what()) + "; " + good_directions_text(scan_directions(mesh, point, direction)),
                           e.face, e.crossing, e.first_pass, e.second_pass);
    explained.walked = e.walked;
    throw explained;
  }
}

#define STRAIGHTSTRIP_INSTANTIATE_DIRECTION_SEARCH(K)                                                             \
  template std::vector<DirectionTrial> scan_directions<K>(const Mesh<K>&, const std::array<InputNumber, 3>&,      \
                                                          const std::array<InputNumber, 3>&);                     \
  template SourceGeodesic<K> trace_source_geodesic_or_suggest<K>(const Mesh<K>&, const std::array<InputNumber, 3>&, \
                                                                 const std::array<InputNumber, 3>&, DegeneracyLog&, \
                                                                 const WalkOptions&);
STRAIGHTSTRIP_INSTANTIATE_DIRECTION_SEARCH(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_DIRECTION_SEARCH(ExactKernel)

}  // namespace straightstrip
