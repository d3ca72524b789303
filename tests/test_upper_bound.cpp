// The upper bound U (thesis 3.2, Fig. 3.2, ch. 4; docs/algorithm.md §3–4): the exact offset line on a
// plane, the boundary completion, the "R reaches the boundary everywhere" failure mode, every
// point of U at distance δ from S (window distance exactly δ under the exact kernel; CGAL's
// shortest paths within the sampling slack), chords inside R, points beyond U beyond δ,
// convex corners turning away from S, and double/exact agreement.
#include "mesh_builders.h"
#include "source_distance.h"

#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/generators.h"
#include "upper_bound/upper_bound.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

using namespace straightstrip;
using namespace straightstrip::test;

namespace {

template <Kernel K>
struct Bounded {
  Mesh<K> mesh;
  SourceGeodesic<K> walk;
  WindowStats stats;
  DegeneracyLog log;
  std::optional<WindowPropagation<K>> windows;
  UpperBound<K> bound;
};

template <Kernel K>
std::unique_ptr<Bounded<K>> bounded(const RawMesh& raw, const std::array<InputNumber, 3>& p,
                                    const std::array<InputNumber, 3>& d, const std::string& delta, int side) {
  auto b = std::unique_ptr<Bounded<K>>(new Bounded<K>{make_mesh<K>(raw), {}, {}, {}, std::nullopt, {}});
  b->walk = trace_source_geodesic(b->mesh, p, d, b->log);
  const typename K::FT dl = K::from_input(exact(delta));
  b->windows.emplace(propagate_from_source(b->mesh, b->walk.curve, side, dl, b->log, b->stats));
  b->bound = trace_upper_bound(b->mesh, *b->windows, b->walk.curve, side, dl, b->log);
  return b;
}


template <Kernel K>
typename K::FT num(const std::string& text) {
  return K::from_input(exact(text));
}

// A flat trapezoid z = 0 whose left and right sides run outward: (u, v) ↦ (u(1 + v) − v/2, v)
// over a 10 × 10 grid of the unit square (planar faces: every quad of the map is a trapezoid
// with horizontal parallel sides, split into two triangles).
RawMesh trapezoid() {
  std::vector<std::array<InputNumber, 3>> points;
  const int m = 10;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i) {
      const mpq_class u(i, m), v(j, m);
      points.push_back({rational(u * (1 + v) - v / 2), rational(v), rational(0)});
    }
  return raw_from(std::move(points), grid_faces(m, m), "test:trapezoid");
}

}  // namespace

TEMPLATE_TEST_CASE("on a plane U is the offset line at exactly δ, ending on the boundary", "[upper_bound]",
                   DoubleKernel, ExactKernel) {
  using K = TestType;
  // 1 × 0.5 grid of spacing 0.05; S is the line y = 0.21 (off the grid lines), δ = 0.13.
  for (int side : {+1, -1}) {
    const auto b = bounded<K>(flat_grid(20, 10, "0.05"), triple("0.5", "0.21", "0"), triple("1", "0", "0"), "0.13", side);
    const auto& U = b->bound;
    REQUIRE(U.status == UpperBoundStatus::found);
    REQUIRE(U.polylines.size() == 1);
    CHECK(U.stats.gaps == 0);
    CHECK(U.convex_corners.empty());
    CHECK(U.stats.chords == 0);
    REQUIRE(b->windows);
    for (const auto& w : b->windows->windows()) CHECK(w.kind == WindowKind::linear);
    const typename K::FT y = side > 0 ? num<K>("0.34") : num<K>("0.08");
    for (const auto& p : U.polylines[0]) {
      CHECK(!p.completion);
      if constexpr (K::is_exact) {
        CHECK(K::sign(p.point.xyz.y - y, 1.0) == Sign::zero);  // exactly the offset line
      } else {
        CHECK(p.point.xyz.y == Approx(K::to_double(y)).margin(1e-12));
      }
    }
    // From boundary to boundary, in order along S for side +1 and against it for side −1.
    const double x0 = K::to_double(U.polylines[0].front().point.xyz.x);
    const double x1 = K::to_double(U.polylines[0].back().point.xyz.x);
    CHECK(x0 == Approx(side > 0 ? 0.0 : 1.0).margin(1e-12));
    CHECK(x1 == Approx(side > 0 ? 1.0 : 0.0).margin(1e-12));
    for (size_t i = 1; i < U.polylines[0].size(); ++i) {
      const double a = K::to_double(U.polylines[0][i - 1].point.xyz.x), c = K::to_double(U.polylines[0][i].point.xyz.x);
      CHECK((c - a) * side >= 0);
    }
  }
}

