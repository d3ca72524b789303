// Laying parts out on sheets and drawing them (cut_sheets.h; thesis Fig. 1.1b).
#include "output/sheets/cut_sheets.h"

#include "mesh/raw_mesh.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace straightstrip {
namespace {

// Space between parts on a sheet, in δ: room for the cutter between neighbouring cuts.
constexpr double kSheetGap = 0.1;
// Text heights and tick lengths, in δ: legible on a δ-wide part and clear of each other.
constexpr double kLabelHeight = 0.28, kNeighbourHeight = 0.11, kMarkHeight = 0.08, kTick = 0.18;

std::string size_text(double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.6g × %.6g", a, b);
  return buf;
}

std::string neighbour_text(const WorkshopTiling& tiling, const std::vector<int>& strips, const char* none) {
  if (strips.empty()) return none;
  std::string out;
  for (int s : strips) out += (out.empty() ? "" : ", ") + tiling.strips[s].label;
  return out;
}

}  // namespace

const char* layer_name(Layer layer) {
  switch (layer) {
    case Layer::cut: return "CUT";
    case Layer::etch: return "ETCH";
    case Layer::label: return "LABEL";
  }
  return "CUT";
}

std::vector<Sheet> lay_out_sheets(const std::vector<PiecePart>& parts, double width,
                                  const std::optional<std::array<double, 2>>& size, double scale,
                                  const std::string& unit) {
  std::vector<Sheet> sheets;
  if (!size) {
    for (size_t i = 0; i < parts.size(); ++i)
      sheets.push_back({"piece_" + parts[i].label, parts[i].material_length(), width, {{static_cast<int>(i), 0, 0}}});
    return sheets;
  }
  const double W = (*size)[0], H = (*size)[1], gap = kSheetGap * width;
  std::vector<int> order(parts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return parts[a].material_length() > parts[b].material_length(); });
  for (int i : order)
    if (parts[i].material_length() > W || width > H)
      throw InputError("--sheet " + size_text(W * scale, H * scale) + " " + unit + " is smaller than piece " +
                       parts[i].label + ", " + size_text(parts[i].material_length() * scale, width * scale) + " " +
                       unit + ": no sheet holds it");
  const int rows_per_sheet = static_cast<int>((H + gap) / (width + gap));
  struct Row {
    int sheet, index;  // the sheet, and the row's place on it from the top
    double used;
  };
  std::vector<Row> rows;
  int rows_on_last = 0;
  for (int i : order) {
    const double len = parts[i].material_length();
    auto row = std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.used + gap + len <= W; });
    if (row == rows.end()) {
      if (sheets.empty() || rows_on_last == rows_per_sheet) {
        char name[32];
        std::snprintf(name, sizeof name, "sheet_%02zu", sheets.size() + 1);
        sheets.push_back({name, W, H, {}});
        rows_on_last = 0;
      }
      rows.push_back({static_cast<int>(sheets.size()) - 1, rows_on_last++, -gap});
      row = rows.end() - 1;
    }
    sheets[row->sheet].parts.push_back({i, row->used + gap, H - width - row->index * (width + gap)});
    row->used += gap + len;
  }
  return sheets;
}

namespace {

// A part's frame (x along the inner curve, w across it) on the sheet, in output units.
struct PartFrame {
  const PlacedPart& placed;
  const PiecePart& part;
  bool a_side;
  double delta, scale;
  Point2 operator()(double x, double w) const {
    return {(placed.x + part.before + x) * scale, (placed.y + (a_side ? w : delta - w)) * scale};
  }
};

// Roughly how wide a line of sans-serif text is, per unit of its height and character.
constexpr double kCharWidth = 0.6;

void draw_marks(Drawing& d, const PartFrame& at) {
  const double delta = at.delta;
  for (const AlignmentMark& m : at.part.marks) {
    const double tip = m.on_inner_edge ? m.y + kTick * delta : std::max(0.0, m.y - kTick * delta);
    d.paths.push_back({Layer::etch, {at(m.x, m.y), at(m.x, tip)}, false});
    const double text_w = m.on_inner_edge ? tip : std::max(0.0, tip - kMarkHeight * delta);
    d.texts.push_back({Layer::etch, at(m.x + 0.02 * delta, at.a_side ? text_w : text_w + kMarkHeight * delta),
                       kMarkHeight * delta * at.scale, m.name});
  }
}

// The label, then the neighbours across the inner and the outer curve; all shrunk together
// where the part is too short to hold them (a short part of a severed strip).
void draw_labels(Drawing& d, const PartFrame& at, const WorkshopTiling& tiling) {
  const double delta = at.delta;
  const WorkshopStrip& strip = tiling.strips[at.part.strip];
  const std::string in = "in: " + neighbour_text(tiling, strip.inner_neighbours, "none");
  const std::string out = "out: " + neighbour_text(tiling, strip.outer_neighbours, "boundary (trim on the surface)");
  const double needed = 0.35 * delta + 1.2 * delta +
                        kCharWidth * kNeighbourHeight * delta * static_cast<double>(std::max(in.size(), out.size()));
  const double fit = std::min(1.0, at.part.material_length() / needed);
  const double x0 = at.part.x_min() + 0.35 * delta * fit;
  d.texts.push_back({Layer::label, at(x0, at.a_side ? 0.36 * delta : 0.36 * delta + kLabelHeight * delta * fit),
                     kLabelHeight * delta * fit * at.scale, at.part.label});
  const double xn = x0 + 1.2 * delta * fit, h = kNeighbourHeight * delta * fit;
  const double baseline = at.a_side ? 0 : h;  // text rises from its baseline
  d.texts.push_back({Layer::label, at(xn, 0.3 * delta + baseline), h * at.scale, in});
  d.texts.push_back({Layer::label, at(xn, 0.46 * delta + baseline), h * at.scale, out});
}

}  // namespace

Drawing draw_sheet(const Sheet& sheet, const std::vector<PiecePart>& parts, const WorkshopTiling& tiling,
                   double scale, const std::string& unit) {
  Drawing d;
  d.title = sheet.name + " (" + unit + ")";
  d.width = sheet.width * scale;
  d.height = sheet.height * scale;
  const double delta = tiling.width;
  for (const PlacedPart& placed : sheet.parts) {
    const PiecePart& p = parts[placed.part];
    const PartFrame at{placed, p, tiling.strips[p.strip].side > 0, delta, scale};
    d.paths.push_back({Layer::cut, {at(p.x_min(), 0), at(p.x_max(), 0), at(p.x_max(), delta), at(p.x_min(), delta)}, true});
    if (!p.trim.empty()) {
      DrawnPath trim{Layer::cut, {}, false};
      for (const auto& [x, w] : p.trim) trim.points.push_back(at(x, w));
      d.paths.push_back(std::move(trim));
    }
    draw_marks(d, at);
    draw_labels(d, at, tiling);
  }
  return d;
}

}  // namespace straightstrip
