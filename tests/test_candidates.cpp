// Candidate neighbours (thesis 3.2–3.3; docs/algorithm.md §4): the reference area between two
// curves against closed forms on flat meshes, and the butterfly search against a brute-force
// sweep of directions (docs/algorithm.md §14.2, brute force: the search must never lose to it).
#include "mesh_builders.h"

#include "candidates/candidates.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/generators.h"
#include "tiling/tiling.h"
#include "upper_bound/upper_bound.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <catch2/catch.hpp>

using namespace straightstrip;
using namespace straightstrip::test;

namespace {

using K = DoubleKernel;

// The area between S (y = 0.41, along +x) and a line N, on side +1 (above S) with N along +x
// or on side −1 (below) with N along −x, as the tiling orients a neighbour (R on its right).
double plane_area(const Mesh<K>& mesh, const std::array<InputNumber, 3>& n_point,
                  const std::array<InputNumber, 3>& n_direction, int side) {
  DegeneracyLog log;
  const auto S = trace_source_geodesic(mesh, triple("0.5", "0.41", "0"), triple("1", "0", "0"), log);
  const auto N = trace_source_geodesic(mesh, n_point, n_direction, log);
  return area_between(mesh, S.curve, N.curve, side);
}

}  // namespace

TEST_CASE("the reference area between two curves equals the closed form on flat meshes", "[candidates]") {
  for (const RawMesh& raw : {flat_grid(20, 20, "0.05"), generate("jittered_grid", 800)}) {
    INFO(raw.file);
    const auto mesh = make_mesh<K>(raw);
    // A parallel line 0.12 above S: a 1 × 0.12 rectangle.
    CHECK(plane_area(mesh, triple("0.5", "0.53", "0"), triple("1", "0", "0"), +1) == Approx(0.12).epsilon(1e-12));
    // A line of slope 0.1 through (0.5, 0.6): a trapezoid of mean height 0.6 − 0.41.
    CHECK(plane_area(mesh, triple("0.5", "0.6", "0"), triple("1", "0.1", "0"), +1) == Approx(0.19).epsilon(1e-12));
    // Below S, N oriented against it: 1 × 0.11.
    CHECK(plane_area(mesh, triple("0.5", "0.3", "0"), triple("-1", "0", "0"), -1) == Approx(0.11).epsilon(1e-12));
  }
}

namespace {

// S's windows and upper bound on one side; nullopt when R already reaches the boundary.
struct SideBound {
  WindowPropagation<K> W;
  UpperBound<K> U;
};
std::optional<SideBound> bound_side(const Mesh<K>& mesh, const Polyline<K>& S, int side, double delta,
                                    DegeneracyLog& log) {
  WindowStats ws;
  SideBound b{propagate_from_source(mesh, S, side, delta, log, ws), {}};
  b.U = trace_upper_bound(mesh, b.W, S, side, delta, log);
  if (b.U.status != UpperBoundStatus::found) return std::nullopt;
  return b;
}

struct SearchCase {
  const char* shape;
  long faces;
  std::map<std::string, double> parameters;
  double delta;
};

}  // namespace

