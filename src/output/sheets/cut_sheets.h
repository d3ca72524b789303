// Cut sheets (thesis Fig. 1.1b drawn for the workshop): the parts of pieces.h laid out on
// sheets and drawn at true scale: the rectangle's edges and the trim line w(s) on the cut
// layer, the alignment marks (alignment_marks.h) and their names on the etch layer, the
// part's label and its neighbours' on the label layer.
//
// Each part is drawn as seen from the side the mesh's orientation calls the front: along x
// the inner curve's direction; a side +1 (A) strip lies left of its inner curve, so its
// inner edge is the rectangle's bottom and w rises from it; a side −1 (B) strip lies right of
// it, so its inner edge is the top and w falls from it.
#pragma once

#include "output/sheets/drawing.h"
#include "output/sheets/pieces.h"

#include <optional>
#include <vector>

namespace straightstrip {

// A part's place on a sheet: the lower-left corner of its rectangle, in mesh units.
struct PlacedPart {
  int part = -1;
  double x = 0, y = 0;
};

struct Sheet {
  std::string name;         // the files' stem: "sheet_01", or "piece_A3.1" for one part per file
  double width = 0, height = 0;  // mesh units
  std::vector<PlacedPart> parts;
};

// Shelves of δ-wide parts, first fit by decreasing length, on sheets of `size` (mesh units),
// parts spaced kSheetGap·δ apart; without a size, one sheet per part, just its rectangle.
// Throws InputError naming the first part that fits no sheet, its size in `unit` (mesh
// lengths times `scale`).
std::vector<Sheet> lay_out_sheets(const std::vector<PiecePart>& parts, double width,
                                  const std::optional<std::array<double, 2>>& size, double scale = 1,
                                  const std::string& unit = "mesh units");

// The sheet drawn in the output unit: mesh lengths times `scale`.
Drawing draw_sheet(const Sheet& sheet, const std::vector<PiecePart>& parts, const WorkshopTiling& tiling,
                   double scale, const std::string& unit);

}  // namespace straightstrip
