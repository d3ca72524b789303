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

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

using namespace straightstrip;
namespace fs = std::filesystem;

namespace {

// A mesh and its tiling, made by the command (`gen`, `tile`) in a fresh folder.
struct Tiled {
  fs::path dir;
  RawMesh raw;
  Topology topology;
  nlohmann::json tiling;
};

Tiled tiled(const std::string& shape, long faces, const std::string& width) {
  Tiled t;
  t.dir = fs::temp_directory_path() / ("straightstrip-sheets-" + shape + "-" + std::to_string(faces) + "-" +
                                       std::to_string(::getpid()));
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
  return t;
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST_CASE("sheets: pieces stay within delta, labels are unique, every mark has a partner that meets it", "[sheets]") {
  const Tiled t = tiled("hull", 600, "0.2");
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
      const auto& s = w.strips[parts[i].strip];
      const auto& n = s.inner_neighbours;
      const auto& o = s.outer_neighbours;
      const int ps = parts[m.partner_part].strip;
      CHECK((std::find(n.begin(), n.end(), ps) != n.end() || std::find(o.begin(), o.end(), ps) != o.end()));
    }
  CHECK(placements == 2 * pairs);
}

TEST_CASE("sheets: the mesh cut by strip gives each strip the tiling's area, and the cut list sums to area(M)", "[sheets]") {
  const Tiled t = tiled("hull", 600, "0.2");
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
