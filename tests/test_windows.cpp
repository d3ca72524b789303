// Window propagation from a source geodesic (thesis 3.2, ch. 4; docs/algorithm.md §3) against
// closed forms (plane, unrolled cylinder, unrolled cone), against CGAL's
// Surface_mesh_shortest_path on curved meshes (docs/algorithm.md §14.2: one source per tree, points
// strictly inside faces, trees on a Euclidean ball), pseudo-sources at spherical and saddle
// vertices, and double/exact agreement.
#include "mesh_builders.h"
#include "source_distance.h"

#include "check/check_internal.h"
#include "check/shortest_path_oracle.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/generators.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>

using namespace straightstrip;
using namespace straightstrip::test;

namespace {

// Deterministic uniform doubles in [0, 1) (own map, not std::*_distribution).
struct Rng {
  std::uint64_t s;
  double next() {
    s += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = s;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) / 9007199254740992.0;
  }
};

template <Kernel K>
Vec3<K> in_face(const Mesh<K>& mesh, int f, const std::array<typename K::FT, 3>& b) {
  const auto& t = mesh.face(f);
  return b[0] * mesh.point(t[0]) + b[1] * mesh.point(t[1]) + b[2] * mesh.point(t[2]);
}

// The grid face of flat_grid(m, k, "0.1") holding (x, y) = (X/1000, Y/1000), and whether the
// point is strictly inside it (not on the diagonal or a grid line).
struct GridHit {
  int face;
  bool strict;
};
GridHit grid_face(int m, long X, long Y) {
  const long i = X / 100, j = Y / 100, u = X % 100, v = Y % 100;
  const bool lower = v < u;  // below the (i,j)–(i+1,j+1) diagonal: first triangle
  return {static_cast<int>(2 * (j * m + i) + (lower ? 0 : 1)), u != 0 && v != 0 && u != v};
}


template <Kernel K>
double dbl(const typename K::FT& v) {
  return K::to_double(v);
}

}  // namespace

TEMPLATE_TEST_CASE("on a flat grid every window is linear and distances are perpendicular distances", "[windows]",
                   DoubleKernel, ExactKernel) {
  using K = TestType;
  using FT = typename K::FT;
  const int m = 20, k = 10;
  const auto mesh = make_mesh<K>(flat_grid(m, k));  // [0,2]×[0,1]
  DegeneracyLog walk_log;
  // The line through (0.37, 0.52) with direction (4, 3): |d| = 5, so distances are rational.
  const auto walk = trace_source_geodesic(mesh, triple("0.37", "0.52", "0"), triple("4", "3", "0"), walk_log);
  const FT delta = K::from_int(1) / K::from_int(4);
  for (int side : {+1, -1}) {
    DegeneracyLog log;
    WindowStats stats;
    const auto wp = propagate_from_source(mesh, walk.curve, side, delta, log, stats);
    INFO("side " << side << ": " << stats.windows_created << " windows");
    REQUIRE(stats.windows_created > 20);
    CHECK(stats.pseudo_sources == 0);
    for (const auto& w : wp.windows()) CHECK(w.kind == WindowKind::linear);
    // Points with X, Y in thousandths; keep those whose foot on the line is inside the grid
    // with room and that lie within δ on the chosen side.
    Rng rng{7u + static_cast<std::uint64_t>(side + 1)};
    int tested = 0;
    for (int trial = 0; trial < 40000 && tested < 150; ++trial) {
      const long X = 1 + static_cast<long>(rng.next() * 1998), Y = 1 + static_cast<long>(rng.next() * 998);
      const GridHit hit = grid_face(m, X, Y);
      if (!hit.strict) continue;
      // Signed distance to the left: ((x − p) × d)_z / |d| with p = (0.37, 0.52), d = (4, 3).
      const mpq_class x(X, 1000), y(Y, 1000);
      const mpq_class signed_left = ((x - mpq_class(37, 100)) * 3 * -1 + (y - mpq_class(52, 100)) * 4) / 5;
      const mpq_class along = ((x - mpq_class(37, 100)) * 4 + (y - mpq_class(52, 100)) * 3) / 5;
      const mpq_class d = side > 0 ? signed_left : mpq_class(-signed_left);
      if (d <= 0 || d > mpq_class(1, 4)) continue;
      // The line meets the grid for `along` in (−0.4, 0.6) from p (y = 0 at −0.173, y = 1 at 0.16,
      // x = 0 at −0.4625): keep well inside the part that is S.
      if (along < mpq_class(-1, 10) || along > mpq_class(1, 10)) continue;
      Vec3<K> pt(from_double<K>(x.get_d()), from_double<K>(y.get_d()), FT(0));
      if constexpr (K::is_exact) pt = Vec3<K>(FT(x), FT(y), FT(0));
      const auto got = wp.distance(hit.face, pt);
      REQUIRE(got);
      if constexpr (K::is_exact) {
        CHECK(K::sign(*got - FT(d), 0) == Sign::zero);
      } else {
        CHECK(*got == Approx(d.get_d()).margin(1e-12));
      }
      ++tested;
    }
    CHECK(tested >= 100);
  }
}