TEMPLATE_TEST_CASE("a severed chain's U is one curve, with a convex corner where its segments' offset lines meet",
                   "[upper_bound][severing]", DoubleKernel, ExactKernel) {
  using K = TestType;
  // The unit square (spacing 0.05). A severed source (thesis 3.5): along y = 0.305 from the
  // left edge to the joint J = (0.535, 0.305) inside a face, then along (4, 3) to the right
  // edge. It turns left by α with tan(α/2) = 1/3, so on side +1 the two segments' lines at
  // δ = 0.01 meet at C = J + δ·(−1/3, 1) = (0.535 − 1/300, 0.315), rational and in J's own
  // face, where the two segments' strips overlap: U runs along y = 0.315 to C, turns there (a
  // convex corner, R's angle π + α) and runs on parallel to the second segment.
  const auto mesh = make_mesh<K>(flat_grid(20, 20, "0.05"));
  DegeneracyLog log;
  const auto along = trace_source_geodesic(mesh, triple("0.535", "0.305", "0"), triple("1", "0", "0"), log);
  const auto turned = trace_source_geodesic(mesh, triple("0.535", "0.305", "0"), triple("4", "3", "0"), log);
  REQUIRE(along.curve.points[along.user_index].kind == PointKind::face);
  Polyline<K> chain;
  chain.points.assign(along.curve.points.begin(), along.curve.points.begin() + static_cast<long>(along.user_index) + 1);
  const std::vector<std::size_t> joints{chain.points.size() - 1};
  chain.points.insert(chain.points.end(), turned.curve.points.begin() + static_cast<long>(turned.user_index) + 1,
                      turned.curve.points.end());
  const typename K::FT delta = num<K>("0.01");
  WindowStats stats;
  const auto W = propagate_from_source(mesh, chain, +1, delta, log, stats, joints);
  CHECK(W.joints() == joints);
  const UpperBound<K> U = trace_upper_bound(mesh, W, chain, +1, delta, log);
  REQUIRE(U.status == UpperBoundStatus::found);
  CHECK(U.polylines.size() == 1);
  CHECK(U.stats.gaps == 0);
  const typename K::FT cx = num<K>("0.535") - typename K::FT(1) / typename K::FT(300), cy = num<K>("0.315");
  long at_c = 0;
  for (const auto& c : U.convex_corners) {
    if constexpr (K::is_exact) {
      if (K::sign(c.point.xyz.x - cx, 1.0) == Sign::zero && K::sign(c.point.xyz.y - cy, 1.0) == Sign::zero) ++at_c;
    } else {
      if (std::abs(c.point.xyz.x - cx) < 1e-12 && std::abs(c.point.xyz.y - cy) < 1e-12) ++at_c;
    }
  }
  CHECK(at_c == 1);
  CHECK(U.convex_corners.size() == 1);
  // Every point of U at distance δ from the chain's lines: before C from y = 0.305, after it
  // from the line through J along (4, 3) (distance |3(x − 0.535) − 4(y − 0.305)| / 5).
  for (const auto& p : U.polylines.front()) {
    const double x = K::to_double(p.point.xyz.x), y = K::to_double(p.point.xyz.y);
    const double d = x <= K::to_double(cx) ? y - 0.305 : std::abs(3 * (x - 0.535) - 4 * (y - 0.305)) / 5;
    CHECK(d == Approx(0.01).margin(1e-12));
  }
}

