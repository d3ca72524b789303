// The writers of src/output (docs/format.md): the atomic file writer, the tiling document the
// command and the tests build alike, the OBJ polylines and the SVG pictures, and the
// checkpoint's stats line (tiling/checkpoint.h), all on hand-made data.
#include "kernel/double_kernel.h"
#include "mesh_builders.h"
#include "output/atomic_file.h"
#include "candidates/degeneracy_kinds.h"
#include "output/tiling_document.h"
#include "output/tiling_json.h"
#include "output/width_profile_svg.h"
#include "tiling/checkpoint.h"
#include "tiling/tiling.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace straightstrip;
using namespace straightstrip::test;

namespace {

// A fresh, empty folder for one test.
std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("straightstrip-test-output-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string contents(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::set<std::string> keys(const nlohmann::json& j) {
  std::set<std::string> out;
  for (const auto& [k, v] : j.items()) out.insert(k);
  return out;
}

std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename().string());
  return out;
}

}  // namespace

TEST_CASE("the atomic writer replaces a file whole and leaves no temporary", "[output]") {
  const auto dir = scratch("replace");
  const auto path = (dir / "a.txt").string();
  write_file_atomically(path, std::string("first\n"));
  write_file_atomically(path, std::string("second, longer\n"));
  CHECK(contents(path) == "second, longer\n");
  CHECK(files_in(dir) == std::vector<std::string>{"a.txt"});
}

TEST_CASE("a write into a missing folder throws naming the path and leaves no file", "[output]") {
  const auto dir = scratch("missing");
  const auto path = (dir / "no such folder" / "a.json").string();
  try {
    write_file_atomically(path, std::string("{}\n"));
    FAIL("no exception");
  } catch (const FileWriteError& e) {
    CHECK(std::string(e.what()).find(path) != std::string::npos);
    CHECK(e.path == path);
  }
  CHECK(files_in(dir).empty());
  // The writers built on it fail alike.
  CHECK_THROWS_AS(write_json_file(path, nlohmann::json::object()), FileWriteError);
  CHECK_THROWS_AS(write_polylines_obj(path, {{{0, 0, 0}, {1, 0, 0}}}, {"a"}), FileWriteError);
  CHECK_THROWS_AS(write_width_profiles_svg(path, {}, 0.1, "title"), std::runtime_error);
  CHECK(files_in(dir).empty());
}

TEST_CASE("a rename that fails (the target is a folder) removes the temporary and keeps the target", "[output]") {
  const auto dir = scratch("onto-folder");
  const auto target = dir / "taken";
  std::filesystem::create_directories(target / "inside");
  CHECK_THROWS_AS(write_file_atomically(target.string(), std::string("text")), FileWriteError);
  CHECK(files_in(dir) == std::vector<std::string>{"taken"});
  CHECK(std::filesystem::is_directory(target / "inside"));
}

TEST_CASE("a writer that throws midway leaves the old file as it was and no temporary", "[output]") {
  const auto dir = scratch("throwing-writer");
  const auto path = (dir / "a.txt").string();
  write_file_atomically(path, std::string("old\n"));
  CHECK_THROWS_WITH(write_file_atomically(path,
                                          [](std::ostream& out) {
                                            out << "half of the new";
                                            throw std::runtime_error("stopped");
                                          }),
                    "stopped");
  CHECK(contents(path) == "old\n");
  CHECK(files_in(dir) == std::vector<std::string>{"a.txt"});
}

TEST_CASE("a JSON file is the document pretty-printed with one space and a final newline", "[output]") {
  const auto dir = scratch("json");
  const auto path = (dir / "d.json").string();
  const nlohmann::json doc = {{"b", 1}, {"a", {1.5, nullptr}}};
  write_json_file(path, doc);
  CHECK(contents(path) == "{\n \"a\": [\n  1.5,\n  null\n ],\n \"b\": 1\n}\n");
}

TEST_CASE("OBJ polylines read back to the same points, one object each, lines only where two points", "[output]") {
  const auto dir = scratch("obj");
  const auto path = (dir / "c.obj").string();
  const std::vector<std::vector<std::array<double, 3>>> lines{
      {{0, 0, 0}, {1, 0.1, 1e-17}, {2, -3.5, 1.0 / 3}}, {{5, 5, 5}}, {{-1, 2, 0.25}, {7, 8, 9}}};
  write_polylines_obj(path, lines, {"first", "lonely"});  // the third is named by its index
  std::istringstream in(contents(path));
  std::vector<std::string> names;
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::vector<long>> polylines;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string tag;
    words >> tag;
    if (tag == "o") {
      names.emplace_back();
      words >> names.back();
    } else if (tag == "v") {
      std::array<double, 3> p{};
      std::string x;
      for (double& c : p) {
        words >> x;
        c = std::strtod(x.c_str(), nullptr);
      }
      vertices.push_back(p);
    } else if (tag == "l") {
      polylines.emplace_back();
      for (long i; words >> i;) polylines.back().push_back(i);
    }
  }
  CHECK(names == std::vector<std::string>{"first", "lonely", "curve2"});
  REQUIRE(vertices.size() == 6);
  CHECK(vertices[1] == lines[0][1]);  // to the bit: %.17g reads back exactly
  CHECK(vertices[2] == lines[0][2]);
  CHECK(vertices[3] == lines[1][0]);
  CHECK(vertices[5] == lines[2][1]);
  CHECK(polylines == std::vector<std::vector<long>>{{1, 2, 3}, {5, 6}});
}