namespace {

// Unrolls a point of the prism cylinder_prism(r, span, cols, rows, h) to (s, z).
std::array<double, 2> unroll_prism(const std::array<double, 3>& x, double r, double span, int cols) {
  const double step = span / cols, chord = 2 * r * std::sin(step / 2);
  const double a = std::atan2(x[1], x[0]);
  const int col = std::min(cols - 1, std::max(0, static_cast<int>(std::floor(a / step))));
  const std::array<double, 3> v0{r * std::cos(col * step), r * std::sin(col * step), 0};
  const std::array<double, 3> v1{r * std::cos((col + 1) * step), r * std::sin((col + 1) * step), 0};
  const double ex = v1[0] - v0[0], ey = v1[1] - v0[1];
  const double frac = ((x[0] - v0[0]) * ex + (x[1] - v0[1]) * ey) / (ex * ex + ey * ey);
  return {chord * (col + frac), x[2]};
}

// Signed distance of q from the line a→b in the plane (positive on the left).
double signed_line_distance(const std::array<double, 2>& a, const std::array<double, 2>& b,
                            const std::array<double, 2>& q) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  return (dx * (q[1] - a[1]) - dy * (q[0] - a[0])) / std::hypot(dx, dy);
}
double along_line(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& q) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  return (dx * (q[0] - a[0]) + dy * (q[1] - a[1])) / std::hypot(dx, dy);
}

// For an unrolling `unroll` of a developable patch: random face points within δ of S on
// `side`, with feet well inside S, against the planar closed form. Returns the number tested.
template <Kernel K, class Unroll, class Admit>
int check_unrolled(const Mesh<K>& mesh, const Polyline<K>& S, int side, double delta, Unroll unroll, Admit admit,
                   double tolerance, int wanted) {
  DegeneracyLog log;
  WindowStats stats;
  const auto wp = propagate_from_source(mesh, S, side, from_double<K>(delta), log, stats);
  const auto a = unroll(S.points.front().xyz.to_double());
  const auto b = unroll(S.points.back().xyz.to_double());
  const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
  // Does the unrolling map a mesh face's orientation to the plane's? Then "left" agrees.
  const auto& t0 = mesh.face(0);
  const auto p0 = unroll(mesh.point(t0[0]).to_double()), p1 = unroll(mesh.point(t0[1]).to_double()),
             p2 = unroll(mesh.point(t0[2]).to_double());
  const double orientation = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]);
  const int plane_side = orientation > 0 ? side : -side;
  Rng rng{12345};
  int tested = 0;
  for (int trial = 0; trial < 20000 && tested < wanted; ++trial) {
    const int f = static_cast<int>(rng.next() * mesh.num_faces());
    const double u = 0.05 + 0.9 * rng.next(), v = 0.05 + 0.9 * rng.next() * (1 - u);
    const double w0 = 1 - u - v;
    if (w0 < 0.02) continue;
    using FT = typename K::FT;
    auto q = [](double dd) { return from_double<K>(dd); };
    const std::array<FT, 3> bary{q(w0), q(u), FT(1) - q(w0) - q(u)};
    const Vec3<K> x = in_face(mesh, f, bary);
    const auto xu = unroll(x.to_double());
    const double d = plane_side * signed_line_distance(a, b, xu);
    const double s = along_line(a, b, xu);
    if (d <= 1e-3 || d > delta * 0.98 || s < 0.2 * length || s > 0.8 * length || !admit(a, b, xu)) continue;
    const auto got = wp.distance(f, x);
    REQUIRE(got);
    CHECK(dbl<K>(*got) == Approx(d).margin(tolerance));
    ++tested;
  }
  return tested;
}

}  // namespace

// Both kernels. The exact run once missed the child through halfedge 788 on side +1: a
// radical of a radicand beyond DBL_MAX had a filter interval that excluded its value.
TEMPLATE_TEST_CASE("on a cylinder prism distances are those of the unrolled strip", "[windows]", DoubleKernel, ExactKernel) {
  using K = TestType;
  const double r = 1, span = kPi / 2, height = 1;
  const int cols = 24, rows = 10;
  const auto mesh = make_mesh<K>(cylinder_prism(r, span, cols, rows, height));
  const double step = span / cols, theta = (11 + 0.5) * step, alpha = 0.4, rc = r * std::cos(step / 2);
  const std::array<double, 3> t{-std::sin(theta), std::cos(theta), 0};
  DegeneracyLog log;
  const auto walk = trace_source_geodesic(mesh, triple(rc * std::cos(theta), rc * std::sin(theta), 0.43),
                                          triple(std::sin(alpha) * t[0], std::sin(alpha) * t[1], std::cos(alpha)), log);
  auto unroll = [&](const std::array<double, 3>& x) { return unroll_prism(x, r, span, cols); };
  auto any = [](const auto&, const auto&, const auto&) { return true; };
  // 1e-9: vertices are 17-digit decimals of cos and sin, so the prism unrolls isometrically
  // only to ~1e-16 per vertex; the oracle's own unrolling (atan2, a projection) adds ~1e-15.
  const int wanted = K::is_exact ? 25 : 150;
  for (int side : {+1, -1}) CHECK(check_unrolled(mesh, walk.curve, side, 0.2, unroll, any, 1e-9, wanted) == wanted);
}