TEST_CASE("the butterfly search never loses to a brute-force sweep of directions", "[candidates]") {
  // The first neighbour on each side of the default source (the bounding-box centre, along x).
  const std::vector<SearchCase> cases = {
      {"hull", 1000, {}, 0.1}, {"fuselage", 1000, {}, 0.1}, {"roof", 1000, {{"undulation", 0.1}}, 0.1},
      {"hat", 1000, {}, 0.1}};
  for (const SearchCase& sc : cases) {
    const auto mesh = make_mesh<K>(generate(sc.shape, sc.faces, 1, sc.parameters));
    DegeneracyLog log;
    std::array<InputNumber, 3> centre;
    for (int k = 0; k < 3; ++k) {
      double lo = 1e300, hi = -1e300;
      for (int v = 0; v < mesh.num_vertices(); ++v) {
        lo = std::min(lo, mesh.point(v).to_double()[static_cast<size_t>(k)]);
        hi = std::max(hi, mesh.point(v).to_double()[static_cast<size_t>(k)]);
      }
      centre[static_cast<size_t>(k)] = decimal((lo + hi) / 2);
    }
    const auto S = trace_source_geodesic(mesh, centre, triple("1", "0", "0"), log);
    for (int side : {+1, -1}) {
      INFO(sc.shape << " side " << side);
      const auto b = bound_side(mesh, S.curve, side, sc.delta, log);
      REQUIRE(b);
      const auto& W = b->W;
      const auto& U = b->U;
      CandidateStats search_stats, sweep_stats;
      const auto chosen = best_candidate(mesh, S.curve, W, sc.delta, U, side, log, search_stats);
      // The sweep: 1,000 directions per apex, each traced straightest and bending, validated
      // and measured face by face, with no bitangents, no curves through vertices and no
      // refinement.
      CandidateOptions sweep;
      sweep.directions_per_corner = 1000;
      sweep.refinement_steps = 0;
      sweep.bitangents = false;
      sweep.vertices_per_corner = 0;
      const auto swept = best_candidate(mesh, S.curve, W, sc.delta, U, side, log, sweep_stats, sweep);
      REQUIRE(chosen);
      CHECK(chosen->area > 0);
      REQUIRE(swept);
      // Both areas come from the same face-by-face sum; 1e-9 of the area is its rounding.
      CHECK(swept->area <= chosen->area * (1 + 1e-9));
      UNSCOPED_INFO(sc.shape << " side " << side << ": search " << chosen->area << " (" << chosen->origin
                             << "), sweep " << swept->area << " (" << swept->origin << ")");
      CHECK(sweep_stats.traced > 1000);
    }
  }
}

TEST_CASE("with severing too, the butterfly search never loses to a brute-force sweep", "[candidates][severing]") {
  // The 1K hat from its default source: no neighbour of the first curve on side +1 spans the
  // hemisphere (its discrete arcs miss S's poles), so the tiling severs there. At that step
  // the search with severing is compared with the same sweep as above, with severing.
  const auto mesh = make_mesh<K>(generate("hat", 1000));
  DegeneracyLog log;
  const auto S = trace_source_geodesic(mesh, triple(0, 0, 0.5), triple(1, 0, 0), log);
  // The first curve on side +1, as the tiling chose it (along S).
  const Tiling<K> T = tile(mesh, S, 0.1, log);
  REQUIRE(T.curves.size() > 2);
  REQUIRE(T.curves[1].side == +1);
  REQUIRE(T.curves[1].curve.joints.empty());
  REQUIRE(!T.curves[2].curve.joints.empty());  // the next one is severed
  const auto b = bound_side(mesh, T.curves[1].curve, +1, 0.1, log);
  REQUIRE(b);
  CandidateStats plain_stats, search_stats, sweep_stats;
  CHECK_FALSE(best_candidate(mesh, T.curves[1].curve, b->W, 0.1, b->U, +1, log, plain_stats));
  CandidateOptions severing;
  severing.sever = true;
  const auto chosen = best_candidate(mesh, T.curves[1].curve, b->W, 0.1, b->U, +1, log, search_stats, severing);
  // The tiling's way: the plain search keeps its butterflies for the severed one, which then
  // propagates none and chooses the same curve.
  ButterflyCache<K> cache;
  CandidateStats cached_plain, cached_search;
  CHECK_FALSE(best_candidate(mesh, T.curves[1].curve, b->W, 0.1, b->U, +1, log, cached_plain, {}, &cache));
  CHECK(cache.filled);
  CHECK(cached_plain.butterfly_windows == plain_stats.butterfly_windows);
  const auto reused =
      best_candidate(mesh, T.curves[1].curve, b->W, 0.1, b->U, +1, log, cached_search, severing, &cache);
  CHECK(cached_search.butterfly_windows == 0);
  CHECK(search_stats.butterfly_windows > 0);
  REQUIRE(reused);
  REQUIRE(chosen);
  CHECK(reused->origin == chosen->origin);
  CHECK(reused->area == chosen->area);
  CHECK(reused->curve.points.size() == chosen->curve.points.size());
  CandidateOptions sweep = severing;
  sweep.directions_per_corner = 1000;
  sweep.refinement_steps = 0;
  sweep.bitangents = false;
  sweep.vertices_per_corner = 0;
  const auto swept = best_candidate(mesh, T.curves[1].curve, b->W, 0.1, b->U, +1, log, sweep_stats, sweep);
  REQUIRE(chosen);
  CHECK((chosen->on_source[0] >= 0 || chosen->on_source[1] >= 0));
  CHECK(sweep_stats.cut_at_source > 100);
  REQUIRE(swept);
  CHECK(swept->area <= chosen->area * (1 + 1e-9));  // the face-by-face sum's rounding
}