TEST_CASE("the tiling document holds what check measures, and its stats every TilingStats field", "[output]") {
  using K = DoubleKernel;
  const Mesh<K> mesh = make_mesh<K>(flat_grid(2, 2, "0.5"));  // the unit square
  SourceGeodesic<K> walk;
  SurfacePoint<K> user;
  user.kind = PointKind::vertex;
  user.vertex = 4;  // the middle of the 3 x 3 grid of vertices
  user.face = 0;
  user.xyz = mesh.point(4);
  walk.curve.points = {user};
  walk.snap_distance = 0.125;
  Tiling<K> tiling;
  tiling.material_usage = 0.75;
  tiling.strips.push_back(TilingStrip{});
  int n = 0;
  TilingStats::fields([&](const char*, auto member) { tiling.stats.*member = ++n; });
  const RunInput input{"square.off", triple("0.5", "0.5", "0"), triple("1", "0", "0")};

  nlohmann::json doc = tiling_document(mesh, input, exact("0.25"), true, walk, tiling);
  CHECK(keys(doc) == std::set<std::string>{"format", "mesh", "parameters", "curves", "strips", "material_usage"});
  CHECK(doc.at("format") == kTilingFormat);
  CHECK(keys(doc.at("parameters")) == std::set<std::string>{"width", "point", "direction", "kernel", "severing",
                                                             "snapped_point", "snap_distance"});
  CHECK(doc.at("parameters").at("width") == 0.25);
  CHECK(doc.at("parameters").at("snapped_point").at("vertex") == 4);
  CHECK(doc.at("mesh").at("area") == 1.0);
  CHECK(doc.at("strips").size() == 1);
  CHECK(doc.at("material_usage") == 0.75);

  DegeneracyLog log;
  log.record({DegeneracyKind::equal_area_tie, {1}, {}, "a tie"});
  // Under the double kernel this process counted no signs, so the exact counters are the
  // sides' (10, 11, 12) less what it says it counted inside them.
  add_tiling_stats<K>(doc, tiling, log, 3.5, {1, 2, 3});
  const nlohmann::json& stats = doc.at("stats");
  std::set<std::string> expected{"seconds", "strips", "degenerate_events", "degenerate_events_by_kind"};
  TilingStats::fields([&](const std::string& name, auto) {
    expected.insert(name == "seconds" ? "seconds_tiling_sides" : name);
  });
  CHECK(keys(stats) == expected);
  CHECK(stats.at("windows") == 1);
  CHECK(stats.at("severed_curves") == 9);
  CHECK(stats.at("exact_refined_signs") == 10 - 1);
  CHECK(stats.at("exact_core_signs") == 12 - 3);
  CHECK(stats.at("seconds_tiling_sides") == 13.0);
  CHECK(stats.at("seconds") == 3.5);
  CHECK(stats.at("strips") == 1);
  CHECK(stats.at("degenerate_events") == 1);
  CHECK(doc.at("degeneracies").size() == 1);
  CHECK(doc.at("degeneracies")[0].at("decision") == "a tie");
}

TEST_CASE("two sides' stats add field by field", "[output][checkpoint]") {
  TilingStats a, b;
  a.windows = 3;
  b.windows = 4;
  a.severed_curves = 1;
  b.exact_core_signs = 7;
  a.seconds = 0.5;
  b.seconds = 0.25;
  a += b;
  CHECK(a.windows == 7);
  CHECK(a.severed_curves == 1);
  CHECK(a.exact_core_signs == 7);
  CHECK(a.seconds == 0.75);
  CHECK(a.convex_corners == 0);
}

TEST_CASE("a checkpoint's stats line keeps its order and reads back into the same fields", "[output][checkpoint]") {
  using K = DoubleKernel;
  const auto dir = scratch("checkpoint");
  const auto path = (dir / "side.ckpt").string();
  TilingSide<K> side;
  side.side = -1;
  side.finished = true;  // no curves: the one strip reaches the boundary
  side.strips.push_back(TilingStrip{0, -1, -1, 0.5, 1, 0.5, 0, {}});
  TilingStats& t = side.stats;
  t.windows = 1, t.pseudo_sources = 2, t.convex_corners = 3, t.candidates_traced = 4, t.candidates_valid = 5;
  t.areas_summed = 6, t.areas_carried = 7, t.butterfly_windows = 8, t.severed_curves = 9;
  t.exact_refined_signs = 10, t.exact_field_zeros = 11, t.exact_core_signs = 12, t.seconds = 1.5;
  write_checkpoint(path, "fp", side);
  std::istringstream in(contents(path));
  std::string line;
  for (int i = 0; i < 6; ++i) std::getline(in, line);
  CHECK(line == "stats 1 2 3 4 5 6 7 8 9 10 11 12 0x1.8p+0");
  const auto back = read_checkpoint<K>(path, "fp");
  REQUIRE(back);
  TilingStats::fields([&](const char* name, auto member) {
    INFO(name);
    CHECK(back->stats.*member == side.stats.*member);
  });
  CHECK(files_in(dir) == std::vector<std::string>{"side.ckpt"});
}
