// Degeneracy regression cases (thesis appendix A; ALGORITHM.md §8): every folder
// degeneracy_cases/NNNN_slug/ holds a mesh, a case.json with the command's parameters and
// the degenerate events each kernel must record, and a one-line README saying what is
// degenerate. The exact kernel's decisions are the reference; where the double kernel is
// expected to decide differently the case says so ("diverges": true). A case's command is
// `walk` (the source geodesic) or `bound` (the walk, its windows to one side up to the width
// and the upper bound U: the window-on-vertex cases).
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/mesh.h"
#include "upper_bound/upper_bound.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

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

TEST_CASE("every degeneracy case records the expected events under both kernels", "[degeneracy]") {
  const std::filesystem::path root = std::filesystem::path(STRAIGHTSTRIP_SOURCE_DIR) / "degeneracy_cases";
  int cases = 0;
  int bound_cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root)) {
    if (!entry.is_directory()) continue;
    const auto dir = entry.path();
    std::ifstream in(dir / "case.json");
    REQUIRE(in);
    const nlohmann::json c = nlohmann::json::parse(in);
    REQUIRE(std::filesystem::exists(dir / "README"));
    REQUIRE((c.at("command") == "walk" || c.at("command") == "bound"));
    const CaseRun exact = run_case<ExactKernel>(dir, c);
    const CaseRun dbl = run_case<DoubleKernel>(dir, c);
    INFO(dir.filename().string() << ": exact " << show(exact.events) << "| double " << show(dbl.events));
    CHECK(exact.events == expected(c.at("expect").at("exact")));
    CHECK(dbl.events == expected(c.at("expect").at("double")));
    CHECK((exact.events != dbl.events) == c.at("expect").at("diverges").get<bool>());
    if (c.at("command") == "bound") {
      const auto& corners = c.at("expect").at("convex_corners");
      CHECK(exact.convex_corners == corners.at("exact").get<long>());
      CHECK(dbl.convex_corners == corners.at("double").get<long>());
      ++bound_cases;
    }
    ++cases;
  }
  CHECK(cases >= 8);
  CHECK(bound_cases >= 3);
}
