// Degeneracy regression cases (thesis appendix A; docs/algorithm.md §8): every folder
// degeneracy_cases/NNNN_slug/ holds a mesh, a case.json with the command's parameters and
// the degenerate events each kernel must record, and a one-line README saying what is
// degenerate. The exact kernel's decisions are the reference; where the double kernel is
// expected to decide differently the case says so ("diverges": true). A case's command is
// `walk` (the source geodesic), `bound` (the walk, its windows to one side up to the width
// and the upper bound U: the window-on-vertex cases) or `tile` (the whole tiling, which must
// pass `check` and have the strips and material usage the case states). Each case is its own
// ctest test (tests/CMakeLists.txt globs the folders), naming the case in
// STRAIGHTSTRIP_DEGENERACY_CASE, so that a failure says which case failed.
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "check/check.h"
#include "mesh/mesh.h"
#include "mesh/raw_mesh.h"
#include "mesh/topology.h"
#include "output/tiling_document.h"
#include "tiling/tiling.h"
#include "upper_bound/upper_bound.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

using namespace straightstrip;

namespace {

std::array<InputNumber, 3> triple(const nlohmann::json& j) {
  return {*parse_decimal(j.at(0).get<std::string>()), *parse_decimal(j.at(1).get<std::string>()),
          *parse_decimal(j.at(2).get<std::string>())};
}

struct CaseRun {
  std::map<std::string, long> events;  // degenerate events by kind
  long convex_corners = -1;            // U's convex corners (bound cases only)
  long strips = -1;                    // tile cases only
  double material_usage = 0;
  std::string check_failures;          // the checker's failure lines (tile cases only)
};

template <Kernel K>
CaseRun run_case(const std::filesystem::path& dir, const nlohmann::json& c) {
  const auto mesh = Mesh<K>::load((dir / c.at("mesh").get<std::string>()).string());
  DegeneracyLog log;
  const SourceGeodesic<K> walk = trace_source_geodesic(mesh, triple(c.at("point")), triple(c.at("direction")), log);
  CaseRun run;
  if (c.at("command") == "bound") {
    const int side = c.at("side").get<int>();
    const typename K::FT delta = K::from_input(*parse_decimal(c.at("width").get<std::string>()));
    WindowStats stats;
    const WindowPropagation<K> windows = propagate_from_source(mesh, walk.curve, side, delta, log, stats);
    const UpperBound<K> bound = trace_upper_bound(mesh, windows, walk.curve, side, delta, log);
    run.convex_corners = static_cast<long>(bound.convex_corners.size());
  } else if (c.at("command") == "tile") {
    const typename K::FT delta = K::from_input(*parse_decimal(c.at("width").get<std::string>()));
    const Tiling<K> T = tile(mesh, walk, delta, log);
    run.strips = static_cast<long>(T.strips.size());
    run.material_usage = T.material_usage;
    // The document `tile` writes, but for its stats, which `check` does not read.
    const RunInput input{c.at("mesh").get<std::string>(), triple(c.at("point")), triple(c.at("direction"))};
    const nlohmann::json doc =
        tiling_document(mesh, input, *parse_decimal(c.at("width").get<std::string>()), true, walk, T);
    const RawMesh raw = read_mesh((dir / c.at("mesh").get<std::string>()).string());
    const CheckReport report = check_tiling(raw, build_disk_topology(raw), doc);
    for (const CheckReport::Check* check : report.checks())
      for (const auto& f : check->failures) run.check_failures += check->name + ": " + f + "\n";
    if (!report.passed() && run.check_failures.empty()) run.check_failures = "a check failed";
  }
  for (const auto& e : log.events()) ++run.events[std::string(to_string(e.kind))];
  return run;
}

std::map<std::string, long> expected(const nlohmann::json& j) {
  std::map<std::string, long> m;
  for (const auto& [k, v] : j.items()) m[k] = v.get<long>();
  return m;
}

std::string show(const std::map<std::string, long>& m) {
  std::string s;
  for (const auto& [k, v] : m) s += k + "=" + std::to_string(v) + " ";
  return s;
}

}  // namespace

namespace {

const std::filesystem::path& cases_root() {
  static const std::filesystem::path root = std::filesystem::path(STRAIGHTSTRIP_SOURCE_DIR) / "degeneracy_cases";
  return root;
}

nlohmann::json read_case(const std::filesystem::path& dir) {
  std::ifstream in(dir / "case.json");
  REQUIRE(in);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("every degeneracy case folder holds a README and a case of a known command", "[degeneracy]") {
  int cases = 0;
  int bound_cases = 0;
  int tile_cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(cases_root())) {
    if (!entry.is_directory()) continue;
    const auto dir = entry.path();
    INFO(dir.filename().string());
    const nlohmann::json c = read_case(dir);
    REQUIRE(std::filesystem::exists(dir / "README"));
    REQUIRE((c.at("command") == "walk" || c.at("command") == "bound" || c.at("command") == "tile"));
    bound_cases += c.at("command") == "bound";
    tile_cases += c.at("command") == "tile";
    ++cases;
  }
  CHECK(cases >= 8);
  CHECK(bound_cases >= 3);
  CHECK(tile_cases >= 1);
}

// Hidden from the full run: ctest runs it once per case folder, naming it in
// STRAIGHTSTRIP_DEGENERACY_CASE (e.g. 0003_user_point_on_vertex).
TEST_CASE("a degeneracy case records the expected events under both kernels", "[.][degeneracy_case]") {
  const char* name = std::getenv("STRAIGHTSTRIP_DEGENERACY_CASE");
  REQUIRE(name != nullptr);
  const auto dir = cases_root() / name;
  REQUIRE(std::filesystem::is_directory(dir));
  const nlohmann::json c = read_case(dir);
  const CaseRun exact = run_case<ExactKernel>(dir, c);
  const CaseRun dbl = run_case<DoubleKernel>(dir, c);
  INFO(name << ": exact " << show(exact.events) << "| double " << show(dbl.events));
  CHECK(exact.events == expected(c.at("expect").at("exact")));
  CHECK(dbl.events == expected(c.at("expect").at("double")));
  CHECK((exact.events != dbl.events) == c.at("expect").at("diverges").get<bool>());
  if (c.at("command") == "bound") {
    const auto& corners = c.at("expect").at("convex_corners");
    CHECK(exact.convex_corners == corners.at("exact").get<long>());
    CHECK(dbl.convex_corners == corners.at("double").get<long>());
  }
  if (c.at("command") == "tile") {
    // `usage` is the closed form as a fraction "p/q"; both kernels' areas and lengths are
    // sums in double (candidates.h), so they meet it to rounding over some hundred faces.
    const std::string usage = c.at("expect").at("usage").get<std::string>();
    const auto slash = usage.find('/');
    const double closed_form = slash == std::string::npos
                                   ? std::stod(usage)
                                   : std::stod(usage.substr(0, slash)) / std::stod(usage.substr(slash + 1));
    for (const CaseRun* r : {&exact, &dbl}) {
      CHECK(r->strips == c.at("expect").at("strips").get<long>());
      CHECK(r->material_usage == Approx(closed_form).epsilon(1e-12));
      CHECK(r->check_failures.empty());
    }
  }
}