TEMPLATE_TEST_CASE("on a cone patch distances are those of the unrolled sector", "[windows]", DoubleKernel, ExactKernel) {
  using K = TestType;
  const double half_angle = 0.5, rho0 = 0.5, rho1 = 1.5, span = kPi / 2;
  const int cols = 16, rows = 8;
  const auto mesh = make_mesh<K>(cone_patch(half_angle, rho0, rho1, span, cols, rows));
  auto generator = [&](int i) {
    const double a = span * i / cols;
    return std::array<double, 3>{std::sin(half_angle) * std::cos(a), std::sin(half_angle) * std::sin(a),
                                 std::cos(half_angle)};
  };
  auto dot3 = [](const std::array<double, 3>& p, const std::array<double, 3>& q) {
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  };
  std::vector<double> phi_at{0};
  for (int i = 0; i < cols; ++i) phi_at.push_back(phi_at.back() + std::acos(dot3(generator(i), generator(i + 1))));
  // Unrolled by exact trapezoids: a point of column col is rho·(cos φ, sin φ) with φ from the
  // column's left generator, measured in the column's plane.
  auto unroll = [&](const std::array<double, 3>& x) {
    const double rho = std::sqrt(dot3(x, x));
    const double a = std::atan2(x[1], x[0]);
    const int col = std::min(cols - 1, std::max(0, static_cast<int>(std::floor(a / (span / cols)))));
    const double within = std::acos(std::min(1.0, dot3(generator(col), x) / rho));
    const double phi = phi_at[col] + within;
    return std::array<double, 2>{rho * std::cos(phi), rho * std::sin(phi)};
  };
  const double a0 = span * 6.3 / cols, rr = std::sin(half_angle);
  DegeneracyLog log;
  const auto walk = trace_source_geodesic(mesh, triple(rr * std::cos(a0), rr * std::sin(a0), std::cos(half_angle)),
                                          triple(-std::sin(a0), std::cos(a0), 0.3), log);
  // The perpendicular from the point to S must stay off the sector's inner polygon: keep
  // points whose perpendicular segment stays beyond rho0 + 0.05 from the apex.
  auto admit = [&](const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& q) {
    const double dx = b[0] - a[0], dy = b[1] - a[1], len = std::hypot(dx, dy);
    const double s = along_line(a, b, q);
    const std::array<double, 2> foot{a[0] + dx / len * s, a[1] + dy / len * s};
    // Distance from the origin (apex) to the segment q–foot.
    const double ux = foot[0] - q[0], uy = foot[1] - q[1], uu = ux * ux + uy * uy;
    const double tau = uu > 0 ? std::clamp(-(q[0] * ux + q[1] * uy) / uu, 0.0, 1.0) : 0.0;
    return std::hypot(q[0] + tau * ux, q[1] + tau * uy) > rho0 + 0.05;
  };
  // 1e-7: as in the walk's cone test, acos near 1 in the oracle's unrolling loses half the
  // digits (~1e-8 in angle at worst) on unit-sized coordinates.
  const int wanted = K::is_exact ? 25 : 150;
  for (int side : {+1, -1}) CHECK(check_unrolled(mesh, walk.curve, side, 0.2, unroll, admit, 1e-7, wanted) == wanted);
}

TEMPLATE_TEST_CASE("a spherical and a saddle vertex reached by windows each emit a pseudo-source", "[windows]",
                   DoubleKernel, ExactKernel) {
  using K = TestType;
  for (const auto& [raw, kind] : {std::pair{vertex_star(7, 0.45, 0), VertexKind::spherical},
                                  std::pair{vertex_star(8, 0.05, 0.35), VertexKind::saddle}}) {
    const auto mesh = make_mesh<K>(raw);
    REQUIRE(mesh.kind(0) == kind);
    DegeneracyLog log;
    // A walk along +x passing the apex 0.15 to its right: the apex is on the left side.
    const auto walk = trace_source_geodesic(mesh, triple(-0.5, -0.15, 0.3), triple(1, 0, 0), log);
    for (const auto& p : walk.curve.points) REQUIRE(!(p.kind == PointKind::vertex && p.vertex == 0));
    // The walk bends round the apex; whichever side holds it must reach it.
    int at_apex = 0;
    for (int side : {+1, -1}) {
      WindowStats stats;
      const auto wp = propagate_from_source(mesh, walk.curve, side, K::from_int(1) / K::from_int(2), log, stats);
      int here = 0;
      for (const auto& ps : wp.pseudo_sources()) {
        if (ps.vertex != 0) continue;
        ++here;
        CHECK(ps.kind == kind);
        // σ is the apex's distance in the window that reached it. (Not the minimum over all
        // windows at the apex: there the pseudo-source's own windows tie with it exactly,
        // and an exact tie costs the exact kernel a full zero test.)
        REQUIRE(ps.window >= 0);
        const auto& reached_by = wp.windows()[static_cast<size_t>(ps.window)];
        CHECK(K::to_double(wp.window_distance(reached_by, mesh.point(0))) ==
              Approx(K::to_double(ps.sigma)).margin(1e-12));
        CHECK(wp.covers(reached_by, mesh.point(0)));
        CHECK(stats.splits >= 1);
        int from_apex = 0;
        for (const auto& w : wp.windows())
          if (w.kind == WindowKind::vertex && w.pseudo_source == 0) ++from_apex;
        CHECK(from_apex >= 1);
        if (kind == VertexKind::saddle) {
          // Beyond a saddle the pseudo-source's fan fills the gap between the windows passing
          // it, and a window's ray that starts at the apex is one line with the fan's outer
          // ray, in every face of the apex's star it crosses: one ray id (else the upper
          // bound compares that line with itself, an exact tie).
          std::set<std::int64_t> fan_rays;
          for (const auto& w : wp.windows())
            if (w.kind == WindowKind::vertex && w.pseudo_source == 0) fan_rays.insert({w.ray_id[0], w.ray_id[1]});
          int starting = 0;
          for (const auto& w : wp.windows())
            for (int r = 0; r < 2; ++r)
              if (w.kind == WindowKind::linear && w.ray_start[static_cast<size_t>(r)] == 0) {
                ++starting;
                INFO("window " << w.id << " (face " << w.face << "), ray " << r);
                CHECK(fan_rays.count(w.ray_id[static_cast<size_t>(r)]) == 1);
              }
          CHECK(starting >= 2);
        }
      }
      CHECK(here <= 1);
      at_apex += here;
    }
    CHECK(at_apex == 1);
  }
}

