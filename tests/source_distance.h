// An independent d(x, S) for tests: CGAL's Surface_mesh_shortest_path (through the checker's
// RegionShortestPaths) with one tree per query point, rooted at the point, and S sampled
// densely as targets (docs/algorithm.md §14.2: one source per tree, points strictly inside faces, trees on
// a Euclidean ball round the point).
#pragma once

#include "check/check_internal.h"
#include "check/shortest_path_oracle.h"
#include "kernel/double_kernel.h"
#include "mesh/mesh.h"
#include "mesh/surface_point.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

namespace straightstrip::test {

// Barycentric coordinates of x (a point of face f's plane) over f's corners, in double.
inline check_detail::Bary bary_in(const check_detail::CheckMesh& cm, int f, const check_detail::V3& x) {
  using check_detail::cross;
  using check_detail::dot;
  const auto& a = cm.P[cm.F[f][0]];
  const auto& b = cm.P[cm.F[f][1]];
  const auto& c = cm.P[cm.F[f][2]];
  const auto n = cross(b - a, c - a);
  const double nn = dot(n, n);
  const double wa = dot(cross(b - x, c - x), n) / nn, wb = dot(cross(c - x, a - x), n) / nn;
  return {wa, wb, 1 - wa - wb};
}

class SourceDistance {
 public:
  // S (a polyline of `mesh`, in double) is sampled at spacing at most delta / 40; distances
  // are exact (up to the sampling) for paths up to `reach`.
  SourceDistance(const Mesh<DoubleKernel>& mesh, const Polyline<DoubleKernel>& S, double delta, double reach)
      : cm_(check_detail::make_check_mesh(mesh.raw(), mesh.topology())), oracle_(cm_), h_(delta / 40), reach_(reach) {
    const auto& P = S.points;
    for (size_t i = 0; i + 1 < P.size(); ++i) {
      const auto a = P[i].xyz.to_double(), b = P[i + 1].xyz.to_double();
      const check_detail::V3 A{a[0], a[1], a[2]}, B{b[0], b[1], b[2]};
      int f = -1;
      for (int g : candidate_faces(mesh, P[i]))
        if (inside(g, A) && inside(g, B)) f = g;
      if (f < 0) throw std::logic_error("SourceDistance: a segment of S lies in no face");
      const double len = check_detail::distance(A, B);
      const int n = std::max(1, static_cast<int>(std::ceil(len / h_)));
      for (int k = 0; k < n; ++k) {
        const check_detail::V3 x = A + ((k + 0.5) / n) * (B - A);
        samples_.push_back({f, bary(f, x), x});
      }
    }
  }

  // CGAL's distance from x (strictly inside face f) to the samples of S; nullopt when none
  // is within `reach` in space.
  std::optional<double> distance(int f, const check_detail::V3& x) {
    std::vector<int> region;
    for (int g = 0; g < cm_.num_faces(); ++g) {
      bool in = false;
      for (int v : cm_.F[g]) in = in || check_detail::distance(cm_.P[v], x) < reach_;
      if (in) region.push_back(g);
    }
    oracle_.build(region, f, bary(f, x));
    std::optional<double> best;
    for (const Sample& s : samples_) {
      if (check_detail::distance(s.x, x) > reach_ || !oracle_.contains(s.face)) continue;
      const double d = oracle_.distance(s.face, s.bary);
      if (d >= 0 && (!best || d < *best)) best = d;
    }
    return best;
  }

  // How far above the true distance d the sampled one can be: the nearest sample lies within
  // h/2 of the foot along S, so sqrt(d² + h²/4) − d ≤ min(h/2, h²/(8d)); doubled for the
  // surface's curvature over that stretch; 1e-9 for rounding.
  double slack(double d) const { return std::min(h_ / 2, h_ * h_ / (4 * std::max(d, 1e-12))) + 1e-9; }

  check_detail::Bary bary(int f, const check_detail::V3& x) const { return bary_in(cm_, f, x); }
  bool strictly_inside(int f, const check_detail::V3& x, double margin) const {
    const auto b = bary(f, x);
    return std::min({b[0], b[1], b[2]}) > margin;
  }
  const check_detail::CheckMesh& check_mesh() const { return cm_; }

 private:
  struct Sample {
    int face;
    check_detail::Bary bary;
    check_detail::V3 x;
  };
  static std::vector<int> candidate_faces(const Mesh<DoubleKernel>& mesh, const SurfacePoint<DoubleKernel>& p) {
    std::vector<int> out{p.face};
    if (p.kind == PointKind::edge && mesh.twin(p.halfedge) >= 0) out.push_back(Mesh<DoubleKernel>::face_of(mesh.twin(p.halfedge)));
    if (p.kind == PointKind::vertex) {
      for (int g = 0; g < mesh.num_faces(); ++g)
        for (int v : mesh.face(g))
          if (v == p.vertex) out.push_back(g);
    }
    return out;
  }
  bool inside(int g, const check_detail::V3& x) const { return strictly_inside(g, x, -1e-9); }

  check_detail::CheckMesh cm_;
  check_detail::RegionShortestPaths oracle_;
  double h_, reach_;
  std::vector<Sample> samples_;
};

}  // namespace straightstrip::test
