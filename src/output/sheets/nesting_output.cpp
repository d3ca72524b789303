// nesting.csv and the planks' SVG (nesting_output.h).
#include "output/sheets/nesting_output.h"

#include "output/atomic_file.h"
#include "output/sheets/cutlist.h"
#include "output/sheets/sheet_svg.h"
#include "output/sheets/strip_labels.h"

#include <cstdio>
#include <ostream>

namespace straightstrip {
namespace {

std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", 100 * fraction);
  return buf;
}

}  // namespace

double plank_offcut(const std::vector<StockPiece>& pieces, const std::vector<int>& plank, double stock, double kerf) {
  double used = plank.empty() ? 0 : -kerf;
  for (int i : plank) used += pieces[i].length + kerf;
  return stock - used;
}

double nesting_waste(const std::vector<StockPiece>& pieces, const Nesting& nesting, double stock) {
  double total = 0;
  for (const StockPiece& p : pieces) total += p.length;
  return nesting.planks.empty() ? 0 : 1 - total / (static_cast<double>(nesting.planks.size()) * stock);
}

void write_nesting_csv(const std::string& path, const std::vector<StockPiece>& pieces, const Nesting& nesting,
                       double stock, double kerf, long available, const std::string& unit) {
  const std::string u = "_" + unit;
  write_file_atomically(path, [&](std::ostream& out) {
    out << "plank,pieces,used" << u << ",offcut" << u << "\n";
    for (size_t b = 0; b < nesting.planks.size(); ++b) {
      std::string names;
      for (int i : nesting.planks[b]) names += (names.empty() ? "" : ";") + pieces[i].label;
      const double offcut = plank_offcut(pieces, nesting.planks[b], stock, kerf);
      out << b + 1 << "," << csv_field(names) << "," << csv_number(stock - offcut) << "," << csv_number(offcut) << "\n";
    }
    out << "\nsummary,value\n"
        << "stock_length" << u << "," << csv_number(stock) << "\n"
        << "kerf" << u << "," << csv_number(kerf) << "\n"
        << "planks_available," << (available > 0 ? std::to_string(available) : std::string("unlimited")) << "\n"
        << "planks_used," << nesting.planks.size() << "\n"
        << "length_bound," << nesting.length_bound << "\n"
        << "lower_bound," << nesting.lower_bound << "\n"
        << "first_fit_decreasing," << nesting.first_fit_decreasing << "\n"
        << "optimal," << (nesting.optimal ? "proved" : "not proved (first-fit decreasing guarantee)") << "\n"
        << "waste_percent," << csv_number(100 * nesting_waste(pieces, nesting, stock)) << "\n"
        << "pieces," << pieces.size() << "\n";
  });
}

void write_nesting_svg(const std::string& path, const std::vector<StockPiece>& pieces, const Nesting& nesting,
                       double stock, double kerf, const std::string& unit) {
  constexpr double kWidthPx = 900, kMargin = 20, kBarPx = 26, kRowPx = 40, kHeadPx = 48;
  const double sx = (kWidthPx - 2 * kMargin - 60) / stock;
  const double height = kHeadPx + kRowPx * static_cast<double>(nesting.planks.size()) + kMargin;
  write_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version='1.0' encoding='UTF-8'?>\n<svg xmlns='http://www.w3.org/2000/svg' width='" << kWidthPx
        << "' height='" << drawing_number(height) << "' font-family='sans-serif'>\n"
        << "<rect width='100%' height='100%' fill='white'/>\n"
        << "<text x='" << kMargin << "' y='22' font-size='15' font-weight='bold'>" << nesting.planks.size()
        << " planks of " << drawing_number(stock) << " " << unit << " (lower bound " << nesting.lower_bound << ", by length " << nesting.length_bound
        << (nesting.optimal ? ", proved optimal" : "") << "; first-fit decreasing " << nesting.first_fit_decreasing
        << "), kerf " << drawing_number(kerf) << " " << unit << ", waste " << percent(nesting_waste(pieces, nesting, stock))
        << "</text>\n";
    for (size_t b = 0; b < nesting.planks.size(); ++b) {
      const double y = kHeadPx + kRowPx * static_cast<double>(b);
      out << "<text x='" << kMargin << "' y='" << drawing_number(y + 18) << "' font-size='12'>" << b + 1 << "</text>\n"
          << "<rect x='" << kMargin + 30 << "' y='" << drawing_number(y) << "' width='" << drawing_number(stock * sx)
          << "' height='" << kBarPx << "' fill='#eeeeee' stroke='#777' stroke-width='0.8'/>\n";
      double x = kMargin + 30;
      for (int i : nesting.planks[b]) {
        const double w = pieces[i].length * sx;
        out << "<rect x='" << drawing_number(x) << "' y='" << drawing_number(y) << "' width='" << drawing_number(w)
            << "' height='" << kBarPx << "' fill='" << hex_colour(strip_colour(i)) << "' stroke='#333' stroke-width='0.6'/>\n"
            << "<text x='" << drawing_number(x + 3) << "' y='" << drawing_number(y + 17) << "' font-size='11'>"
            << xml_escape(pieces[i].label) << "</text>\n";
        x += w + kerf * sx;
      }
    }
    out << "</svg>\n";
  });
}

}  // namespace straightstrip