TEST_CASE("the two kernels give the same distances on a non-degenerate curved mesh", "[windows]") {
  // The generic bump of the walk tests: no flat vertices, no symmetry.
  const RawMesh raw = bump_grid();
  const auto dm = make_mesh<DoubleKernel>(raw);
  const auto em = make_mesh<ExactKernel>(raw);
  const auto p = triple(0.93, 0.71, 0.1);
  const auto d = triple(1, 0.37, 0);
  DegeneracyLog dl, el;
  const auto dw = trace_source_geodesic(dm, p, d, dl);
  const auto ew = trace_source_geodesic(em, p, d, el);
  for (int side : {+1, -1}) {
    WindowStats ds, es;
    const auto dp = propagate_from_source(dm, dw.curve, side, 0.2, dl, ds);
    const auto ep = propagate_from_source(em, ew.curve, side, ExactKernel::FT(mpq_class(1, 5)), el, es);
    INFO("side " << side << ": " << ds.windows_created << " double windows, " << es.windows_created << " exact");
    CHECK(dl.size() == 0);
    CHECK(el.size() == 0);
    CHECK(ds.pseudo_sources > 0);
    // Window counts may differ where the double kernel takes a near-degenerate decision
    // the other way, so what is compared is d(x, S) at face points that both cover.
    Rng rng{99};
    int compared = 0;
    for (int trial = 0; trial < 3000 && compared < 150; ++trial) {
      const int f = static_cast<int>(rng.next() * dm.num_faces());
      const mpq_class u(1 + static_cast<long>(rng.next() * 90), 100), v(1 + static_cast<long>(rng.next() * 90), 100);
      if (u + v >= 1) continue;
      const mpq_class w0 = 1 - u - v;
      const auto& t = dm.face(f);
      auto dpt = [&](int c) { return dm.point(t[c]); };
      const Vec3<DoubleKernel> xd = w0.get_d() * dpt(0) + u.get_d() * dpt(1) + v.get_d() * dpt(2);
      const Vec3<ExactKernel> xe = ExactKernel::FT(w0) * em.point(t[0]) + ExactKernel::FT(u) * em.point(t[1]) +
                                   ExactKernel::FT(v) * em.point(t[2]);
      const auto a = dp.distance(f, xd);
      const auto b = ep.distance(f, xe);
      if (!a || !b || *a > 0.19) continue;
      CHECK(*a == Approx(ExactKernel::to_double(*b)).margin(1e-9));
      ++compared;
    }
    CHECK(compared >= 50);
  }
}

