// What the stock nesting (stock_nesting.h) writes: nesting.csv (one row per plank: its
// pieces in cutting order, the length used with kerfs, the offcut; then a summary with the
// planks used, the lower bound, first-fit decreasing's count, whether the count is proved
// optimal, and the waste) and an SVG of the planks, pieces drawn to scale along each.
#pragma once

#include "output/sheets/stock_nesting.h"

#include <string>
#include <vector>

namespace straightstrip {

struct StockPiece {
  std::string label;
  double length = 0;  // in the workshop unit
};

// The offcut of a plank: L − Σ l − (n − 1)·k.
double plank_offcut(const std::vector<StockPiece>& pieces, const std::vector<int>& plank, double stock, double kerf);
// 1 − Σ l / (planks · L).
double nesting_waste(const std::vector<StockPiece>& pieces, const Nesting& nesting, double stock);

// Both written atomically (atomic_file.h).
void write_nesting_csv(const std::string& path, const std::vector<StockPiece>& pieces, const Nesting& nesting,
                       double stock, double kerf, long available, const std::string& unit);
void write_nesting_svg(const std::string& path, const std::vector<StockPiece>& pieces, const Nesting& nesting,
                       double stock, double kerf, const std::string& unit);

}  // namespace straightstrip