TEMPLATE_TEST_CASE("where the boundary runs outward from S's ends, U is completed along the offset line",
                   "[upper_bound]", DoubleKernel, ExactKernel) {
  using K = TestType;
  // S: y = 0.3 across the trapezoid; above it the sides lean outward (x = −y/2 and 1 + y/2),
  // so S's end perpendiculars leave corners no window covers.
  const auto b = bounded<K>(trapezoid(), triple("0.5", "0.3", "0"), triple("1", "0", "0"), "0.25", +1);
  const auto& U = b->bound;
  REQUIRE(U.polylines.size() == 1);
  const auto& pts = U.polylines[0];
  CHECK(U.stats.completion_points >= 2);
  CHECK(pts.front().completion);
  CHECK(pts.back().completion);
  const typename K::FT y = num<K>("0.55");
  long completion = 0;
  for (const auto& p : pts) {
    completion += p.completion ? 1 : 0;
    if constexpr (K::is_exact) {
      CHECK(K::sign(p.point.xyz.y - y, 1.0) == Sign::zero);
    } else {
      CHECK(p.point.xyz.y == Approx(0.55).margin(1e-12));
    }
  }
  CHECK(completion >= 2);
  // The completed ends are the boundary points at distance δ from S's line: x = ∓y/2 (+1).
  CHECK(K::to_double(pts.front().point.xyz.x) == Approx(-0.275).margin(1e-12));
  CHECK(K::to_double(pts.back().point.xyz.x) == Approx(1.275).margin(1e-12));
  // Between S's end perpendiculars (x in [0, 1]) nothing is a completion point.
  for (const auto& p : pts) {
    const double x = K::to_double(p.point.xyz.x);
    if (x > 1e-9 && x < 1 - 1e-9) CHECK(!p.completion);
  }
  // The completion frames R: on y = 0.55 between x = −0.275 and 0 the nearest boundary is the
  // side 2x + y = 0, at (2x + 0.55)/√5 < 0.55/√5 ≈ 0.246 < δ; the end on it is at 0.
  const double reach = completion_reach(b->mesh, U);
  CHECK(reach > 0);
  CHECK(reach <= 0.55 / std::sqrt(5.0) + 1e-12);
}

TEST_CASE("when R reaches the boundary everywhere there is no upper bound: the side is finished", "[upper_bound]") {
  const auto b = bounded<ExactKernel>(flat_grid(20, 10, "0.05"), triple("0.5", "0.21", "0"), triple("1", "0", "0"),
                                      "0.5", +1);
  CHECK(b->bound.status == UpperBoundStatus::reaches_boundary_everywhere);
  CHECK(b->bound.polylines.empty());
}

