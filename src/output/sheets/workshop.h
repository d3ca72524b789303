// `straightstrip sheets`: from a tiling to the workshop (README, "Workshop"; thesis Fig. 1.1b).
// Writes into one folder, all or nothing (made as a temporary sibling and renamed at the end):
//   sheet_NN.svg/.dxf (with --sheet) or piece_<label>.svg/.dxf   cut sheets (cut_sheets.h)
//   cutlist.csv                      one row per strip (cutlist.h)
//   marks.csv                        every alignment mark's two placements (alignment_marks.h)
//   nesting.csv, nesting.svg         with --stock (stock_nesting.h, nesting_output.h)
//   strips.obj, strips.mtl           the curves by strip (strip_obj.h)
//   cut_mesh.ply                     the mesh cut along the curves, faces by strip (cut_mesh_ply.h)
#pragma once

#include "mesh/raw_mesh.h"
#include "mesh/topology.h"
#include "output/sheets/stock_nesting.h"

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace straightstrip {

// The stock cannot hold the pieces in the planks available (exit 1: not bad input, no
// nesting for these inputs).
class NestingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WorkshopOptions {
  std::string unit = "m";  // mm, m or in
  double scale = 1;        // one mesh unit is `scale` units
  double mark_every = 0;   // in units; 0: kDefaultMarksPerWidth · δ
  std::optional<std::array<double, 2>> sheet;  // W × H in units; none: one piece per file
  std::optional<double> stock;                 // plank length in units
  long stock_count = 0;                        // planks available; 0: as many as needed
  double kerf = 0;                             // in units
};

// "2440x1220" or "2440×1220" (units); throws InputError naming the option.
std::array<double, 2> parse_sheet_size(const std::string& text);
// "6000" or "6000,12": length and count; throws InputError naming the option.
std::pair<double, long> parse_stock(const std::string& text);

struct WorkshopSummary {
  long strips = 0, parts = 0, sheets = 0, mark_pairs = 0;
  double total_material_length = 0, total_area = 0, waste = 0;  // in units
  bool nested = false;
  Nesting nesting;
  double nesting_waste = 0;
  long face_pieces = 0, unlabelled_pieces = 0, runs_not_split = 0;
  std::vector<std::string> files;  // as written in the folder
};

// Throws InputError for bad input (a tiling of another mesh, a sheet smaller than a piece, a
// stock shorter than the longest piece, naming it), NestingError when the planks available
// are too few; `dir` is then as it was.
WorkshopSummary write_workshop(const std::string& dir, const RawMesh& raw, const Topology& topology,
                               const nlohmann::json& tiling, const WorkshopOptions& options);

}  // namespace straightstrip