namespace {


// d(x, S) on both sides of S from the windows, against CGAL's exact-in-double shortest paths
// (one tree per query point, rooted at the point, S's samples as targets; docs/algorithm.md §14.2).
void compare_with_cgal(const RawMesh& raw, const std::array<InputNumber, 3>& p, const std::array<InputNumber, 3>& d,
                       double delta, int wanted) {
  using K = DoubleKernel;
  const auto mesh = make_mesh<K>(raw);
  DegeneracyLog log;
  const auto walk = trace_source_geodesic(mesh, p, d, log);
  const auto& S = walk.curve.points;
  WindowStats ls, rs;
  const auto left = propagate_from_source(mesh, walk.curve, +1, delta, log, ls);
  const auto right = propagate_from_source(mesh, walk.curve, -1, delta, log, rs);
  const check_detail::CheckMesh cm = check_detail::make_check_mesh(mesh.raw(), mesh.topology());

  // Samples of S strictly inside the faces of its segments, spacing at most h.
  const double h = delta / 40;
  struct Sample {
    int face;
    std::array<double, 3> bary;
    check_detail::V3 x;
    double s;  // arclength
  };
  std::vector<Sample> samples;
  double arclength = 0;
  for (size_t i = 0; i + 1 < S.size(); ++i) {
    const auto a = S[i].xyz.to_double(), b = S[i + 1].xyz.to_double();
    const check_detail::V3 A{a[0], a[1], a[2]}, B{b[0], b[1], b[2]};
    const double len = check_detail::distance(A, B);
    // The segment's face: the one both ends touch (S does not run along edges here).
    int f = -1;
    for (int g : {S[i].face, S[i + 1].face,
                  S[i].kind == PointKind::edge && mesh.twin(S[i].halfedge) >= 0 ? Mesh<K>::face_of(mesh.twin(S[i].halfedge)) : -1}) {
      if (g < 0) continue;
      const auto ba = bary_in(cm, g, A), bb = bary_in(cm, g, B);
      if (std::min({ba[0], ba[1], ba[2], bb[0], bb[1], bb[2]}) > -1e-9) f = g;
    }
    REQUIRE(f >= 0);
    const int n = std::max(1, static_cast<int>(std::ceil(len / h)));
    for (int k = 0; k < n; ++k) {
      const double tau = (k + 0.5) / n;
      const check_detail::V3 x = A + tau * (B - A);
      samples.push_back({f, bary_in(cm, f, x), x, arclength + tau * len});
    }
    arclength += len;
  }
  const check_detail::V3 s_front = samples.front().x, s_back = samples.back().x;
  std::vector<check_detail::V3> boundary;
  for (int v = 0; v < cm.num_vertices(); ++v)
    if (cm.boundary_vertex[v]) boundary.push_back(cm.P[v]);

  check_detail::RegionShortestPaths oracle(cm);
  Rng rng{2024};
  const double radius = 1.6 * delta;
  int near = 0, far = 0;
  for (int trial = 0; trial < 50 * wanted && near + far < wanted; ++trial) {
    // A random point in a random face near S.
    const Sample& anchor = samples[static_cast<size_t>(rng.next() * samples.size())];
    if (anchor.s < 0.1 * arclength || anchor.s > 0.9 * arclength) continue;
    std::vector<int> ball;
    for (int f = 0; f < cm.num_faces(); ++f) {
      const auto& t = cm.F[f];
      bool in = false;
      for (int v : t) in = in || check_detail::distance(cm.P[v], anchor.x) < 1.5 * delta;
      if (in) ball.push_back(f);
    }
    const int f = ball[static_cast<size_t>(rng.next() * ball.size())];
    const double u = 0.05 + 0.9 * rng.next(), v = (0.95 - u) * rng.next() + 0.025;
    const std::array<double, 3> b{1 - u - v, u, v};
    if (std::min({b[0], b[1], b[2]}) < 0.02) continue;
    const check_detail::V3 x = cm.point(f, b);
    // Away from S's ends (no end caps: thesis ch. 4) and from the boundary (no boundary
    // pseudo-sources): nothing within 1.6δ.
    if (check_detail::distance(x, s_front) < radius + delta || check_detail::distance(x, s_back) < radius + delta) continue;
    bool near_boundary = false;
    for (const auto& q : boundary) near_boundary = near_boundary || check_detail::distance(x, q) < radius;
    if (near_boundary) continue;
    // The tree on the faces within the ball of radius 1.6δ round x: exact for paths ≤ 1.6δ.
    std::vector<int> region;
    for (int g = 0; g < cm.num_faces(); ++g) {
      bool in = false;
      for (int w : cm.F[g]) in = in || check_detail::distance(cm.P[w], x) < radius;
      if (in) region.push_back(g);
    }
    oracle.build(region, f, b);
    double cgal = 1e300;
    for (const Sample& s : samples) {
      if (check_detail::distance(s.x, x) > radius || !oracle.contains(s.face)) continue;
      const double dd = oracle.distance(s.face, s.bary);
      if (dd >= 0) cgal = std::min(cgal, dd);
    }
    if (cgal > 1.5 * delta) continue;
    const Vec3<K> xk(x.x, x.y, x.z);
    std::optional<double> mine;
    for (const auto* wp : {&left, &right}) {
      const auto dd = wp->distance(f, xk);
      if (dd && (!mine || *dd < *mine)) mine = dd;
    }
    // The samples' spacing h: the nearest sample is within h/2 of the foot along S, so CGAL's
    // sampled distance exceeds the true one by at most sqrt(d² + h²/4) − d ≤ min(h/2, h²/(8d)),
    // doubled for the surface's curvature over that stretch; 1e-9 for rounding.
    const double slack = std::min(h / 2, h * h / (4 * cgal)) + 1e-9;
    INFO("point " << x.x << " " << x.y << " " << x.z << " in face " << f << ": CGAL " << cgal << ", windows "
                  << (mine ? *mine : -1.0));
    if (cgal <= delta - slack) {
      REQUIRE(mine);
      CHECK(*mine <= cgal + 1e-9);         // the windows hold the shortest path
      CHECK(*mine >= cgal - slack);        // and no path shorter than one that exists
      ++near;
    } else if (cgal > delta + 1e-9) {
      if (mine) CHECK(*mine > delta - 1e-9);  // beyond δ stays beyond δ
      ++far;
    }
  }
  INFO("tested " << near << " points within δ and " << far << " beyond; windows " << ls.windows_created << " + "
                 << rs.windows_created << ", pseudo-sources " << ls.pseudo_sources + rs.pseudo_sources);
  CHECK(near >= wanted / 2);
  CHECK(ls.pseudo_sources + rs.pseudo_sources > 0);
}

}  // namespace

TEST_CASE("on a sphere cap window distances agree with CGAL's shortest paths", "[windows]") {
  compare_with_cgal(generate("hat", 2000), triple(0.3, 0.2, std::sqrt(1 - 0.13)), triple(1, -0.5, 0), 0.15, 200);
}

TEST_CASE("on the synthetic roof window distances agree with CGAL's shortest paths", "[windows]") {
  compare_with_cgal(generate("roof", 2000), triple(2.1, 2.9, 0.5), triple(1, 0.23, 0), 0.3, 200);
}

// Point-source mode (the butterfly search's engine; thesis 3.2, Fig. 3.4).

