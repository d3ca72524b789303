// The width bound at a severed source's joints (thesis 3.5; docs/algorithm.md §11.11): on the
// 50-face hat at δ 0.3 from its default source, the tiling written before the joint rule had
// curve 6 as the neighbour of the severed chain curve 5, which turns towards it by 79° at its
// joint; the joint lies 0.333 = 1.11 δ from curve 6 (CGAL, `check`), though every point of
// curve 6 is within δ of curve 5. The rule refuses that candidate by its exact distance, and the
// search picks another. The rule covers the spherical vertices of S and those beside it too
// (§11.12): the last test here is its case at a vertex of S.
#include "mesh_builders.h"
#include "source_distance.h"

#include "candidates/candidates.h"
#include "candidates/search.h"
#include "candidates/validity.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/generators.h"
#include "mesh/incidence.h"
#include "tiling/tiling.h"
#include "walk/walk.h"
#include "upper_bound/upper_bound.h"
#include "windows/windows.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

using namespace straightstrip;
using namespace straightstrip::search;
using namespace straightstrip::test;

namespace {

// A point of the tiling file (docs/format.md, points) on the mesh: a vertex, an edge point at
// its parameter, or a face point at its barycentric coordinates (the file's doubles read as
// their 17-digit rationals under the exact kernel).
template <Kernel K>
SurfacePoint<K> file_point(const Mesh<K>& mesh, const nlohmann::json& j) {
  SurfacePoint<K> p;
  if (j.contains("vertex")) {
    p.kind = PointKind::vertex;
    p.vertex = j["vertex"].get<int>();
    p.xyz = mesh.point(p.vertex);
    p.face = Mesh<K>::face_of(mesh.vertex_halfedge(p.vertex));
  } else if (j.contains("edge")) {
    const int a = j["edge"][0].get<int>(), b = j["edge"][1].get<int>();
    for (int h = 0; h < 3 * mesh.num_faces(); ++h)
      if (mesh.source(h) == a && mesh.target(h) == b) p.halfedge = h;
    REQUIRE(p.halfedge >= 0);
    p.kind = PointKind::edge;
    p.t = K::from_double(j["t"].get<double>());
    p.face = Mesh<K>::face_of(p.halfedge);
    p.xyz = mesh.point(a) + p.t * (mesh.point(b) - mesh.point(a));
  } else {
    p.kind = PointKind::face;
    p.face = j["face"].get<int>();
    const auto& t = mesh.face(p.face);
    for (int q = 0; q < 3; ++q) p.bary[static_cast<size_t>(q)] = K::from_double(j["bary"][q].get<double>());
    p.xyz = p.bary[0] * mesh.point(t[0]) + p.bary[1] * mesh.point(t[1]) + p.bary[2] * mesh.point(t[2]);
  }
  return p;
}

// A curve of the file as one polyline: its segments joined, each seam a joint.
template <Kernel K>
Polyline<K> file_curve(const Mesh<K>& mesh, const nlohmann::json& curve, std::vector<size_t>* joints) {
  Polyline<K> p;
  for (const auto& segment : curve["segments"]) {
    size_t k = 0;
    if (!p.points.empty()) {
      if (joints) joints->push_back(p.points.size() - 1);
      k = 1;  // the seam point ends one segment and starts the next
    }
    for (; k < segment.size(); ++k) p.points.push_back(file_point(mesh, segment[k]));
  }
  return p;
}

nlohmann::json read_data(const std::string& name) {
  std::ifstream in(std::string(STRAIGHTSTRIP_TEST_DATA) + "/" + name);
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

// The turn of a polyline at point i, in degrees, from its two segments there (exact in the
// face's plane when i is a face point and its neighbours lie on that face's edges).
template <Kernel K>
double turn_degrees(const Polyline<K>& p, size_t i) {
  const auto a = p.points[i - 1].xyz.to_double(), b = p.points[i].xyz.to_double(), c = p.points[i + 1].xyz.to_double();
  double u[3], v[3], uv = 0, uu = 0, vv = 0;
  for (int k = 0; k < 3; ++k) u[k] = b[k] - a[k], v[k] = c[k] - b[k];
  for (int k = 0; k < 3; ++k) uv += u[k] * v[k], uu += u[k] * u[k], vv += v[k] * v[k];
  return std::acos(uv / std::sqrt(uu * vv)) * 180 / std::acos(-1.0);
}

nlohmann::json before_joint_rule() { return read_data("hat50_w03_before_joint_rule.json"); }

// A severed chain of a file and the search's state on its side: its windows and upper bound
// (docs/algorithm.md §11.11), as the tiling asks first (no severing).
template <Kernel K>
struct ChainSearch {
  std::vector<size_t> joints;
  Polyline<K> S;
  int side;
  typename K::FT delta;
  DegeneracyLog log;
  WindowStats ws;
  WindowPropagation<K> W;
  UpperBound<K> U;
  CandidateOptions options;
  CandidateStats stats;
  SearchContext<K> ctx;
  ChainSearch(const Mesh<K>& mesh, const nlohmann::json& chain, const char* width)
      : S(file_curve(mesh, chain, &joints)), side(chain["side"].get<int>()), delta(K::from_input(exact(width))),
        W(propagate_from_source(mesh, S, side, delta, log, ws, joints)),
        U(trace_upper_bound(mesh, W, S, side, delta, log)),
        ctx{mesh, S, W, delta, U, side, options, log, stats} {}

  // The joint rule's verdict on a curve of the file as the candidate.
  Verdict refusal_of(const Mesh<K>& mesh, const nlohmann::json& curve) {
    Candidate<K> c;
    c.curve = file_curve<K>(mesh, curve, nullptr);
    return misses_joint(ctx, c);
  }
  // The search on the chain (with severing when none is found without, as the tiling does)
  // keeps a neighbour, and the rule accepts it.
  void keeps_a_neighbour_within_the_rule(const Mesh<K>& mesh) {
    auto best = best_candidate(mesh, S, W, delta, U, side, log, stats, options);
    if (!best) {
      options.sever = true;
      best = best_candidate(mesh, S, W, delta, U, side, log, stats, options);
    }
    REQUIRE(best);
    CHECK_FALSE(misses_joint(ctx, *best));
  }
};

// The rule's refusal of the file's `curve` as the candidate from `search`'s source, at S's
// point `at`.
template <Kernel K>
RefusalAt refused_at(ChainSearch<K>& search, const Mesh<K>& mesh, const nlohmann::json& curve, size_t at) {
  const Verdict r = search.refusal_of(mesh, curve);
  REQUIRE(r);
  CHECK(r->why == Refusal::missed_joint);
  CHECK(r->point == static_cast<long>(at));
  return *r;
}

// A file of two curves of the 1K roof with domes 0.3 at δ 0.1 (tests/data), a source and its
// child, with the mesh they lie on.
template <Kernel K>
struct RoofPair {
  RawMesh raw = generate("roof", 1000, 1, {{"undulation", 0.3}});
  Mesh<K> mesh = make_mesh<K>(raw);
  nlohmann::json file;
  explicit RoofPair(const char* name) : file(read_data(name)) {
    REQUIRE(file["mesh"]["faces"].get<int>() == mesh.num_faces());
    REQUIRE(file["curves"][1]["parent"].get<int>() == file["curves"][0]["id"].get<int>());
  }
  const nlohmann::json& source() const { return file["curves"][0]; }
  const nlohmann::json& child() const { return file["curves"][1]; }
};

// CGAL's distance to the file's `curve` (tests/source_distance.h: sampled every δ/40, above
// the true one by at most its slack), δ = 0.1.
SourceDistance distance_to(const RawMesh& raw, const nlohmann::json& curve) {
  const auto dmesh = make_mesh<DoubleKernel>(raw);
  return SourceDistance(dmesh, file_curve(dmesh, curve, nullptr), 0.1, 0.3);
}

}  // namespace

TEMPLATE_TEST_CASE("a candidate passing farther than δ from a joint of its severed source is refused", "[validity][joints]",
                   DoubleKernel, ExactKernel) {
  using K = TestType;
  const auto mesh = make_mesh<K>(generate("hat", 50));
  const nlohmann::json file = before_joint_rule();
  REQUIRE(file["mesh"]["faces"].get<int>() == mesh.num_faces());
  const nlohmann::json& chain_json = file["curves"][5];
  const nlohmann::json& child_json = file["curves"][6];
  REQUIRE(chain_json["segments"].size() == 2);
  REQUIRE(child_json["parent"].get<int>() == 5);
  ChainSearch<K> chain(mesh, chain_json, "0.3");
  REQUIRE(chain.joints.size() == 1);
  const Verdict r = chain.refusal_of(mesh, child_json);
  REQUIRE(r);
  CHECK(r->why == Refusal::missed_joint);
  CHECK(r->point == static_cast<long>(chain.joints.front()));
  // By the candidate's own windows, the joint is (d − δ)/δ = 0.110 beyond δ; CGAL's distance
  // (`check`) says 0.333086 = 1.110285 δ. The two are one geodesic distance measured two ways:
  // `check` samples the joint itself and the neighbour every h_N = 0.003, so its figure is
  // above the true one by at most h_N/2 = 0.0015 = 0.005 δ (docs/algorithm.md §14).
  CHECK(r->excess == Approx(0.110285).margin(0.005));

  // The search on the same chain keeps a neighbour that passes the rule.
  chain.keeps_a_neighbour_within_the_rule(mesh);
}

TEST_CASE("a severed strip's width profile samples its inner curve's joints", "[tiling][joints]") {
  // docs/algorithm.md §15: besides the outer curve's points, every joint (and vertex) of the
  // inner curve more than δ from its ends along it is a sample, w = d(joint, outer curve).
  using K = DoubleKernel;
  const auto mesh = make_mesh<K>(generate("hat", 50));
  DegeneracyLog log;
  const auto S = trace_source_geodesic(mesh, {exact("0"), exact("0"), exact("0.5")},
                                       {exact("1"), exact("0"), exact("0")}, log);
  const Tiling<K> T = tile(mesh, S, 0.3, log);
  long joints_sampled = 0;
  for (const TilingStrip& strip : T.strips) {
    if (strip.outer < 0) continue;
    const SeveredChain<K>& inner = T.curves[static_cast<size_t>(strip.inner)].curve;
    double s = 0;
    for (size_t i = 0; i < inner.points.size(); ++i) {
      if (i > 0) {
        const auto a = inner.points[i - 1].xyz.to_double(), b = inner.points[i].xyz.to_double();
        s += std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      }
      if (!std::binary_search(inner.joints.begin(), inner.joints.end(), i)) continue;
      if (s <= 0.3 || strip.inner_length - s <= 0.3) continue;
      const bool sampled = std::any_of(strip.width_profile.begin(), strip.width_profile.end(),
                                       [&](const auto& p) { return std::abs(p[0] - s) < 1e-9; });
      CHECK(sampled);
      ++joints_sampled;
    }
    // Points of the outer curve on U are δ from the inner one, up to the double windows' rounding.
    for (const auto& p : strip.width_profile) CHECK(p[1] <= 0.3 * (1 + 1e-9));
  }
  CHECK(joints_sampled > 0);
}

// The case, a severed chain turning outward by about 40°: on the 1K roof with domes
// 0.3 at δ 0.1 (default source), the tiling written before the joint rule had curve 25, a
// chain of two segments turning 42.5° towards side +1 at a face point, and its child curve 26,
// every point of which lies within δ of it, passing the joint 1.012 δ away.
TEMPLATE_TEST_CASE("a candidate missing the 42° joint of a severed chain on the roof is refused at that joint, by its distance",
                   "[validity][joints]", DoubleKernel, ExactKernel) {
  using K = TestType;
  const RoofPair<K> roof("roof1k_d03_w01_before_joint_rule.json");
  const Mesh<K>& mesh = roof.mesh;
  const nlohmann::json& child_json = roof.child();
  ChainSearch<K> chain(mesh, roof.source(), "0.1");
  REQUIRE(chain.joints.size() == 1);
  const size_t joint = chain.joints.front();
  const Polyline<K>& S = chain.S;
  REQUIRE(S.points[joint].kind == PointKind::face);
  CHECK(turn_degrees(S, joint) == Approx(42.48).margin(0.01));

  const RefusalAt r = refused_at(chain, mesh, child_json, joint);

  // The independent distance: CGAL's shortest paths from the joint to the old candidate.
  SourceDistance to_old = distance_to(roof.raw, child_json);
  const auto P = S.points[joint].xyz.to_double();
  const check_detail::V3 x{P[0], P[1], P[2]};
  const int f = S.points[joint].face;
  REQUIRE(to_old.strictly_inside(f, x, 1e-6));
  const auto d = to_old.distance(f, x);
  REQUIRE(d);
  CHECK(*d > 0.1 * 1.01);
  // The rule's excess, by the candidate's own windows, is the same distance: within the
  // sampling's slack and the double windows' rounding (1e-9 relative).
  CHECK(r.excess * 0.1 <= *d - 0.1 + 1e-9);
  CHECK(r.excess * 0.1 >= *d - 0.1 - to_old.slack(*d) - 1e-9);

  // The search on the same chain keeps a neighbour that passes the rule.
  chain.keeps_a_neighbour_within_the_rule(mesh);
}

// The same corner, smaller, at a spherical vertex of S (docs/algorithm.md §11.12): on the 1K
// roof with domes 0.3 at δ 0.1 (default source), the tiling written before the rule covered
// S's spherical vertices had curve 45 through vertex 472 (angle deficit 0.32), and its
// neighbour curve 46 passing that vertex 1.0046 δ away (CGAL), though every point of curve 46
// is within δ of curve 45.
TEMPLATE_TEST_CASE("a candidate passing a spherical vertex of its source farther than δ is refused there, by its distance",
                   "[validity][joints]", DoubleKernel, ExactKernel) {
  using K = TestType;
  const RoofPair<K> roof("roof1k_d03_w01_before_vertex_rule.json");
  const Mesh<K>& mesh = roof.mesh;
  const nlohmann::json& child_json = roof.child();
  REQUIRE(roof.source()["segments"].size() == 1);
  ChainSearch<K> source(mesh, roof.source(), "0.1");
  REQUIRE(source.joints.empty());
  const Polyline<K>& S = source.S;
  size_t at = 0;
  for (size_t i = 1; i + 1 < S.points.size(); ++i)
    if (S.points[i].kind == PointKind::vertex && S.points[i].vertex == 472) at = i;
  REQUIRE(at > 0);
  REQUIRE(mesh.kind(472) == VertexKind::spherical);

  const RefusalAt r = refused_at(source, mesh, child_json, at);

  // The independent distance: CGAL's shortest paths to the old candidate from a point of S's
  // segment after the vertex, 1e-5 from it (CGAL's trees are rooted strictly inside a face);
  // d(·, N) changes by at most that much between the two.
  SourceDistance to_old = distance_to(roof.raw, child_json);
  const auto V = S.points[at].xyz.to_double(), B = S.points[at + 1].xyz.to_double();
  const double length = std::hypot(B[0] - V[0], B[1] - V[1], B[2] - V[2]), step = 1e-5;
  const check_detail::V3 x{V[0] + step / length * (B[0] - V[0]), V[1] + step / length * (B[1] - V[1]),
                           V[2] + step / length * (B[2] - V[2])};
  const std::vector<int> faces = common_faces(mesh, S.points[at], S.points[at + 1]);
  REQUIRE(!faces.empty());
  REQUIRE(to_old.strictly_inside(faces.front(), x, 1e-6));
  const auto d = to_old.distance(faces.front(), x);
  REQUIRE(d);
  CHECK(*d > 0.1 * 1.003);
  // The rule's excess, by the candidate's own windows at the vertex itself, is the same
  // distance within the step, the sampling's slack and the double windows' rounding.
  CHECK(r.excess * 0.1 <= *d - 0.1 + step + 1e-9);
  CHECK(r.excess * 0.1 >= *d - 0.1 - to_old.slack(*d) - step - 1e-9);

  // The search from curve 45 keeps a neighbour that passes the rule (under the double kernel:
  // the exact search from this source, the rule asked of every new best, takes minutes).
  if constexpr (!K::is_exact) source.keeps_a_neighbour_within_the_rule(mesh);
}

TEST_CASE("the exact kernel's width profile beside a joint agrees with the double kernel's", "[tiling][joints][exact]") {
  // Under the exact kernel a strip beside a joint of a severed chain takes its line through
  // the segment's other end (docs/exactness.md §5), so its window's source point is that end,
  // not the segment's start. The profile's arclengths must not move with it: on the 100-face
  // hat at δ 0.3 the first strips are the same curves under both kernels, and strip 2 lies
  // beside a joint (before the fix its exact arclengths were off by up to 0.073).
  const RawMesh raw = generate("hat", 100);
  const std::array<InputNumber, 3> p{exact("0.11"), exact("0.05"), exact("0.99")};
  const std::array<InputNumber, 3> d{exact("1"), exact("0.07"), exact("0")};
  const auto mesh_d = make_mesh<DoubleKernel>(raw);
  const auto mesh_e = make_mesh<ExactKernel>(raw);
  DegeneracyLog log_d, log_e;
  const Tiling<DoubleKernel> Td = tile(mesh_d, trace_source_geodesic(mesh_d, p, d, log_d),
                                       DoubleKernel::from_input(exact("0.3")), log_d);
  const Tiling<ExactKernel> Te = tile(mesh_e, trace_source_geodesic(mesh_e, p, d, log_e),
                                      ExactKernel::from_input(exact("0.3")), log_e);
  auto same_curve = [](const auto& a, const auto& b) {
    if (a.points.size() != b.points.size()) return false;
    for (size_t i = 0; i < a.points.size(); ++i) {
      const auto x = a.points[i].xyz.to_double(), y = b.points[i].xyz.to_double();
      if (std::hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]) > 1e-12) return false;
    }
    return true;
  };
  long compared = 0, beside_joint = 0;
  for (size_t k = 0; k < std::min(Td.strips.size(), Te.strips.size()); ++k) {
    const TilingStrip &a = Td.strips[k], &b = Te.strips[k];
    if (a.outer < 0 || a.inner != b.inner || a.outer != b.outer) break;
    const auto& inner_d = Td.curves[static_cast<size_t>(a.inner)].curve;
    const auto& inner_e = Te.curves[static_cast<size_t>(b.inner)].curve;
    if (!same_curve(inner_d, inner_e) ||
        !same_curve(Td.curves[static_cast<size_t>(a.outer)].curve, Te.curves[static_cast<size_t>(b.outer)].curve))
      break;
    REQUIRE(a.width_profile.size() == b.width_profile.size());
    for (size_t i = 0; i < a.width_profile.size(); ++i) {
      // The same sample from windows of the two kernels: equal up to the double windows' rounding.
      CHECK(b.width_profile[i][0] == Approx(a.width_profile[i][0]).margin(1e-9));
      CHECK(b.width_profile[i][1] == Approx(a.width_profile[i][1]).margin(1e-9));
    }
    ++compared;
    beside_joint += inner_e.joints.empty() ? 0 : 1;
  }
  CHECK(compared >= 3);
  CHECK(beside_joint >= 1);  // the case the test is for: a strip whose inner curve has a joint
}