TEST_CASE("areas carried within butterfly windows equal the face-by-face reference", "[candidates]") {
  const std::vector<SearchCase> cases = {{"hull", 1000, {}, 0.1},
                                         {"fuselage", 1000, {}, 0.1},
                                         {"roof", 1000, {{"undulation", 0.1}}, 0.1},
                                         {"hat", 1000, {}, 0.1}};
  for (const SearchCase& sc : cases) {
    long carried = 0;
    const auto mesh = make_mesh<K>(generate(sc.shape, sc.faces, 1, sc.parameters));
    DegeneracyLog log;
    // Off the meshes' symmetry lines, so that the butterflies' windows are generic.
    const auto S = trace_source_geodesic(mesh, triple(std::string(sc.shape) == "hat" ? "0.3" : "1.7", "0.23", "0.9"),
                                         triple("1", "0.05", "0"), log);
    for (int side : {+1, -1}) {
      INFO(sc.shape << " side " << side);
      const auto b = bound_side(mesh, S.curve, side, sc.delta, log);
      // On the hull this S runs along the hull's side less than 0.01 below its deck edge (a
      // boundary): on side −1, towards the deck, R reaches the boundary everywhere (the last
      // strip), so there is no U and nothing to search. Every other side has its U.
      // (bound_side finds no U only where its status is reaches_boundary_everywhere.)
      if (std::string(sc.shape) == "hull" && side == -1) {
        CHECK_FALSE(b);
        continue;
      }
      REQUIRE(b);
      CandidateOptions options;
      options.verify_carried_areas = true;
      CandidateStats stats;
      best_candidate(mesh, S.curve, b->W, sc.delta, b->U, side, log, stats, options);
      UNSCOPED_INFO(sc.shape << " side " << side << ": " << stats.areas_carried << " carried, " << stats.areas_summed
                             << " summed, largest relative difference " << stats.carried_area_error);
      carried += stats.areas_carried;
      // Each carried area adds two triangles to a summed one; both in double over a few
      // hundred faces: 1e-9 relative is their rounding, far below any wrong triangle.
      CHECK(stats.carried_area_error < 1e-9);
    }
    INFO(sc.shape);
    CHECK(carried > 20);  // the test compares something on every mesh
  }
}

TEST_CASE("the double and exact kernels choose the same neighbour on a curved mesh", "[candidates]") {
  // The roof (domes 0.1 high, 1K faces), S off its symmetry lines: generic, so the two
  // kernels decide every predicate alike and must pick the same candidate, point by point.
  const RawMesh raw = generate("roof", 1000, 1, {{"undulation", 0.1}});
  struct Choice {
    std::string origin;
    std::vector<std::array<double, 3>> points;
    double area = 0;
  };
  auto choose = [&](auto kernel_tag, int side) {
    using KK = decltype(kernel_tag);
    const auto mesh = make_mesh<KK>(raw);
    DegeneracyLog log;
    const auto S = trace_source_geodesic(mesh, triple("1.7", "2.23", "0"), triple("1", "0.05", "0"), log);
    const auto delta = KK::from_input(exact("0.1"));
    WindowStats ws;
    const auto W = propagate_from_source(mesh, S.curve, side, delta, log, ws);
    const auto U = trace_upper_bound(mesh, W, S.curve, side, delta, log);
    CandidateStats stats;
    const auto c = best_candidate(mesh, S.curve, W, delta, U, side, log, stats);
    Choice out;
    if (!c) return out;
    out.origin = c->origin;
    out.area = c->area;
    for (const auto& p : c->curve.points) out.points.push_back(p.xyz.to_double());
    return out;
  };
  for (int side : {+1, -1}) {
    INFO("side " << side);
    const Choice d = choose(DoubleKernel{}, side), x = choose(ExactKernel{}, side);
    REQUIRE(!d.origin.empty());
    CHECK(x.origin == d.origin);
    REQUIRE(x.points.size() == d.points.size());
    double worst = 0;
    for (size_t i = 0; i < d.points.size(); ++i)
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(d.points[i][k] - x.points[i][k]));
    CHECK(worst < 1e-9);  // the double curve's rounding, carried over a few hundred edges
    CHECK(x.area == Approx(d.area).epsilon(1e-9));
  }
}