TEMPLATE_TEST_CASE("a point source on a plane: every window is the point's, distances are Euclidean", "[windows]",
                   DoubleKernel, ExactKernel) {
  using K = TestType;
  using FT = typename K::FT;
  const auto mesh = make_mesh<K>(flat_grid(20, 10, "0.05"));
  // x = (0.512, 0.263) inside a face; the cone from up-left (−1, 1) clockwise to up-right (1, 1).
  const FT xx = K::from_input(exact("0.512")), xy = K::from_input(exact("0.263"));
  const Vec3<K> x(xx, xy, FT(0));
  int face = -1;
  for (int f = 0; f < mesh.num_faces() && face < 0; ++f) {
    bool in = true;
    const auto& t = mesh.face(f);
    for (int i = 0; i < 3; ++i)
      in = in && K::sign(orientation_value<K>(mesh.point(t[i]), mesh.point(t[(i + 1) % 3]), x, mesh.normal(f)), 1.0) ==
                     Sign::positive;
    if (in) face = f;
  }
  REQUIRE(face >= 0);
  PointSource<K> ps{face, x, Vec3<K>(FT(-1), FT(1), FT(0)), Vec3<K>(FT(1), FT(1), FT(0))};
  DegeneracyLog log;
  WindowStats stats;
  const WindowPropagation<K> wp(mesh, ps, FT(10), log, stats);
  CHECK(stats.windows_created > 50);
  CHECK(stats.pseudo_sources == 0);  // every interior vertex of a plane is flat
  for (const auto& w : wp.windows()) {
    CHECK(w.kind == WindowKind::vertex);
    CHECK(K::sign(w.sigma, 1.0) == Sign::zero);
    CHECK(K::sign(w.source_point.x - xx, 1.0) == Sign::zero);  // the point itself, unfolded exactly
    CHECK(K::sign(w.source_point.y - xy, 1.0) == Sign::zero);
  }
  // Lattice points strictly inside faces: in the cone (|dx| < dy) at distance |y − x|,
  // outside it not covered.
  long inside = 0, outside = 0;
  for (int i = 1; i < 200; i += 3) {
    for (int j = 1; j < 100; j += 3) {
      const long X = 5 * i + 1, Y = 5 * j + 2;  // thousandths, off the grid lines and diagonals
      if (X % 50 == 0 || Y % 50 == 0 || X % 50 == Y % 50) continue;
      const FT px = K::from_input(rational(mpq_class(X, 1000))), py = K::from_input(rational(mpq_class(Y, 1000)));
      const Vec3<K> y(px, py, FT(0));
      const GridHit hit = grid_face(20, 2 * X, 2 * Y);  // grid_face works in units of 1/2000 here
      if (!hit.strict) continue;
      const auto d = wp.distance(hit.face, y);
      const double dx = X / 1000.0 - 0.512, dy = Y / 1000.0 - 0.263;
      if (std::abs(dx) < dy - 1e-9) {
        REQUIRE(d);
        const FT r2 = (px - xx) * (px - xx) + (py - xy) * (py - xy);
        CHECK(K::to_double(*d * *d - r2) == Approx(0).margin(1e-12));
        if constexpr (K::is_exact) CHECK(K::sign(*d * *d - r2, 1.0) == Sign::zero);
        ++inside;
      } else if (std::abs(dx) > dy + 1e-9) {
        CHECK(!d);
        ++outside;
      }
    }
  }
  CHECK(inside > 100);
  CHECK(outside > 100);
}

TEST_CASE("a point source on a sphere cap holds every traced geodesic of its cone", "[windows]") {
  using K = DoubleKernel;
  const auto mesh = make_mesh<K>(generate("hat", 2000));
  DegeneracyLog log;
  // A point inside a face near (0.2, 0.1) and a cone of ±0.4 rad about direction (1, 0.3, ·).
  const auto snapped = snap_to_mesh(mesh, triple(0.2, 0.1, 0.97), log);
  int f = snapped.point.face;
  const auto& t = mesh.face(f);
  const Vec3<K> x = (1.0 / 3) * (mesh.point(t[0]) + mesh.point(t[1]) + mesh.point(t[2]));
  const Vec3<K> n = mesh.normal(f);
  const double nn = std::sqrt(dot<K>(n, n));
  auto tangent = [&](double a) {  // unit tangent of f at angle a from (1, 0.3, 0) projected
    Vec3<K> e1(1, 0.3, 0);
    e1 = e1 - (dot<K>(e1, n) / (nn * nn)) * n;
    e1 = (1 / std::sqrt(dot<K>(e1, e1))) * e1;
    const Vec3<K> e2 = (1 / nn) * cross<K>(n, e1);
    return std::cos(a) * e1 + std::sin(a) * e2;
  };
  const double half = 0.4;
  PointSource<K> ps{f, x, tangent(half), tangent(-half)};  // left is counter-clockwise of right
  WindowStats stats;
  const WindowPropagation<K> wp(mesh, ps, 10.0, log, stats);
  CHECK(stats.pseudo_sources > 0);
  long checked = 0;
  for (int k = 0; k < 40; ++k) {
    const double a = -half + 2 * half * (k + 0.5) / 40;
    SurfacePoint<K> start;
    start.kind = PointKind::face;
    start.face = f;
    start.xyz = x;
    const Polyline<K> g = walk_to_boundary(mesh, start, f, tangent(a), log);
    double s = 0;
    for (size_t i = 1; i < g.points.size(); ++i) {
      const auto pa = g.points[i - 1].xyz.to_double(), pb = g.points[i].xyz.to_double();
      const double len = std::sqrt((pb[0] - pa[0]) * (pb[0] - pa[0]) + (pb[1] - pa[1]) * (pb[1] - pa[1]) +
                                   (pb[2] - pa[2]) * (pb[2] - pa[2]));
      const Vec3<K> mid = 0.5 * (g.points[i - 1].xyz + g.points[i].xyz);
      const int face = g.points[i].face;  // the face the walk crossed (walk.h: points carry it)
      // Some window of that face holds this geodesic: its distance there is the arclength.
      double best = 1e300;
      for (int id : wp.windows_in_face(face)) {
        const auto& w = wp.windows()[static_cast<size_t>(id)];
        if (!wp.covers(w, mid)) continue;
        best = std::min(best, std::abs(wp.window_distance(w, mid) - (s + len / 2)));
      }
      INFO("direction " << k << ", segment " << i << " of " << g.points.size() - 1);
      CHECK(best < 1e-9);
      s += len;
      ++checked;
    }
  }
  CHECK(checked > 200);
}

