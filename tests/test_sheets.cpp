// The workshop outputs (src/output/sheets/, README "Workshop"; thesis Fig. 1.1b): pieces
// within δ, unique labels, marks in partnered pairs that meet on the surface, the mesh cut
// by strip agreeing with the tiling's strip areas, the cut list summing to area(M), severed
// strips cut per segment, stock nesting reaching a known optimum where first-fit decreasing
// does not, and bad input refused with nothing written.
#include "mesh/generators.h"
#include "mesh/raw_mesh.h"
#include "mesh/topology.h"
#include "output/sheets/alignment_marks.h"
#include "output/sheets/cut_sheets.h"
#include "output/sheets/cutlist.h"
#include "output/sheets/pieces.h"
#include "output/sheets/stock_nesting.h"
#include "output/sheets/strip_faces.h"
#include "output/sheets/workshop.h"
#include "output/sheets/workshop_tiling.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

using namespace straightstrip;
namespace fs = std::filesystem;

namespace {

// A mesh and its tiling, made by the command (`gen`, `tile`) in a fresh folder, once per
// process (Catch2 runs a test case again for each of its sections); the folders go at exit.
struct Tiled {
  fs::path dir;
  RawMesh raw;
  Topology topology;
  nlohmann::json tiling;
};

struct TiledCache {
  std::map<std::string, Tiled> made;
  ~TiledCache() {
    std::error_code ignored;
    for (const auto& [key, t] : made) fs::remove_all(t.dir, ignored);
  }
};

const Tiled& tiled(const std::string& shape, long faces, const std::string& width) {
  static TiledCache cache;
  const std::string key = shape + "-" + std::to_string(faces) + "-" + width;
  if (const auto it = cache.made.find(key); it != cache.made.end()) return it->second;
  Tiled t;
  t.dir = fs::temp_directory_path() / ("straightstrip-sheets-" + key + "-" + std::to_string(::getpid()));
  fs::create_directories(t.dir);
  const std::string bin = STRAIGHTSTRIP_BINARY, m = (t.dir / "m.off").string(), j = (t.dir / "t.json").string();
  const std::string cmd = "'" + bin + "' gen " + shape + " --faces " + std::to_string(faces) + " -o '" + m +
                          "' > /dev/null && '" + bin + "' tile '" + m + "' --width " + width + " -o '" + j +
                          "' > /dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  t.raw = read_mesh(m);
  t.topology = build_disk_topology(t.raw);
  std::ifstream in(j);
  t.tiling = nlohmann::json::parse(in);
  return cache.made.emplace(key, std::move(t)).first->second;
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST_CASE("sheets: pieces stay within delta, labels are unique, every mark has a partner that meets it", "[sheets]") {
  const Tiled& t = tiled("hull", 600, "0.2");
  const WorkshopTiling w = read_workshop_tiling(t.raw, t.topology, t.tiling);
  std::vector<PiecePart> parts = cut_pieces(w);
  const long pairs = place_alignment_marks(w, parts, 0.5);
  CHECK(pairs > 0);
  std::set<std::string> labels;
  for (const PiecePart& p : parts) {
    CHECK(labels.insert(p.label).second);
    for (const auto& [x, y] : p.trim) {
      CHECK(y <= w.width * (1 + 1e-9));  // the profile's doubles round (docs/algorithm.md §15)
      CHECK(x >= -1e-12);
      CHECK(x <= p.length() + 1e-12);
    }
  }
  long placements = 0;
  for (size_t i = 0; i < parts.size(); ++i)
    for (const AlignmentMark& m : parts[i].marks) {
      ++placements;
      REQUIRE(m.partner_part >= 0);
      const AlignmentMark& other = parts[m.partner_part].marks.at(m.partner_mark);
      CHECK(other.name == m.name);
      CHECK(other.partner_part == static_cast<int>(i));
      CHECK(m.partner_part != static_cast<int>(i));
      // The two placements are the same place on the surface: one on its piece's inner
      // curve, the other raised off its own inner curve by the distance between them.
      const Xyz a = point_at(w.curves[w.strips[parts[i].strip].inner], parts[i].s0 + m.x);
      const Xyz b = point_at(w.curves[w.strips[parts[m.partner_part].strip].inner], parts[m.partner_part].s0 + other.x);
      const double d = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      CHECK(std::abs(d - std::abs(m.y - other.y)) <= 1e-9);
      CHECK(d <= w.width * (1 + 1e-9));
      // A mark on the trim line sits where the width profile says the strip ends. The two
      // measure differently (straight-line distance to the nearest point, against the
      // windows' geodesic distance and foot, docs/algorithm.md §15), by 1.6 % of δ at worst
      // on this hull; 5 % would be a mark off its trim line.
      const auto& profile = w.strips[parts[i].strip].profile;
      const double s_on_inner = parts[i].s0 + m.x;
      if (!m.on_inner_edge && s_on_inner > profile.front()[0] && s_on_inner < profile.back()[0]) {
        const auto hi = std::lower_bound(profile.begin(), profile.end(), std::array<double, 2>{s_on_inner, -1.0});
        const auto lo = hi - 1;
        const double w_there = (*lo)[1] + ((*hi)[1] - (*lo)[1]) * (s_on_inner - (*lo)[0]) / ((*hi)[0] - (*lo)[0]);
        CHECK(std::abs(w_there - m.y) <= 0.05 * w.width);
      }
      const auto& s = w.strips[parts[i].strip];
      const auto& n = s.inner_neighbours;
      const auto& o = s.outer_neighbours;
      const int ps = parts[m.partner_part].strip;
      CHECK((std::find(n.begin(), n.end(), ps) != n.end() || std::find(o.begin(), o.end(), ps) != o.end()));
    }
  CHECK(placements == 2 * pairs);
}

TEST_CASE("sheets: the mesh cut by strip gives each strip the tiling's area, and the cut list sums to area(M)", "[sheets]") {
  const Tiled& t = tiled("hull", 600, "0.2");
  const WorkshopTiling w = read_workshop_tiling(t.raw, t.topology, t.tiling);
  const StripFaces faces = cut_mesh_along_curves(w);
  CHECK(faces.runs_not_split == 0);
  CHECK(faces.unlabelled_pieces == 0);
  double total = 0;
  for (size_t s = 0; s < w.strips.size(); ++s) {
    INFO(w.strips[s].label);
    CHECK(relative(faces.strip_area[s], w.strips[s].area) <= 1e-6);
    total += faces.strip_area[s];
  }
  CHECK(relative(total, w.mesh_area) <= 1e-9);
  CHECK(relative(cut_list_totals(w, cut_pieces(w)).area, w.mesh_area) <= 1e-6);
}

namespace {

// Pieces that fill `bins` planks of `stock` exactly (each plank cut at random into two to
// four pieces, kerf included), shuffled: the optimum is `bins` planks, the lower bound.
std::vector<double> perfect_packing(std::mt19937& rng, int bins, int stock, int kerf) {
  std::vector<double> lengths;
  for (int b = 0; b < bins; ++b) {
    const int pieces = std::uniform_int_distribution<int>(2, 4)(rng);
    // Cut points on the plank + kerf, as integers: pieces of at least 50 each.
    std::vector<int> cuts{0, stock + kerf};
    while (static_cast<int>(cuts.size()) < pieces + 1) {
      const int c = std::uniform_int_distribution<int>(1, stock + kerf - 1)(rng);
      bool far = true;
      for (int x : cuts) far = far && std::abs(x - c) >= 50 + kerf;
      if (far) cuts.push_back(c);
    }
    std::sort(cuts.begin(), cuts.end());
    for (size_t i = 0; i + 1 < cuts.size(); ++i) lengths.push_back(cuts[i + 1] - cuts[i] - kerf);
  }
  std::shuffle(lengths.begin(), lengths.end(), rng);
  return lengths;
}

bool fits(const std::vector<double>& lengths, const std::vector<int>& plank, double stock, double kerf) {
  double used = -kerf;
  for (int i : plank) used += lengths[i] + kerf;
  return used <= stock;
}

}  // namespace

TEST_CASE("sheets: stock nesting reaches the optimum where first-fit decreasing does not", "[sheets][nesting]") {
  for (const int kerf : {0, 3}) {
    INFO("kerf " << kerf);
    std::mt19937 rng(24);
    const int stock = 1000, bins = 9;
    int ffd_suboptimal = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const std::vector<double> lengths = perfect_packing(rng, bins, stock, kerf);
      const auto ffd = first_fit_decreasing(lengths, stock, kerf);
      const Nesting n = nest_stock(lengths, stock, kerf);
      CHECK(n.length_bound == bins);
      CHECK(n.lower_bound == bins);
      CHECK(n.first_fit_decreasing == static_cast<long>(ffd.size()));
      if (static_cast<int>(ffd.size()) == bins) continue;
      ++ffd_suboptimal;
      CHECK(static_cast<int>(n.planks.size()) == bins);
      CHECK(n.optimal);
      std::vector<int> seen(lengths.size(), 0);
      for (const auto& plank : n.planks) {
        CHECK(fits(lengths, plank, stock, kerf));
        for (int i : plank) ++seen[i];
      }
      CHECK(std::count(seen.begin(), seen.end(), 1) == static_cast<long>(lengths.size()));
    }
    CHECK(ffd_suboptimal >= 5);  // the cases this test is about did occur
  }
}

TEST_CASE("sheets: a plank the pieces cannot fill better than first-fit decreasing is proved optimal", "[sheets][nesting]") {
  // Three pieces longer than half a plank need three planks whatever the rest: the bound by
  // length (2) is not reached, Martello and Toth's is (3).
  const Nesting n = nest_stock({0.6, 0.6, 0.6, 0.05, 0.05}, 1.0, 0.0);
  CHECK(n.length_bound == 2);
  CHECK(n.lower_bound == 3);
  CHECK(n.planks.size() == 3);
  CHECK(n.optimal);
  CHECK(n.nodes == 0);
  // Five pieces of 0.4: two to a plank, so three planks, but both bounds say 2; only the
  // search proves that two cannot do.
  const Nesting m = nest_stock({0.4, 0.4, 0.4, 0.4, 0.4}, 1.0, 0.0);
  CHECK(m.lower_bound == 2);
  CHECK(m.planks.size() == 3);
  CHECK(m.optimal);
  CHECK(m.nodes > 0);
  CHECK_THROWS_AS(nest_stock({1.5}, 1.0, 0.0), std::invalid_argument);
}

TEST_CASE("sheets: a severed tiling gives a labelled part for every segment, and its strips sum to area(M)", "[sheets]") {
  const Tiled& t = tiled("hat", 300, "0.3");  // docs/format.md's excerpt: curve 2 severed on curve 1
  const WorkshopTiling w = read_workshop_tiling(t.raw, t.topology, t.tiling);
  const std::vector<PiecePart> parts = cut_pieces(w);
  size_t segments = 0;
  bool severed = false;
  for (const WorkshopStrip& s : w.strips) {
    const size_t n = w.curves[s.inner].points.size();
    segments += n;
    severed = severed || n > 1;
    double length = 0;
    for (const PiecePart& p : parts)
      if (&w.strips[p.strip] == &s) {
        CHECK(p.label == (n > 1 ? s.label + "." + std::to_string(p.part) : s.label));
        length += p.length();
      }
    CHECK(std::abs(length - s.inner_length) <= 1e-9 * s.inner_length);  // the parts make up the inner curve
  }
  REQUIRE(severed);
  CHECK(parts.size() == segments);
  const StripFaces faces = cut_mesh_along_curves(w);
  CHECK(faces.runs_not_split == 0);
  CHECK(faces.unlabelled_pieces == 0);
  for (size_t s = 0; s < w.strips.size(); ++s) {
    INFO(w.strips[s].label);
    CHECK(relative(faces.strip_area[s], w.strips[s].area) <= 1e-6);
  }
  CHECK(relative(cut_list_totals(w, parts).area, w.mesh_area) <= 1e-6);
}

namespace {

// Runs write_workshop expecting InputError; returns its message. The folder must not exist
// afterwards, nor any temporary beside it.
std::string refused(const fs::path& dir, const RawMesh& raw, const Topology& topology, const nlohmann::json& tiling,
                    const WorkshopOptions& options) {
  std::string message;
  try {
    write_workshop(dir.string(), raw, topology, tiling, options);
  } catch (const InputError& e) {
    message = e.what();
  }
  CHECK(!fs::exists(dir));
  for (const auto& entry : fs::directory_iterator(dir.parent_path()))
    CHECK(entry.path().filename().string().find(".tmp-") == std::string::npos);
  return message;
}

}  // namespace

TEST_CASE("sheets: bad input is refused with a message and no folder", "[sheets]") {
  const Tiled& t = tiled("hull", 600, "0.2");
  const fs::path out = t.dir / "out";
  WorkshopOptions o;

  SECTION("a tiling of another mesh") {
    const RawMesh hat = generate("hat", 600);
    CHECK_THAT(refused(out, hat, build_disk_topology(hat), t.tiling, o), Catch::Contains("mesh"));
    // The same counts, another shape: the area tells.
    const RawMesh wide = generate("hull", 600, 1, {{"beam", 1.2}});
    REQUIRE(wide.points.size() == t.raw.points.size());
    CHECK_THAT(refused(out, wide, build_disk_topology(wide), t.tiling, o), Catch::Contains("another mesh"));
  }
  SECTION("a sheet smaller than a piece") {
    o.sheet = parse_sheet_size("1x1");
    CHECK_THAT(refused(out, t.raw, t.topology, t.tiling, o), Catch::Contains("smaller than piece A"));
  }
  SECTION("a stock shorter than the longest piece, which is named") {
    const WorkshopTiling w = read_workshop_tiling(t.raw, t.topology, t.tiling);
    const std::vector<PiecePart> parts = cut_pieces(w);
    const auto longest = std::max_element(parts.begin(), parts.end(), [](const PiecePart& a, const PiecePart& b) {
      return a.material_length() < b.material_length();
    });
    o.stock = longest->material_length() * 0.99;
    CHECK_THAT(refused(out, t.raw, t.topology, t.tiling, o), Catch::Contains("piece " + longest->label + " "));
  }
  SECTION("too few planks") {
    o.stock = 10;
    o.stock_count = 1;
    CHECK_THROWS_AS(write_workshop(out.string(), t.raw, t.topology, t.tiling, o), NestingError);
    CHECK(!fs::exists(out));
  }
  SECTION("malformed options") {
    CHECK_THROWS_AS(parse_sheet_size("12"), InputError);
    CHECK_THROWS_AS(parse_sheet_size("0x3"), InputError);
    CHECK_THROWS_AS(parse_stock("6,0"), InputError);
    CHECK(parse_stock("6,12") == std::pair<double, long>{6.0, 12});
    CHECK(parse_sheet_size("2440×1220") == std::array<double, 2>{2440, 1220});
  }
  SECTION("good input writes the folder, and a second run replaces it") {
    o.sheet = parse_sheet_size("5x1");
    o.stock = 5;
    const WorkshopSummary first = write_workshop(out.string(), t.raw, t.topology, t.tiling, o);
    for (const std::string& f : first.files) CHECK(fs::file_size(out / f) > 0);
    CHECK(write_workshop(out.string(), t.raw, t.topology, t.tiling, o).files == first.files);
  }
  fs::remove_all(out);
}