namespace {

// Everything a search leaves behind: its choice, every counter and the log's records.
template <class KK>
struct SearchTrail {
  std::string origin;
  double area = -1;
  std::vector<std::array<double, 3>> points;
  std::vector<long> counters;
  std::vector<std::string> events;
};

template <class KK>
SearchTrail<KK> search_trail(const Mesh<KK>& mesh, const Polyline<KK>& S, const WindowPropagation<KK>& W,
                             const typename KK::FT& delta, const UpperBound<KK>& U, int side, CandidateOptions options,
                             bool every_twin) {
  options.trace_every_twin = every_twin;
  DegeneracyLog log;
  CandidateStats stats;
  const auto c = best_candidate(mesh, S, W, delta, U, side, log, stats, options);
  SearchTrail<KK> t;
  if (c) {
    t.origin = c->origin;
    t.area = c->area;
    for (const auto& p : c->curve.points) t.points.push_back(p.xyz.to_double());
  }
  CandidateStats::counters([&](long CandidateStats::*m) { t.counters.push_back(stats.*m); });
  for (const auto& e : log.events()) {
    std::string line(to_string(e.kind));
    for (int v : e.vertices) line += " v" + std::to_string(v);
    for (int f : e.faces) line += " f" + std::to_string(f);
    t.events.push_back(line + ": " + e.decision);
  }
  return t;
}

template <class KK>
void check_same_trail(const SearchTrail<KK>& a, const SearchTrail<KK>& b) {
  CHECK(a.origin == b.origin);
  CHECK(a.area == b.area);  // bit for bit: the same sums in the same order
  CHECK(a.points == b.points);
  CHECK(a.counters == b.counters);
  CHECK(a.events == b.events);
}

}  // namespace

TEST_CASE("counting a direction's bending twin without tracing it changes nothing the search leaves",
          "[candidates]") {
  // The first neighbour on each side of an off-axis source on each bench shape, plain and
  // with severing: the search with every twin traced and the one that skips the twins that
  // meet no bending vertex give the same choice, counters and degeneracy records.
  const std::vector<SearchCase> cases = {{"hull", 1000, {}, 0.1},
                                         {"fuselage", 1000, {}, 0.1},
                                         {"roof", 1000, {{"undulation", 0.1}}, 0.1},
                                         {"hat", 1000, {}, 0.1}};
  long traced = 0;
  for (const SearchCase& sc : cases) {
    const auto mesh = make_mesh<K>(generate(sc.shape, sc.faces, 1, sc.parameters));
    DegeneracyLog log;
    const auto S = trace_source_geodesic(mesh, triple(std::string(sc.shape) == "hat" ? "0.3" : "1.7", "0.23", "0.9"),
                                         triple("1", "0.05", "0"), log);
    for (int side : {+1, -1}) {
      const auto b = bound_side(mesh, S.curve, side, sc.delta, log);
      if (!b) continue;
      for (const bool sever : {false, true}) {
        INFO(sc.shape << " side " << side << (sever ? " severing" : ""));
        CandidateOptions options;
        options.sever = sever;
        const auto all = search_trail(mesh, S.curve, b->W, sc.delta, b->U, side, options, true);
        const auto skipping = search_trail(mesh, S.curve, b->W, sc.delta, b->U, side, options, false);
        check_same_trail(all, skipping);
        traced += all.counters[0];
      }
    }
  }
  CHECK(traced > 1000);  // the searches traced something to compare
}

TEST_CASE("under the exact kernel too, a bending twin counted untraced changes nothing", "[candidates][exact]") {
  // The 288-face hat off its mirror planes (a pole, spherical and saddle vertices), side +1.
  using X = ExactKernel;
  const auto mesh = make_mesh<X>(generate("hat", 288));
  DegeneracyLog log;
  const auto S = trace_source_geodesic(mesh, triple("0.11", "0.05", "0.99"), triple("1", "0.07", "0"), log);
  const auto delta = X::from_input(exact("0.1"));
  WindowStats ws;
  const auto W = propagate_from_source(mesh, S.curve, +1, delta, log, ws);
  const auto U = trace_upper_bound(mesh, W, S.curve, +1, delta, log);
  REQUIRE(U.status == UpperBoundStatus::found);
  const auto all = search_trail(mesh, S.curve, W, delta, U, +1, {}, true);
  const auto skipping = search_trail(mesh, S.curve, W, delta, U, +1, {}, false);
  check_same_trail(all, skipping);
  CHECK(all.counters[0] > 50);
}