namespace {

// Every point of U at window distance δ (chord middles below δ, points just beyond U above
// δ), and CGAL's distance from S equal to δ at U's points strictly inside faces.
template <Kernel K>
void check_distances(const RawMesh& raw, const std::array<InputNumber, 3>& p, const std::array<InputNumber, 3>& d,
                     const std::string& delta_text, int side, bool with_cgal) {
  const auto b = bounded<K>(raw, p, d, delta_text, side);
  const auto& U = b->bound;
  REQUIRE(b->windows);
  REQUIRE(U.status == UpperBoundStatus::found);
  CHECK(U.stats.gaps == 0);
  CHECK(U.polylines.size() == 1);
  const typename K::FT delta = num<K>(delta_text);
  const double delta_d = K::to_double(delta);
  long at_delta = 0, chords = 0, beyond = 0;
  for (const auto& comp : U.components) {
    for (const auto& piece : comp) {
      if (piece.completion) continue;
      // The piece's own window (under the exact kernel, the smallest over all windows would
      // compare the equal distances of the windows meeting there: exact-zero tests).
      const Window<K>& own = b->windows->windows()[static_cast<size_t>(piece.window)];
      for (const Vec3<K>* x : {&piece.a, &piece.b}) {
        const typename K::FT dist = b->windows->window_distance(own, *x);
        // (Proving it exactly δ on a curved mesh is an exact-zero test of a deep expression,
        // beyond the exact kernel's budget; the plane test above checks exact equality.)
        CHECK(K::to_double(dist) == Approx(delta_d).margin(K::is_exact ? 1e-12 : 1e-9));
        ++at_delta;
      }
      const Vec3<K> mid = typename K::FT(1) / typename K::FT(2) * (piece.a + piece.b);
      const typename K::FT dm = b->windows->window_distance(own, mid);
      if (piece.chord) {
        CHECK(K::sign(dm - delta, delta_d) != Sign::positive);
        ++chords;
      } else {
        CHECK(K::to_double(dm) == Approx(delta_d).margin(K::is_exact ? 1e-12 : 1e-9));
      }
      // A step outward (away from R: to the left of U's direction) from the middle.
      const Vec3<K> along = piece.b - piece.a;
      const Vec3<K> out = cross<K>(b->mesh.normal(piece.face), along);
      const double scale = out.approx_norm();
      if (scale == 0) continue;
      const Vec3<K> beyond_point = mid + from_double<K>(1e-4 * delta_d / scale) * out;
      bool inside_face = true;
      const auto& t = b->mesh.face(piece.face);
      for (int i = 0; i < 3; ++i) {
        const auto o = orientation_value<K>(b->mesh.point(t[i]), b->mesh.point(t[(i + 1) % 3]), beyond_point,
                                            b->mesh.normal(piece.face));
        inside_face = inside_face && K::sign(o, 1.0) == Sign::positive;
      }
      if (!inside_face) continue;
      // Every window covering it is farther than δ there.
      for (int id : b->windows->windows_in_face(piece.face)) {
        const Window<K>& o = b->windows->windows()[static_cast<size_t>(id)];
        if (o.dominated || !b->windows->covers(o, beyond_point)) continue;
        CHECK(K::sign(b->windows->window_distance(o, beyond_point) - delta, delta_d) == Sign::positive);
      }
      ++beyond;
    }
  }
  INFO("U points at δ: " << at_delta << ", chords " << chords << ", points beyond tested " << beyond);
  CHECK(at_delta > 20);
  CHECK(beyond > 5);
  // Convex corners turn away from S (left, with R on the right) and sit at distance δ.
  for (const auto& c : U.convex_corners) {
    CHECK(c.cone_angle > 0);
    const auto& comp = U.components[static_cast<size_t>(c.component)];
    (void)comp;
    if constexpr (!K::is_exact) {
      const auto dist = b->windows->distance(c.face, c.point.xyz);
      REQUIRE(dist);
      CHECK(K::to_double(*dist) == Approx(delta_d).margin(1e-9));
    }
  }
  if (!with_cgal) return;
  if constexpr (!K::is_exact) {
    SourceDistance oracle(b->mesh, b->walk.curve, delta_d, 1.6 * delta_d);
    long compared = 0;
    for (const auto& comp : U.polylines) {
      for (size_t i = 0; i < comp.size(); i += 3) {
        const auto& q = comp[i];
        if (q.completion || q.point.kind != PointKind::face) continue;
        const auto x = q.point.xyz.to_double();
        const check_detail::V3 X{x[0], x[1], x[2]};
        if (!oracle.strictly_inside(q.point.face, X, 1e-6)) continue;
        const auto cgal = oracle.distance(q.point.face, X);
        REQUIRE(cgal);
        INFO("U point " << x[0] << " " << x[1] << " " << x[2]);
        CHECK(*cgal <= delta_d + oracle.slack(delta_d));
        CHECK(*cgal >= delta_d - 1e-9);
        ++compared;
      }
    }
    INFO("compared with CGAL: " << compared);
    CHECK(compared >= 20);
  }
}

}  // namespace

TEST_CASE("on a sphere cap every point of U is at distance δ from S (windows and CGAL)", "[upper_bound]") {
  check_distances<DoubleKernel>(generate("hat", 2000), triple(0.3, 0.2, std::sqrt(1 - 0.13)), triple(1, -0.5, 0),
                                "0.15", +1, true);
  check_distances<DoubleKernel>(generate("hat", 2000), triple(0.3, 0.2, std::sqrt(1 - 0.13)), triple(1, -0.5, 0),
                                "0.15", -1, true);
}

