#include "mesh/mesh.h"

#include "mesh/mesh_instantiations.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace straightstrip {

std::string_view to_string(VertexKind kind) {
  switch (kind) {
    case VertexKind::boundary: return "boundary";
    case VertexKind::spherical: return "spherical";
    case VertexKind::flat: return "flat";
    case VertexKind::saddle: return "saddle";
  }
  return "unknown";
}

namespace {

template <class R>
std::array<R, 3> sub(const std::array<R, 3>& a, const std::array<R, 3>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
template <class R>
R dot3(const std::array<R, 3>& a, const std::array<R, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
template <class R>
std::array<R, 3> cross3(const std::array<R, 3>& a, const std::array<R, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

template <Kernel K>
Mesh<K>::Mesh(RawMesh raw, Topology topology) : raw_(std::move(raw)), topology_(std::move(topology)) {
  const int nv = topology_.num_vertices();
  const int nf = topology_.num_faces();
  points_.reserve(nv);
  rational_points_.reserve(nv);
  for (int v = 0; v < nv; ++v) {
    const auto& p = raw_.points[v];
    rational_points_.push_back(
        {K::rational_from_input(p[0]), K::rational_from_input(p[1]), K::rational_from_input(p[2])});
    points_.push_back(Point(K::from_input(p[0]), K::from_input(p[1]), K::from_input(p[2])));
  }
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& p : raw_.points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k].nearest), hi[k] = std::max(hi[k], p[k].nearest);
  for (int k = 0; k < 3 && nv > 0; ++k) diagonal_ += (hi[k] - lo[k]) * (hi[k] - lo[k]);
  diagonal_ = std::sqrt(diagonal_);
  normals_.reserve(nf);
  rational_normals_.reserve(nf);
  normal_norm2_.reserve(nf);
  length2_.resize(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const auto& t = topology_.faces[f];
    const auto e1 = sub(rational_points_[t[1]], rational_points_[t[0]]);
    const auto e2 = sub(rational_points_[t[2]], rational_points_[t[0]]);
    const auto n = cross3(e1, e2);
    normals_.push_back(Point(K::from_rational(n[0]), K::from_rational(n[1]), K::from_rational(n[2])));
    rational_normals_.push_back(n);
    normal_norm2_.push_back(dot3(n, n));
    area_ += 0.5 * std::sqrt(K::rational_to_double(normal_norm2_.back()));
    for (int i = 0; i < 3; ++i) {
      const auto e = sub(rational_points_[t[(i + 1) % 3]], rational_points_[t[i]]);
      length2_[3 * f + i] = dot3(e, e);
    }
  }

  unfold_factor_.resize(3 * static_cast<size_t>(nf));
  have_unfold_factor_.assign(3 * static_cast<size_t>(nf), 0);
  coplanar_hinge_.assign(3 * static_cast<size_t>(nf), -1);
  corners_.resize(3 * static_cast<size_t>(nf));
  have_corner_.assign(3 * static_cast<size_t>(nf), 0);
  total_turns_.resize(nv);
  have_total_turn_.assign(nv, 0);
  kinds_.resize(nv);
  have_kind_.assign(nv, 0);
}

template <Kernel K>
const typename K::FT& Mesh<K>::unfold_factor(int h) const {
  if (!have_unfold_factor_[h]) {
    const int g = topology_.twin[h];
    if (g < 0) throw std::logic_error("unfold_factor of a boundary halfedge");
    unfold_factor_[h] = K::sqrt_of_rational(Rational(1) / (normal_norm2_[face_of(h)] * normal_norm2_[face_of(g)]));
    have_unfold_factor_[h] = 1;
  }
  return unfold_factor_[h];
}

template <Kernel K>
const Turn<K>& Mesh<K>::corner(int h) const {
  if (!have_corner_[h]) {
    // cos = e1·e2 / (|e1||e2|), sin = |n_f| / (|e1||e2|).
    const int v = source(h);
    const auto e1 = sub(rational_points_[target(h)], rational_points_[v]);
    const auto e2 = sub(rational_points_[source(prev(h))], rational_points_[v]);
    const Rational l1l2 = dot3(e1, e1) * dot3(e2, e2);
    corners_[h] = Turn<K>{0, K::from_rational(dot3(e1, e2)) * K::sqrt_of_rational(Rational(1) / l1l2),
                          K::sqrt_of_rational(normal_norm2_[face_of(h)] / l1l2)};
    have_corner_[h] = 1;
  }
  return corners_[h];
}

template <Kernel K>
const Turn<K>& Mesh<K>::total_turn(int v) const {
  if (!have_total_turn_[v]) {
    const int start = topology_.vertex_halfedge[v];
    Turn<K> sum = Turn<K>::zero();
    int h = start;
    do {
      sum = sum + corner(h);
      h = topology_.ccw_around_source(h);
    } while (h >= 0 && h != start);
    total_turns_[v] = sum;
    have_total_turn_[v] = 1;
  }
  return total_turns_[v];
}

template <Kernel K>
VertexKind Mesh<K>::kind(int v) const {
  if (!have_kind_[v]) {
    if (topology_.is_boundary_vertex(v)) {
      kinds_[v] = VertexKind::boundary;
    } else if (coplanar_star(v)) {
      // Exact and rational: faces with one normal direction around v are flat, Θ = 2π.
      kinds_[v] = VertexKind::flat;
    } else {
      const Sign s = compare(total_turn(v), Turn<K>::full());
      kinds_[v] = s == Sign::negative ? VertexKind::spherical
                  : s == Sign::zero   ? VertexKind::flat
                                      : VertexKind::saddle;
    }
    have_kind_[v] = 1;
  }
  return kinds_[v];
}

namespace {
// Whether two face normals have one direction, on the input rationals.
template <Kernel K, class N>
bool same_normal_direction(const N& n0, const N& n) {
  const auto c = cross3(n0, n);
  const double scale = std::sqrt(K::rational_to_double(dot3(n0, n0)) * K::rational_to_double(dot3(n, n)));
  for (int k = 0; k < 3; ++k)
    if (K::rational_sign(c[k], scale) != Sign::zero) return false;
  return K::rational_sign(dot3(n0, n), scale) == Sign::positive;
}
}  // namespace

template <Kernel K>
bool Mesh<K>::coplanar_star(int v) const {
  const int start = topology_.vertex_halfedge[v];
  const auto& n0 = rational_normals_[face_of(start)];
  for (int h = topology_.ccw_around_source(start); h >= 0 && h != start; h = topology_.ccw_around_source(h))
    if (!same_normal_direction<K>(n0, rational_normals_[face_of(h)])) return false;
  return true;
}

template <Kernel K>
bool Mesh<K>::coplanar_hinge(int h) const {
  if (coplanar_hinge_[h] < 0)
    coplanar_hinge_[h] = same_normal_direction<K>(rational_normals_[face_of(h)], rational_normals_[face_of(twin(h))]);
  return coplanar_hinge_[h] != 0;
}

template <Kernel K>
Mesh<K> Mesh<K>::load(const std::string& path, const MeshLoadOptions& options,
                      std::vector<std::string>* notes) {
  RawMesh raw = read_mesh(path);
  Topology topology = build_disk_topology(raw, options.validation, notes);
  return Mesh<K>(std::move(raw), std::move(topology));
}

template <Kernel K>
int Mesh<K>::halfedge_from(int f, int v) const {
  for (int i = 0; i < 3; ++i)
    if (topology_.faces[f][i] == v) return 3 * f + i;
  return -1;
}

template <Kernel K>
int Mesh<K>::halfedge_between(int f, int a, int b) const {
  const int h = halfedge_from(f, a);
  return h >= 0 && target(h) == b ? h : -1;
}

template <Kernel K>
typename Mesh<K>::Point Mesh<K>::unfold_across(int h, const Point& direction) const {
  // Between two faces of one plane the formula below is the identity: under the exact kernel
  // it would make the same value again at the price of some twenty exact products per
  // crossing. The double kernel evaluates it (its rounding is part of the tilings it writes).
  if constexpr (K::is_exact) {
    if (coplanar_hinge(h)) return direction;
  }
  const int g = face_of(twin(h));
  const Point u = edge_vector(h);
  const FT inv_len2 = FT(1) / K::from_rational(length2_[h]);
  const FT along = dot<K>(direction, u) * inv_len2;
  const FT across = dot<K>(cross<K>(direction, u), normals_[face_of(h)]) * unfold_factor(h) * inv_len2;
  return along * u + across * cross<K>(u, normals_[g]);
}

template <Kernel K>
typename Mesh<K>::Point Mesh<K>::carry_point(int h, const Point& x) const {
  if constexpr (K::is_exact) {
    if (coplanar_hinge(h)) return x;  // the identity (unfold_across says why)
  }
  const Point& s = point(source(h));
  return s + unfold_across(h, x - s);
}

template <Kernel K>
typename K::FT Mesh<K>::inverse_length(const Rational& len2) const {
  return K::sqrt_of_rational(Rational(1) / len2);
}

template class Mesh<DoubleKernel>;
template class Mesh<ExactKernel>;

}  // namespace straightstrip
