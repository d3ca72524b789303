// The straightest-geodesic walk (thesis 3.1; docs/algorithm.md §2) against closed forms: planes,
// prisms (unrolled cylinders), cone patches (unrolled sectors), hemisphere caps (great
// circles), and the Polthier–Schmies rule at spherical and saddle vertices.
#include "mesh_builders.h"

#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/generators.h"
#include "walk/walk.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace straightstrip;
using namespace straightstrip::test;

namespace {

template <Kernel K>
bool exactly_zero_or_tiny(const typename K::FT& v) {
  // Exact kernel: exactly zero. Double kernel: the coordinates of a 0.1 grid are not exact
  // doubles, so a collinearity residual is rounding-sized; 1e-12 is a few thousand ulps of
  // the unit-sized terms involved.
  if constexpr (K::is_exact) {
    return K::sign(v, 0) == Sign::zero;
  } else {
    return std::fabs(v) < 1e-12;
  }
}

template <Kernel K>
bool on_boundary(const Mesh<K>& mesh, const SurfacePoint<K>& p) {
  if (p.kind == PointKind::vertex) return mesh.is_boundary_vertex(p.vertex);
  if (p.kind == PointKind::edge) return mesh.twin(p.halfedge) < 0;
  return false;
}

std::array<double, 3> sub3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot3d(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm3d(const std::array<double, 3>& a) { return std::sqrt(dot3d(a, a)); }

// Largest distance of 2D points from the line through the first and last.
double max_off_line(const std::vector<std::array<double, 2>>& q) {
  const auto& a = q.front();
  const auto& b = q.back();
  const double dx = b[0] - a[0], dy = b[1] - a[1], len = std::hypot(dx, dy);
  double worst = 0;
  for (const auto& p : q) worst = std::max(worst, std::fabs((p[0] - a[0]) * dy - (p[1] - a[1]) * dx) / len);
  return worst;
}

}  // namespace

TEMPLATE_TEST_CASE("on a flat grid the walk is the straight line, with closed-form ends", "[walk]", DoubleKernel,
                   ExactKernel) {
  using K = TestType;
  const auto mesh = make_mesh<K>(flat_grid(20, 10));  // [0,2]×[0,1], spacing 1/10
  DegeneracyLog log;
  const auto walk = trace_source_geodesic(mesh, triple("0.37", "0.52", "0"), triple("1", "0.3", "0"), log);
  const auto& pts = walk.curve.points;
  REQUIRE(pts.size() > 10);
  CHECK(walk.snap_distance == 0);
  for (const auto& p : pts) {
    // On the line (x − 0.37)·0.3 − (y − 0.52) = 0, and in the plane z = 0.
    const auto r = (p.xyz.x - K::from_int(37) / K::from_int(100)) * K::from_int(3) / K::from_int(10) -
                   (p.xyz.y - K::from_int(52) / K::from_int(100));
    CHECK(exactly_zero_or_tiny<K>(r));
    CHECK(exactly_zero_or_tiny<K>(p.xyz.z));
  }
  CHECK(on_boundary(mesh, pts.front()));
  CHECK(on_boundary(mesh, pts.back()));
  // The line leaves [0,2]×[0,1] at (0, 0.409) backwards and at (1.97, 1) forwards.
  CHECK(exactly_zero_or_tiny<K>(pts.front().xyz.x));
  CHECK(exactly_zero_or_tiny<K>(pts.front().xyz.y - K::from_int(409) / K::from_int(1000)));
  CHECK(exactly_zero_or_tiny<K>(pts.back().xyz.x - K::from_int(197) / K::from_int(100)));
  CHECK(exactly_zero_or_tiny<K>(pts.back().xyz.y - K::from_int(1)));
  CHECK(walk.curve.length() == Approx(std::hypot(1.97, 1 - 0.409)).epsilon(1e-13));
  CHECK(log.count(DegeneracyKind::walk_through_vertex) == 0);
}

TEMPLATE_TEST_CASE("a walk along grid vertices meets each one exactly", "[walk]", DoubleKernel, ExactKernel) {
  using K = TestType;
  const auto mesh = make_mesh<K>(flat_grid(10, 10));
  DegeneracyLog log;
  // The line x + y = 0.8 runs through the grid vertices (0, 0.8), (0.1, 0.7), ..., (0.8, 0),
  // crossing the (i,j)–(i+1,j+1) diagonals in between.
  const auto walk = trace_source_geodesic(mesh, triple("0.35", "0.45", "0"), triple("1", "-1", "0"), log);
  int vertices = 0;
  for (const auto& p : walk.curve.points) {
    CHECK(exactly_zero_or_tiny<K>(p.xyz.x + p.xyz.y - K::from_int(8) / K::from_int(10)));
    if (p.kind == PointKind::vertex) ++vertices;
  }
  CHECK(vertices == 9);
  CHECK(log.count(DegeneracyKind::walk_through_vertex) == 9);
  CHECK(walk.curve.points.front().kind == PointKind::vertex);
  CHECK(walk.curve.points.back().kind == PointKind::vertex);
  CHECK(walk.curve.length() == Approx(0.8 * std::sqrt(2.0)).epsilon(1e-13));
}

TEMPLATE_TEST_CASE("on a cylinder patch the walk is a helix that unrolls straight", "[walk]", DoubleKernel,
                   ExactKernel) {
  using K = TestType;
  const double r = 1, span = kPi / 2, height = 1;
  const int cols = 24, rows = 10;
  const auto mesh = make_mesh<K>(cylinder_prism(r, span, cols, rows, height));
  const double delta = span / cols, chord = 2 * r * std::sin(delta / 2);
  // Start inside column 11 at its mid-angle, where the cylinder's tangent is parallel to the
  // face, heading at angle alpha from the generators.
  const double theta = (11 + 0.5) * delta, alpha = 0.4;
  const double rc = r * std::cos(delta / 2);
  const std::array<double, 3> t{-std::sin(theta), std::cos(theta), 0};
  DegeneracyLog log;
  const auto walk = trace_source_geodesic(
      mesh, triple(rc * std::cos(theta), rc * std::sin(theta), 0.43),
      triple(std::sin(alpha) * t[0], std::sin(alpha) * t[1], std::cos(alpha)), log);
  const auto& pts = walk.curve.points;
  // It runs from z = 0 to z = 1 (the horizontal travel, tan(alpha) ≈ 0.42, is well inside
  // the patch's width), so its length is height / cos(alpha).
  CHECK(walk.curve.length() == Approx(height / std::cos(alpha)).epsilon(1e-9));
  CHECK(std::fabs(pts.front().xyz.to_double()[2]) < 1e-12);
  CHECK(std::fabs(pts.back().xyz.to_double()[2] - height) < 1e-12);
  // Unrolled: s = chord·(column + fraction across the column's chord).
  std::vector<std::array<double, 2>> unrolled;
  std::vector<std::pair<double, double>> generator_hits;  // (column index, z) on vertical edges
  for (const auto& p : pts) {
    const auto x = p.xyz.to_double();
    double a = std::atan2(x[1], x[0]);
    int col = std::min(cols - 1, std::max(0, static_cast<int>(std::floor(a / delta))));
    const std::array<double, 3> v0{r * std::cos(col * delta), r * std::sin(col * delta), 0};
    const std::array<double, 3> v1{r * std::cos((col + 1) * delta), r * std::sin((col + 1) * delta), 0};
    const auto e = sub3(v1, v0);
    const double frac = dot3d(sub3({x[0], x[1], 0}, v0), e) / dot3d(e, e);
    unrolled.push_back({chord * (col + frac), x[2]});
    if (p.kind == PointKind::edge) {
      const int a_id = mesh.source(p.halfedge), b_id = mesh.target(p.halfedge);
      if (a_id % (cols + 1) == b_id % (cols + 1)) generator_hits.push_back({chord * (a_id % (cols + 1)), x[2]});
    }
  }
  // 1e-12: the prism's vertices are 17-digit decimals of cos and sin, so the unrolling is
  // isometric only up to ~1e-16 per vertex; accumulated over ~30 faces that is far below this.
  CHECK(max_off_line(unrolled) < 1e-12);
  // A helix: on the generators, z grows linearly with the unrolled arclength, at cot(alpha).
  REQUIRE(generator_hits.size() >= 3);
  for (size_t i = 1; i < generator_hits.size(); ++i) {
    const double slope = (generator_hits[i].second - generator_hits[0].second) /
                         (generator_hits[i].first - generator_hits[0].first);
    CHECK(std::fabs(slope) == Approx(1 / std::tan(alpha)).epsilon(1e-9));
  }
}

TEMPLATE_TEST_CASE("on a cone patch the walk is the straight line of the unrolled sector", "[walk]", DoubleKernel,
                   ExactKernel) {
  using K = TestType;
  const double half_angle = 0.5, rho0 = 0.5, rho1 = 1.5, span = kPi / 2;
  const int cols = 16, rows = 8;
  const auto mesh = make_mesh<K>(cone_patch(half_angle, rho0, rho1, span, cols, rows));
  // Unrolling angle between consecutive generators (exactly what the planar trapezoids give).
  auto generator = [&](int i) {
    const double a = span * i / cols;
    return std::array<double, 3>{std::sin(half_angle) * std::cos(a), std::sin(half_angle) * std::sin(a),
                                 std::cos(half_angle)};
  };
  std::vector<double> phi_at{0};
  for (int i = 0; i < cols; ++i) phi_at.push_back(phi_at.back() + std::acos(dot3d(generator(i), generator(i + 1))));
  DegeneracyLog log;
  const double a0 = span * 6.3 / cols;
  const double rr = 1.0 * std::sin(half_angle);
  const std::array<double, 3> p0{rr * std::cos(a0), rr * std::sin(a0), 1.0 * std::cos(half_angle)};
  const auto walk = trace_source_geodesic(mesh, triple(p0[0], p0[1], p0[2]), triple(-std::sin(a0), std::cos(a0), 0.3), log);
  std::vector<std::array<double, 2>> unrolled;
  for (const auto& p : walk.curve.points) {
    const auto x = p.xyz.to_double();
    const double rho = norm3d(x);
    const double a = std::atan2(x[1], x[0]);
    int col = std::min(cols - 1, std::max(0, static_cast<int>(std::floor(a / (span / cols)))));
    const auto g = generator(col);
    const double within = std::acos(std::min(1.0, dot3d(g, x) / rho));
    const double phi = phi_at[col] + within;
    unrolled.push_back({rho * std::cos(phi), rho * std::sin(phi)});
  }
  REQUIRE(unrolled.size() > 8);
  CHECK(on_boundary(mesh, walk.curve.points.front()));
  CHECK(on_boundary(mesh, walk.curve.points.back()));
  // As for the prism: vertices are 17-digit decimals; acos near 1 loses half the digits
  // (~1e-8 in angle at worst), hence 1e-7 on unit-sized coordinates.
  CHECK(max_off_line(unrolled) < 1e-7);
}

TEST_CASE("on hemisphere caps of increasing resolution the walk converges to a great circle", "[walk]") {
  using K = DoubleKernel;
  double previous = 1;
  std::vector<double> deviation;
  for (long faces : {1000L, 4000L, 16000L, 64000L}) {
    RawMesh raw = generate("hat", faces);
    const auto mesh = make_mesh<K>(raw);
    DegeneracyLog log;
    const std::array<double, 3> p{0.3, 0.2, std::sqrt(1 - 0.13)};
    const std::array<double, 3> d{1, -0.5, 0};
    const auto walk = trace_source_geodesic(mesh, triple(p[0], p[1], p[2]), triple(d[0], d[1], d[2]), log);
    // The great circle through the snapped start point with the walk's initial tangent.
    const auto s = walk.curve.points[walk.user_index].xyz.to_double();
    const auto t = walk.direction;
    std::array<double, 3> n{s[1] * t[2] - s[2] * t[1], s[2] * t[0] - s[0] * t[2], s[0] * t[1] - s[1] * t[0]};
    const double nn = norm3d(n);
    double worst = 0;
    for (const auto& q : walk.curve.points) worst = std::max(worst, std::fabs(dot3d(n, q.xyz.to_double())) / nn);
    deviation.push_back(worst);
    INFO("faces " << faces << ": largest distance from the great-circle plane " << worst);
    CHECK(worst < previous);
    previous = worst;
  }
  // From 1K to 64K faces the edge length shrinks eightfold; first-order convergence of
  // straightest geodesics would cut the deviation at least that much (measured here: from
  // 9.1e-3 to 1.5e-4).
  CHECK(deviation.back() < deviation.front() / 8);
  CHECK(deviation.back() < 1e-3);
}

namespace {
// Square star: apex 0 over the four vertices (±1, 0, a), (0, ±1, −a) (a ≠ 0: saddle), or a
// flat ring under a raised apex (spherical). Symmetric under the half-turn about z, so the
// straightest walk arriving along the edge from vertex 1 must leave along the edge to vertex 3.
RawMesh square_star(const std::string& apex_z, const std::string& ring_a) {
  const InputNumber a = exact(ring_a);
  InputNumber minus_a = a;
  minus_a.exact = -a.exact;
  minus_a.nearest = -a.nearest;
  std::vector<std::array<InputNumber, 3>> pts{{exact("0"), exact("0"), exact(apex_z)},
                                              {exact("1"), exact("0"), a},
                                              {exact("0"), exact("1"), minus_a},
                                              {exact("-1"), exact("0"), a},
                                              {exact("0"), exact("-1"), minus_a}};
  return raw_from(pts, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}, "test:square_star");
}
}  // namespace