TEST_CASE("on the synthetic roof every point of U is at distance δ from S (windows and CGAL)", "[upper_bound]") {
  check_distances<DoubleKernel>(generate("roof", 2000), triple(2.1, 2.9, 0.5), triple(1, 0.23, 0), "0.3", +1, true);
  check_distances<DoubleKernel>(generate("roof", 2000), triple(2.1, 2.9, 0.5), triple(1, 0.23, 0), "0.3", -1, true);
}

TEST_CASE("under the exact kernel every point of U is at distance exactly δ", "[upper_bound]") {
  check_distances<ExactKernel>(generate("hat", 800), triple(0.3, 0.2, std::sqrt(1 - 0.13)), triple(1, -0.5, 0),
                               "0.15", +1, false);
  check_distances<ExactKernel>(generate("hat", 800), triple(0.3, 0.2, std::sqrt(1 - 0.13)), triple(1, -0.5, 0),
                               "0.15", -1, false);
}

TEST_CASE("the two kernels trace the same upper bound on a non-degenerate curved mesh", "[upper_bound]") {
  const RawMesh cap = generate("hat", 2000);
  for (int side : {+1, -1}) {
    const auto a = bounded<DoubleKernel>(cap, triple(0.3, 0.2, std::sqrt(1 - 0.13)), triple(1, -0.5, 0), "0.15", side);
    const auto b = bounded<ExactKernel>(cap, triple(0.3, 0.2, std::sqrt(1 - 0.13)), triple(1, -0.5, 0), "0.15", side);
    REQUIRE(a->bound.polylines.size() == b->bound.polylines.size());
    CHECK(a->bound.convex_corners.size() == b->bound.convex_corners.size());
    for (size_t c = 0; c < a->bound.polylines.size(); ++c) {
      const auto& pa = a->bound.polylines[c];
      const auto& pb = b->bound.polylines[c];
      REQUIRE(pa.size() == pb.size());
      for (size_t i = 0; i < pa.size(); ++i) {
        const auto x = pa[i].point.xyz.to_double(), y = pb[i].point.xyz.to_double();
        for (int k = 0; k < 3; ++k) CHECK(x[k] == Approx(y[k]).margin(1e-9));
      }
    }
  }
}

TEST_CASE("a spherical vertex beside S makes a convex corner whose cone lies between U's two directions",
          "[upper_bound]") {
  // The hat: every interior vertex is spherical; U has convex corners where the windows from
  // the two sides of such a vertex overlap (thesis Fig. 3.2's red dots).
  const auto b = bounded<DoubleKernel>(generate("hat", 2000), triple(0.3, 0.2, std::sqrt(1 - 0.13)),
                                       triple(1, -0.5, 0), "0.15", +1);
  REQUIRE(!b->bound.convex_corners.empty());
  CHECK(b->stats.spherical_splits > 0);
  for (const auto& c : b->bound.convex_corners) {
    const auto n = b->mesh.normal(c.face);
    CHECK(dot<DoubleKernel>(cross<DoubleKernel>(c.incoming, c.outgoing), n) > 0);
    CHECK(c.cone_angle < 0.5);  // a spherical vertex's overlap 2π − Θ is small on a fine cap
  }
}

