// The lowered apex (docs/algorithm.md §11.12): the corner of U behind a bend of S moved towards
// S along the perpendicular to the candidate, so that the candidate passes the bend within δ.
#include "candidates/lowered_apex.h"

#include "kernel/exact_kernel.h"
#include "mesh/incidence.h"
#include "walk/walk.h"

namespace straightstrip::search {

template <Kernel K>
std::optional<LoweredApex<K>> lowered_apex(const Mesh<K>& mesh, const SurfacePoint<K>& at, int face,
                                           const Vec3<K>& d, const typename K::FT& length, DegeneracyLog& log) {
  using FT = typename K::FT;
  // d × n is d's right in a face whose normal n points out of the side the mesh is seen from.
  const Vec3<K> towards_s = cross<K>(d, mesh.normal(face));
  Polyline<K> walk;
  try {
    walk = walk_to_boundary(mesh, at, face, towards_s, log);
  } catch (const WalkError&) {
    return std::nullopt;
  } catch (const UndecidableSign&) {
    return std::nullopt;
  }
  const double scale = K::to_double(length);
  FT walked(0);
  for (size_t i = 0; i + 1 < walk.points.size(); ++i) {
    const Vec3<K> step = walk.points[i + 1].xyz - walk.points[i].xyz;
    const FT step_length = K::sqrt(dot<K>(step, step));
    if (K::sign(walked + step_length - length, scale) == Sign::negative) {
      walked = walked + step_length;
      continue;
    }
    const std::vector<int> faces = common_faces(mesh, walk.points[i], walk.points[i + 1]);
    if (faces.empty()) return std::nullopt;
    const int f = faces.front();
    const Vec3<K> x = walk.points[i].xyz + ((length - walked) / step_length) * step;
    // Turning the arrival direction back to the left by the right angle: n × t.
    return LoweredApex<K>{locate_in_face(mesh, f, x), f, cross<K>(mesh.normal(f), step)};
  }
  return std::nullopt;
}

template std::optional<LoweredApex<DoubleKernel>> lowered_apex<DoubleKernel>(const Mesh<DoubleKernel>&,
                                                                               const SurfacePoint<DoubleKernel>&, int,
                                                                               const Vec3<DoubleKernel>&,
                                                                               const DoubleKernel::FT&, DegeneracyLog&);
template std::optional<LoweredApex<ExactKernel>> lowered_apex<ExactKernel>(const Mesh<ExactKernel>&,
                                                                             const SurfacePoint<ExactKernel>&, int,
                                                                             const Vec3<ExactKernel>&,
                                                                             const ExactKernel::FT&, DegeneracyLog&);

}  // namespace straightstrip::search
