// The cut list (cutlist.csv): one row per strip (thesis 3.2-3.5 strips, named by
// strip_labels.h) with its lengths, width, area and usage (docs/algorithm.md §6, §15), the
// ends of its inner curve on the boundary and its neighbours; then a summary. Lengths in the
// workshop unit (mesh lengths times the scale), areas in its square; the unit is in the
// column names.
#pragma once

#include "output/sheets/pieces.h"

#include <string>
#include <vector>

namespace straightstrip {

struct CutListTotals {
  double material_length = 0;  // Σ parts' material lengths
  double area = 0;             // Σ strip areas
  double waste = 0;            // 1 − area / (δ · material length)
};
CutListTotals cut_list_totals(const WorkshopTiling& tiling, const std::vector<PiecePart>& parts);

// Written atomically (atomic_file.h).
void write_cut_list_csv(const std::string& path, const WorkshopTiling& tiling, const std::vector<PiecePart>& parts,
                        double scale, const std::string& unit);

// A CSV field: quoted when it holds a comma, quote or newline.
std::string csv_field(const std::string& text);
// A number in a CSV: 12 significant digits.
std::string csv_number(double v);

}  // namespace straightstrip