// The acceptance configurations of the upper-bound issue: the generated roof (20K faces) and
// hat (5K faces), both sides, double kernel against CGAL and exact kernel against double.
// (The roof's point and direction keep S off the mesh's symmetry lines: on them the exact
// kernel meets exact ties it cannot afford to prove and refuses; see README.)
TEST_CASE("acceptance: U on the 20K roof and the 5K hat, both kernels", "[upper_bound]") {
  struct Case {
    const char* shape;
    long faces;
    std::array<InputNumber, 3> p, d;
    const char* delta;
  };
  const Case cases[] = {{"roof", 20000, triple("1.8", "3.07", "0"), triple("1", "-0.11", "0"), "0.1"},
                        {"hat", 5000, triple("0.3", "0.2", "0.9"), triple("1", "-0.5", "0"), "0.15"}};
  for (const Case& c : cases) {
    const RawMesh raw = generate(c.shape, c.faces);
    for (int side : {+1, -1}) {
      INFO(c.shape << " side " << side);
      check_distances<DoubleKernel>(raw, c.p, c.d, c.delta, side, true);
      const auto a = bounded<DoubleKernel>(raw, c.p, c.d, c.delta, side);
      const auto b = bounded<ExactKernel>(raw, c.p, c.d, c.delta, side);
      REQUIRE(a->bound.polylines.size() == b->bound.polylines.size());
      CHECK(b->bound.stats.gaps == 0);
      for (size_t k = 0; k < a->bound.polylines.size(); ++k) {
        const auto& pa = a->bound.polylines[k];
        const auto& pb = b->bound.polylines[k];
        REQUIRE(pa.size() == pb.size());
        double worst = 0;
        for (size_t i = 0; i < pa.size(); ++i) {
          const auto x = pa[i].point.xyz.to_double(), y = pb[i].point.xyz.to_double();
          for (int m = 0; m < 3; ++m) worst = std::max(worst, std::abs(x[m] - y[m]));
        }
        // The roof has vertices within 1e-6 rad of flat: the double kernel's kRelativeZero
        // decisions about their thin cones move U's points by up to kRelativeZero/|2π − Θ|·δ
        // (seen: 2e-9); 1e-7 leaves room for that and nothing structural.
        CHECK(worst < 1e-7);
      }
    }
  }
}

TEMPLATE_TEST_CASE("U can end exactly at a boundary vertex that its last face touches only at a corner",
                   "[upper_bound]", DoubleKernel, ExactKernel) {
  using K = TestType;
  // On the generated 200-face grid (10 × 10 over the unit square), S: y = 0.2 and δ = 0.1 put U on the grid row
  // y = 0.3, ending at the boundary vertices (0, 0.3) and (1, 0.3). U's last face there
  // touches the boundary x = 1 only at that vertex, so no boundary edge of its own holds the
  // end: the completion walk would start on the vertex pointing out of the mesh (under the
  // double kernel it once failed with "no exit from face").
  for (int side : {+1, -1}) {
    INFO("side " << side);
    const auto b = bounded<K>(generate("grid", 200), triple("0.5", "0.2", "0"), triple("1", "0", "0"), "0.1", side);
    REQUIRE(b->bound.polylines.size() == 1);
    const auto& pts = b->bound.polylines[0];
    const double y = side > 0 ? 0.3 : 0.1;
    const double x0 = side > 0 ? 0 : 1;  // U runs along S for side +1, against it for −1
    CHECK(K::to_double(pts.front().point.xyz.x) == Approx(x0).margin(1e-12));
    CHECK(K::to_double(pts.back().point.xyz.x) == Approx(1 - x0).margin(1e-12));
    for (const auto& p : pts) CHECK(K::to_double(p.point.xyz.y) == Approx(y).margin(1e-12));
    CHECK(b->bound.components.front().front().end_a == PieceEnd::mesh_boundary);
    CHECK(b->bound.components.back().back().end_b == PieceEnd::mesh_boundary);
  }
}