TEMPLATE_TEST_CASE("walks exactly through spherical and saddle vertices obey the straightest rule", "[walk]",
                   DoubleKernel, ExactKernel) {
  using K = TestType;
  for (const auto& [apex, ring, kind] : {std::tuple{std::string("0.5"), std::string("0"), VertexKind::spherical},
                                        std::tuple{std::string("0"), std::string("0.3"), VertexKind::saddle}}) {
    const auto mesh = make_mesh<K>(square_star(apex, ring));
    REQUIRE(mesh.kind(0) == kind);
    DegeneracyLog log;
    // Start halfway along the edge from vertex 1 to the apex, heading for the apex.
    const auto p1 = mesh.raw().points[1];
    const mpq_class half(1, 2);
    const std::array<InputNumber, 3> start{rational(p1[0].exact * half), rational(p1[1].exact * half),
                                           rational((p1[2].exact + exact(apex).exact) * half)};
    const std::array<InputNumber, 3> towards{rational(-p1[0].exact), rational(-p1[1].exact),
                                             rational(exact(apex).exact - p1[2].exact)};
    const auto walk = trace_source_geodesic(mesh, start, towards, log);
    const auto& pts = walk.curve.points;
    REQUIRE(pts.size() == 4);
    CHECK(pts[0].kind == PointKind::vertex);
    CHECK(pts[0].vertex == 1);
    CHECK(pts[2].kind == PointKind::vertex);
    CHECK(pts[2].vertex == 0);
    CHECK(pts[3].kind == PointKind::vertex);
    CHECK(pts[3].vertex == 3);
    CHECK(log.count(DegeneracyKind::walk_along_edge) >= 1);
  }
}

