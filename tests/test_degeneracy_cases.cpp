// Degeneracy regression cases (thesis appendix A; ALGORITHM.md §8): every folder
// degeneracy_cases/NNNN_slug/ holds a mesh, a case.json with the command's parameters and
// the degenerate events each kernel must record, and a one-line README saying what is
// degenerate. The exact kernel's decisions are the reference; where the double kernel is
// expected to decide differently the case says so ("diverges": true).
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/mesh.h"
#include "walk/walk.h"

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

template <Kernel K>
std::map<std::string, long> run_walk_case(const std::filesystem::path& dir, const nlohmann::json& c) {
  const auto mesh = Mesh<K>::load((dir / c.at("mesh").get<std::string>()).string());
  DegeneracyLog log;
  trace_source_geodesic(mesh, triple(c.at("point")), triple(c.at("direction")), log);
  std::map<std::string, long> counts;
  for (const auto& e : log.events()) ++counts[std::string(to_string(e.kind))];
  return counts;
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
  for (const auto& entry : std::filesystem::directory_iterator(root)) {
    if (!entry.is_directory()) continue;
    const auto dir = entry.path();
    std::ifstream in(dir / "case.json");
    REQUIRE(in);
    const nlohmann::json c = nlohmann::json::parse(in);
    REQUIRE(std::filesystem::exists(dir / "README"));
    REQUIRE(c.at("command") == "walk");
    const auto exact = run_walk_case<ExactKernel>(dir, c);
    const auto dbl = run_walk_case<DoubleKernel>(dir, c);
    INFO(dir.filename().string() << ": exact " << show(exact) << "| double " << show(dbl));
    CHECK(exact == expected(c.at("expect").at("exact")));
    CHECK(dbl == expected(c.at("expect").at("double")));
    CHECK((exact != dbl) == c.at("expect").at("diverges").get<bool>());
    ++cases;
  }
  CHECK(cases >= 5);
}