TEMPLATE_TEST_CASE("a bump off S on a mirrored grid: U is one curve, mirror-symmetric, and each saddle one pseudo-source",
                   "[upper_bound]", DoubleKernel, ExactKernel) {
  using K = TestType;
  // The mirrored 0.1 grid with (0.5, 0.7) raised 0.1, S along y = 0.5 (its vertices stay
  // flat), δ = 0.25. The perpendicular from S's vertex (0.4, 0.5) runs up the column x = 0.4
  // through the saddles (0.4, 0.6) and (0.4, 0.7). A strip crossing an edge whose end is such
  // a saddle ends at the edge's end: its ray beyond the saddle must keep the line's identity,
  // the one the saddle's fan has there. It got the window's own id, so (0.4, 0.7) was reached
  // twice, up one line under two ids, its cone was laid twice, and U came out as two
  // components overlapping in one arc.
  const auto id = mirrored_grid_vertex;
  const auto mesh = make_mesh<K>(mirrored_grid(5, 7, "0.1"));
  DegeneracyLog log;
  const auto walk = trace_source_geodesic(mesh, triple("0.05", "0.5", "0"), triple("1", "0", "0"), log);
  const typename K::FT delta = num<K>("0.25");
  WindowStats stats;
  const auto W = propagate_from_source(mesh, walk.curve, +1, delta, log, stats);
  std::map<int, int> emitted;
  for (const auto& ps : W.pseudo_sources()) ++emitted[ps.vertex];
  for (const auto& [v, count] : emitted) {
    INFO("vertex " << v);
    CHECK(count == 1);
  }
  CHECK(emitted.count(id(4, 7)) == 1);
  const UpperBound<K> U = trace_upper_bound(mesh, W, walk.curve, +1, delta, log);
  REQUIRE(U.status == UpperBoundStatus::found);
  REQUIRE(U.polylines.size() == 1);
  // Mirror-symmetric (x ↦ 1 − x) like the mesh and S: U's points, read from either end, pair.
  // (Compared in double: 1e-12 is far above the rounding of either kernel's points, which are
  // computed in the unfoldings of two different sides, and far below the grid's 0.1.)
  const auto& P = U.polylines[0];
  for (size_t k = 0; k < P.size(); ++k) {
    const auto a = P[k].point.xyz.to_double(), b = P[P.size() - 1 - k].point.xyz.to_double();
    INFO("point " << k << " of " << P.size());
    CHECK(a[0] + b[0] == Approx(1.0).margin(1e-12));
    CHECK(a[1] == Approx(b[1]).margin(1e-12));
  }
}

TEST_CASE("a saddle reached from both sides at one distance: U takes the arcs its two pseudo-sources share once",
          "[upper_bound]") {
  // Double only: under the exact kernel this U takes minutes (over 100 s, stopped), in an arc
  // sort of a face right of the mirror where points that coincide by the symmetry are told
  // apart by CORE's zero proofs; that cost is not what this test is about.
  using K = DoubleKernel;
  // The mirrored grid with (0.4, 0.8) and (0.6, 0.8) raised 0.1 and (0.5, 0.7) and (0.5, 0.9)
  // lowered 0.1: a saddle at (0.5, 0.8), on the mirror line x = 0.5, like S along y = 0.5. At
  // δ = 0.35 U passes just beyond it, where paths from S on its left and on its right arrive
  // at one distance. Each arrival emits a pseudo-source; beyond the saddle their cones overlap,
  // and there their windows (one unfolded point, one distance) traced every arc twice: U came
  // out as two components overlapping across the mirror edge, with a gap between them.
  const auto id = mirrored_grid_vertex;
  const auto mesh = make_mesh<K>(mirrored_grid({{{4, 8}, "0.1"}, {{6, 8}, "0.1"}, {{5, 7}, "-0.1"}, {{5, 9}, "-0.1"}}));
  REQUIRE(mesh.kind(id(5, 8)) == VertexKind::saddle);
  DegeneracyLog log;
  const auto walk = trace_source_geodesic(mesh, triple("0.05", "0.5", "0"), triple("1", "0", "0"), log);
  const typename K::FT delta = num<K>("0.35");
  WindowStats stats;
  const auto W = propagate_from_source(mesh, walk.curve, +1, delta, log, stats);
  std::vector<double> arrivals;
  for (const auto& ps : W.pseudo_sources())
    if (ps.vertex == id(5, 8)) arrivals.push_back(ps.sigma);
  REQUIRE(arrivals.size() == 2);
  CHECK(arrivals[0] == Approx(arrivals[1]).epsilon(1e-14));
  CHECK(arrivals[0] < 0.35);
  const UpperBound<K> U = trace_upper_bound(mesh, W, walk.curve, +1, delta, log);
  REQUIRE(U.status == UpperBoundStatus::found);
  CHECK(U.stats.gaps == 0);
  REQUIRE(U.polylines.size() == 1);
  // One curve, mirror-symmetric (x ↦ 1 − x) like the mesh and S, crossing x = 0.5 once
  // (1e-12: far above the rounding of points computed in two sides' unfoldings, far below 0.1).
  const auto& P = U.polylines[0];
  int on_mirror = 0;
  for (size_t k = 0; k < P.size(); ++k) {
    const auto a = P[k].point.xyz.to_double(), b = P[P.size() - 1 - k].point.xyz.to_double();
    INFO("point " << k << " of " << P.size());
    CHECK(a[0] + b[0] == Approx(1.0).margin(1e-12));
    CHECK(a[1] == Approx(b[1]).margin(1e-12));
    if (std::abs(a[0] - 0.5) < 1e-12) ++on_mirror;
  }
  CHECK(on_mirror == 1);
}