TEMPLATE_TEST_CASE("the exit ray at a vertex splits its total angle in half", "[walk]", DoubleKernel, ExactKernel) {
  using K = TestType;
  // A spherical star (raised apex) and a saddle star (alternating ring), with generic angles.
  for (const auto& raw : {vertex_star(7, 0.45, 0), vertex_star(8, 0.05, 0.35)}) {
    const auto mesh = make_mesh<K>(raw);
    REQUIRE(mesh.kind(0) != VertexKind::flat);
    const double total = mesh.total_angle(0);
    // Independent measure of CCW angles at the apex in double: corner angles by acos.
    auto corner_angle = [&](int h) {
      const auto o = mesh.point(0).to_double();
      const auto a = sub3(mesh.point(mesh.target(h)).to_double(), o);
      const auto b = sub3(mesh.point(mesh.source(Mesh<K>::prev(h))).to_double(), o);
      return std::acos(dot3d(a, b) / (norm3d(a) * norm3d(b)));
    };
    auto angle_from_edge = [&](int h, const std::array<double, 3>& d) {
      const auto o = mesh.point(0).to_double();
      const auto a = sub3(mesh.point(mesh.target(h)).to_double(), o);
      return std::acos(std::max(-1.0, std::min(1.0, dot3d(a, d) / (norm3d(a) * norm3d(d)))));
    };
    double sum = 0;
    for (int h = mesh.vertex_halfedge(0);;) {
      sum += corner_angle(h);
      h = mesh.topology().ccw_around_source(h);
      if (h == mesh.vertex_halfedge(0)) break;
    }
    CHECK(total == Approx(sum).epsilon(1e-12));
    for (int f = 0; f < mesh.num_faces(); ++f) {
      const int h = mesh.halfedge_from(f, 0);
      // The backward ray at 0.3 of the corner, built from the corner's edges.
      const auto e1 = mesh.edge_vector(h);
      const auto e2 = mesh.point(mesh.source(Mesh<K>::prev(h))) - mesh.point(0);
      const auto u1 = mesh.inverse_length(mesh.length2(h)) * e1;
      const auto u2 = mesh.inverse_length(mesh.length2(Mesh<K>::prev(h))) * e2;
      const auto mix = K::from_int(7) / K::from_int(10) * u1 + K::from_int(3) / K::from_int(10) * u2;
      const double inv = 1 / mix.approx_norm();
      const Vec3<K> b = K::from_rational(typename K::Rational(inv)) * mix;
      DegeneracyLog log;
      const Ray<K> out = straightest_exit(mesh, 0, Ray<K>{f, b}, log);
      // CCW angle from b to out: rest of b's corner, whole corners, part of out's corner.
      double ccw = corner_angle(h) - angle_from_edge(h, b.to_double());
      int g = mesh.topology().ccw_around_source(h);
      int guard = 0;
      while (Mesh<K>::face_of(g) != out.face && guard++ < 20) {
        ccw += corner_angle(g);
        g = mesh.topology().ccw_around_source(g);
      }
      if (out.face == f && angle_from_edge(h, out.direction.to_double()) >= angle_from_edge(h, b.to_double())) {
        ccw = angle_from_edge(h, out.direction.to_double()) - angle_from_edge(h, b.to_double());
      } else {
        ccw += angle_from_edge(g, out.direction.to_double());
      }
      CHECK(ccw == Approx(total / 2).epsilon(1e-9));
    }
  }
}