TEMPLATE_TEST_CASE(
    "a boundary ray up a column of edges: no window of width zero beyond it, one pseudo-source where it meets a saddle",
    "[windows]", DoubleKernel, ExactKernel) {
  using K = TestType;
  // The 0.1 grid with its diagonals mirrored about the column x = 0.5 and vertex (0.5, 0.6)
  // raised by 0.1. The saddle (0.4, 0.6) beside it is a pseudo-source within δ of S, and its
  // cone's boundary runs up the column x = 0.4, along edges. Beyond such an edge the window
  // held only its ray: a window of width zero, whose arc about the pseudo-source the upper
  // bound then took to be a diameter (under the exact kernel, "division by zero").
  const auto id = mirrored_grid_vertex;
  const auto mesh = make_mesh<K>(mirrored_grid(5, 6, "0.1"));
  DegeneracyLog log;
  const auto walk = trace_source_geodesic(mesh, triple("0.05", "0.5", "0"), triple("1", "0", "0"), log);
  WindowStats stats;
  const auto wp = propagate_from_source(mesh, walk.curve, +1, K::from_int(1) / K::from_int(4), log, stats);
  int along_column = 0;  // windows of the saddle's cone, whose boundary runs up the column
  for (const auto& w : wp.windows()) {
    const Vec3<K>& n = mesh.normal(w.face);
    INFO("window " << w.id << " in face " << w.face);
    if (w.kind == WindowKind::vertex) {
      // Two rays from one point: a sector of positive angle.
      CHECK(K::sign(dot<K>(cross<K>(w.dir[0], w.dir[1]), n), 1.0) != Sign::zero);
      if (w.pseudo_source == id(4, 6)) ++along_column;
    } else {
      // Two parallel rays: a strip of positive width.
      CHECK(K::sign(dot<K>(cross<K>(w.dir[0], w.base[1] - w.base[0]), n), 1.0) != Sign::zero);
    }
  }
  CHECK(along_column > 0);  // the saddle's cone was propagated, so the case was exercised
  // The saddle is reached up that column twice, in the faces either side of it: by the cone
  // of S's vertex (0.4, 0.5) along its edge, and by the strip beside it along the same ray.
  // One arrival: one pseudo-source (two laid the same cone twice over, an exact tie for the
  // upper bound).
  int at_saddle = 0;
  for (const auto& ps : wp.pseudo_sources())
    if (ps.vertex == id(4, 6)) ++at_saddle;
  CHECK(at_saddle == 1);
}

TEMPLATE_TEST_CASE(
    "a fan ray along an edge to a saddle: the window beyond the saddle keys that line as the saddle's own fan does",
    "[windows]", DoubleKernel, ExactKernel) {
  using K = TestType;
  // Degeneracy case 0008: the 0.1 grid with its diagonals mirrored about x = 0.5 and vertex
  // (0.5, 0.7) raised by 0.1, S along the row y = 0.5, δ 0.25. The saddles beside the raised
  // vertex are pseudo-sources whose cone boundaries run exactly along column edges to the next
  // saddle up the column, which is reached along that edge and emits its own fan. A window
  // beyond that saddle whose boundary starts there lies on a line through it that the saddle's
  // fan bounds too: it must carry the fan's ray id (windows.h: Window::ray_id), else a later
  // stage compares the line with itself (an exact zero, README "Robustness").
  const auto mesh = make_mesh<K>(mirrored_grid(5, 7, "0.1"));
  DegeneracyLog log;
  const auto walk = trace_source_geodesic(mesh, triple("0.05", "0.5", "0"), triple("1", "0", "0"), log);
  WindowStats stats;
  const auto wp = propagate_from_source(mesh, walk.curve, +1, K::from_int(1) / K::from_int(4), log, stats);
  const auto& ws = wp.windows();
  // Every ray id of a saddle's own fan sectors.
  auto fan_rays = [&](int x) {
    std::set<std::int64_t> ids;
    for (const auto& f : ws)
      if (f.origin == WindowOrigin::fan_sector && f.pseudo_source == x) ids.insert(f.ray_id.begin(), f.ray_id.end());
    return ids;
  };
  int beyond = 0;  // windows beyond a saddle reached along a fan ray that runs along an edge
  for (const auto& w : ws) {
    if (w.origin != WindowOrigin::through_edge || w.parent < 0) continue;
    const auto& fan = ws[static_cast<size_t>(w.parent)];
    if (fan.origin != WindowOrigin::fan_sector) continue;
    for (int r = 0; r < 2; ++r) {
      const int x = w.ray_start[static_cast<size_t>(r)];
      if (x < 0 || x == fan.pseudo_source || mesh.kind(x) != VertexKind::saddle) continue;
      // x is a corner of the fan's face on one of the fan's rays: the ray runs along the edge
      // from the pseudo-source to x (decided here from the geometry, not the window's record).
      const auto& tri = mesh.face(fan.face);
      if (std::find(tri.begin(), tri.end(), x) == tri.end()) continue;
      const Vec3<K> cx = mesh.point(x) - mesh.point(fan.pseudo_source);
      const bool along = std::any_of(fan.dir, fan.dir + 2, [&](const Vec3<K>& d) {
        return K::sign(dot<K>(cross<K>(d, cx), mesh.normal(fan.face)), d.approx_norm() * cx.approx_norm()) == Sign::zero;
      });
      if (!along) continue;
      INFO("window " << w.id << " (face " << w.face << ") beyond saddle " << x << ", fan of " << fan.pseudo_source);
      CHECK(fan_rays(x).count(w.ray_id[static_cast<size_t>(r)]) == 1);
      ++beyond;
    }
  }
  CHECK(beyond > 0);  // the configuration was met
}