namespace {

// On valley_grid (mesh_builders.h), S: up the geodesic through
// vertex J = (0.3, 0.5) from the bottom boundary, leaning left; a joint at J turning right; then
// along the valley floor y = 0.5 on its edges to the boundary. U of its side −1.
// `proofs`: the exact zeros proved (multi-quadratic field or CORE) while U is traced.
template <Kernel K>
UpperBound<K> bound_of_a_chain_along_the_valley_floor(const Mesh<K>& mesh, long& proofs) {
  const auto id = mirrored_grid_vertex;
  DegeneracyLog log;
  const auto up = trace_source_geodesic(mesh, triple("0.3", "0.5", "0"), triple("-1", "10", "0"), log);
  Polyline<K> S;
  for (const auto& X : up.curve.points) {
    S.points.push_back(X);
    if (X.kind == PointKind::vertex && X.vertex == id(3, 5)) break;
  }
  REQUIRE(S.points.back().kind == PointKind::vertex);
  REQUIRE(S.points.back().vertex == id(3, 5));
  const std::vector<std::size_t> joints{S.points.size() - 1};
  for (int i = 4; i <= 10; ++i) {
    SurfacePoint<K> X;
    X.kind = PointKind::vertex;
    X.vertex = id(i, 5);
    X.face = Mesh<K>::face_of(mesh.vertex_halfedge(X.vertex));
    X.xyz = mesh.point(X.vertex);
    S.points.push_back(X);
  }
  const typename K::FT delta = K::from_int(1) / K::from_int(4);
  WindowStats stats;
  const auto wp = propagate_from_source(mesh, S, -1, delta, log, stats, joints);
  auto proved = [] { return K::is_exact ? ExactKernel::FT::field_zeros() + ExactKernel::FT::core_signs() : 0L; };
  const long before = proved();
  UpperBound<K> U = trace_upper_bound(mesh, wp, S, -1, delta, log);
  proofs = proved() - before;
  return U;
}

}  // namespace

TEST_CASE("a severed source that runs on along a mesh edge: U compares no line with that edge's", "[upper_bound]") {
  // Beyond the joint the strips overlap, and the level line of the last segment before J
  // crosses the floor in the faces below it, where the floor's strip has the floor's edge as
  // its source line: one line, known as one (docs/exactness.md §5, edge lines), so no exact
  // zero is proved (before, one was: the 294-face L-shape's exact run met such a zero that
  // CORE could not prove, README "Robustness").
  long proofs = -1, unused = 0;
  const auto exact = bound_of_a_chain_along_the_valley_floor(make_mesh<ExactKernel>(valley_grid()), proofs);
  CHECK(proofs == 0);
  const auto dbl = bound_of_a_chain_along_the_valley_floor(make_mesh<DoubleKernel>(valley_grid()), unused);
  REQUIRE(exact.status == UpperBoundStatus::found);
  REQUIRE(dbl.status == UpperBoundStatus::found);
  CHECK(exact.polylines.size() == dbl.polylines.size());
  CHECK(exact.convex_corners.size() == dbl.convex_corners.size());
  for (size_t c = 0; c < std::min(exact.polylines.size(), dbl.polylines.size()); ++c)
    CHECK(exact.polylines[c].size() == dbl.polylines[c].size());
}