TEST_CASE("the two kernels make the same crossings on non-degenerate inputs", "[walk]") {
  // A curved, generic mesh: a grid lifted by a smooth bump (no flat vertices, no symmetry).
  const RawMesh raw = bump_grid();
  const auto dm = make_mesh<DoubleKernel>(raw);
  const auto em = make_mesh<ExactKernel>(raw);
  const auto p = triple(0.93, 0.71, 0.1);
  const auto d = triple(1, 0.37, 0);
  DegeneracyLog dl, el;
  const auto dw = trace_source_geodesic(dm, p, d, dl);
  const auto ew = trace_source_geodesic(em, p, d, el);
  REQUIRE(dw.curve.points.size() == ew.curve.points.size());
  CHECK(dl.size() == 0);
  CHECK(el.size() == 0);
  for (size_t i = 0; i < dw.curve.points.size(); ++i) {
    const auto& a = dw.curve.points[i];
    const auto& b = ew.curve.points[i];
    CHECK(static_cast<int>(a.kind) == static_cast<int>(b.kind));
    CHECK(a.halfedge == b.halfedge);
    if (a.kind == PointKind::edge) CHECK(a.t == Approx(ExactKernel::to_double(b.t)).margin(1e-12));
  }
}

TEMPLATE_TEST_CASE("walk errors name the problem", "[walk]", DoubleKernel, ExactKernel) {
  using K = TestType;
  const auto grid = make_mesh<K>(flat_grid(4, 4));
  DegeneracyLog log;
  CHECK_THROWS_WITH(trace_source_geodesic(grid, triple("0.15", "0.2", "0"), triple("0", "0", "1"), log),
                    Catch::Contains("perpendicular"));
  CHECK_THROWS_WITH(trace_source_geodesic(grid, triple("0.15", "0.2", "0"), triple("0", "0", "0"), log),
                    Catch::Contains("zero vector"));
  WalkOptions few;
  few.max_steps = 2;
  CHECK_THROWS_WITH(trace_source_geodesic(grid, triple("0.15", "0.2", "0"), triple("1", "0.1", "0"), log, few),
                    Catch::Contains("did not reach the boundary within 2 steps"));
  // A steep pyramid: total angle at the apex well below π, so every geodesic that passes
  // beside the apex winds round it and crosses itself (the unrolled sector is too narrow).
  const auto steep = make_mesh<K>(vertex_star(8, 6, 0));
  REQUIRE(steep.total_angle(0) < kPi);
  CHECK_THROWS_WITH(trace_source_geodesic(steep, triple(0.05, 0.02, 5.6), triple(0, 1, 0), log),
                    Catch::Contains("crosses itself"));
}

TEST_CASE("the exact kernel decides flat vertices of a developable midbody, as the double kernel does", "[walk][exact]") {
  // The hull's parallel midbody is a prism: each vertex's star lies in two planes meeting
  // along its generator, so its total angle is 2π exactly, while its corners' cosines and
  // sines are square roots of a dozen distinct rationals. Those zeros (the corners on one
  // side sum to exactly π, all of them to exactly 2π) are what CORE could not afford.
  RawMesh raw = generate("hull", 1000);
  const auto exact = make_mesh<ExactKernel>(raw);
  const auto approx = make_mesh<DoubleKernel>(raw);
  const long field_before = ExactKernel::FT::field_zeros();
  int flat_not_coplanar = 0;
  for (int v = 0; v < exact.num_vertices(); ++v) {
    INFO("vertex " << v);
    const VertexKind kind = exact.kind(v);
    CHECK(kind == approx.kind(v));
    if (kind == VertexKind::flat && !exact.coplanar_star(v)) ++flat_not_coplanar;
  }
  CHECK(flat_not_coplanar > 50);
  CHECK(ExactKernel::FT::field_zeros() > field_before);
}