TEST_CASE("a strip ending at a joint just past a right-angled edge crossing is its parent's strip, number for number",
          "[windows]") {
  using K = ExactKernel;
  using FT = K::FT;
  // On valley_grid, S0 along the row y = 0.35 (a geodesic) crosses the column edge x = 0.3 at
  // right angles at X, so the perpendicular there runs along that edge, through vertex
  // (0.3, 0.4): a coincidence of the input. A severed chain of S0 cut just beyond X, at
  // J = X + ((√2 − 1)/10, 0, 0) (a cut point is a deep number), turns left to vertex (0.4, 0.4)
  // and up the column x = 0.4 (a geodesic) to the boundary, with joints at J and (0.4, 0.4).
  // Under the exact kernel the strip from X to J takes S0's line from S0's own numbers
  // (windows.cpp, beside_joint), so deciding a vertex on its perpendicular costs what it cost
  // on S0 (the 288-face terrain's exact run could not prove it with J's numbers).
  const auto id = mirrored_grid_vertex;
  const auto mesh = make_mesh<K>(valley_grid());
  DegeneracyLog log;
  const auto row = trace_source_geodesic(mesh, triple("0.05", "0.35", "0.025"), triple("1", "0", "0"), log);
  Polyline<K> S;
  for (const auto& X : row.curve.points) {
    S.points.push_back(X);
    if (X.kind == PointKind::edge && K::sign(X.xyz.x - FT(mpq_class(3, 10)), 1.0) == Sign::zero) break;
  }
  REQUIRE(S.points.back().kind == PointKind::edge);
  const int at_X = static_cast<int>(S.points.size()) - 1;
  const int face = 2 * (3 * 10 + 3) + 1;  // the upper left triangle of the cell (0.3, 0.3)–(0.4, 0.4)
  SurfacePoint<K> J;
  J.kind = PointKind::face;
  J.face = face;
  J.xyz = S.points.back().xyz + ((K::sqrt_of_rational(mpq_class(2)) - FT(1)) / FT(10)) * Vec3<K>(FT(1), FT(0), FT(0));
  S.points.push_back(J);
  const std::vector<std::size_t> joints{S.points.size() - 1, S.points.size()};
  for (int j = 4; j <= 10; ++j) {
    SurfacePoint<K> X;
    X.kind = PointKind::vertex;
    X.vertex = id(4, j);
    X.face = Mesh<K>::face_of(mesh.vertex_halfedge(X.vertex));
    X.xyz = mesh.point(X.vertex);
    S.points.push_back(X);
  }
  const FT delta = K::from_int(1) / K::from_int(4);
  WindowStats stats;
  const auto chain = propagate_from_source(mesh, S, +1, delta, log, stats, joints);
  const auto parent = propagate_from_source(mesh, row.curve, +1, delta, log, stats);
  auto strip = [&](const WindowPropagation<K>& wp) -> const Window<K>* {
    for (const auto& w : wp.windows())
      if (w.origin == WindowOrigin::source_segment && w.segment == at_X) return &w;
    return nullptr;
  };
  const Window<K>* mine = strip(chain);
  const Window<K>* theirs = strip(parent);
  REQUIRE(mine != nullptr);
  REQUIRE(theirs != nullptr);
  REQUIRE(mine->face == face);
  REQUIRE(theirs->face == face);
  // One line from one set of numbers: the same point, normal and norm (K::same: one value).
  for (const auto& [a, b] : {std::pair{mine->axis.x, theirs->axis.x}, std::pair{mine->axis.y, theirs->axis.y},
                             std::pair{mine->axis.z, theirs->axis.z}, std::pair{mine->inv_norm, theirs->inv_norm}})
    CHECK(K::same(a, b));
  CHECK(same_point(mine->source_point, theirs->source_point));
  // The vertex on the perpendicular at X is found on the strip's ray (closed cones: reached).
  bool on_ray = false;
  for (int k = 0; k < 3; ++k)
    if (mesh.face(face)[k] == id(3, 4) && ((mine->ray_vertices[0] | mine->ray_vertices[1]) >> k & 1u)) on_ray = true;
  CHECK(on_ray);
}
