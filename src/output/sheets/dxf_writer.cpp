// The DXF writer of dxf_writer.h: group-code/value line pairs, sections HEADER, TABLES
// (LTYPE, LAYER), ENTITIES; R12 has no handles, and its POLYLINE is VERTEX records closed
// by SEQEND.
#include "output/sheets/dxf_writer.h"

#include "output/atomic_file.h"
#include "output/sheets/sheet_svg.h"

#include <algorithm>
#include <limits>
#include <ostream>

namespace straightstrip {
namespace {

// AutoCAD colour indices: red, blue, white/black.
int layer_aci(Layer layer) {
  switch (layer) {
    case Layer::cut: return 1;
    case Layer::etch: return 5;
    case Layer::label: return 7;
  }
  return 7;
}

// $INSUNITS: 4 millimetres, 6 metres, 1 inches.
int insunits(const std::string& unit) { return unit == "mm" ? 4 : unit == "m" ? 6 : 1; }

void pair(std::ostream& out, int code, const std::string& value) { out << code << "\n" << value << "\n"; }
void pair(std::ostream& out, int code, double value) { pair(out, code, drawing_number(value)); }
void pair(std::ostream& out, int code, int value) { pair(out, code, std::to_string(value)); }

void point(std::ostream& out, const Point2& p) {
  pair(out, 10, p[0]);
  pair(out, 20, p[1]);
  pair(out, 30, 0.0);
}

void tables(std::ostream& out) {
  pair(out, 0, "SECTION");
  pair(out, 2, "TABLES");
  pair(out, 0, "TABLE");
  pair(out, 2, "LTYPE");
  pair(out, 70, 1);
  pair(out, 0, "LTYPE");
  pair(out, 2, "CONTINUOUS");
  pair(out, 70, 0);
  pair(out, 3, "Solid line");
  pair(out, 72, 65);
  pair(out, 73, 0);
  pair(out, 40, 0.0);
  pair(out, 0, "ENDTAB");
  pair(out, 0, "TABLE");
  pair(out, 2, "LAYER");
  pair(out, 70, static_cast<int>(kLayers.size()));
  for (Layer layer : kLayers) {
    pair(out, 0, "LAYER");
    pair(out, 2, layer_name(layer));
    pair(out, 70, 0);
    pair(out, 62, layer_aci(layer));
    pair(out, 6, "CONTINUOUS");
  }
  pair(out, 0, "ENDTAB");
  pair(out, 0, "ENDSEC");
}

void entities(std::ostream& out, const Drawing& d) {
  pair(out, 0, "SECTION");
  pair(out, 2, "ENTITIES");
  for (const DrawnPath& p : d.paths) {
    pair(out, 0, "POLYLINE");
    pair(out, 8, layer_name(p.layer));
    pair(out, 66, 1);
    point(out, {0, 0});
    pair(out, 70, p.closed ? 1 : 0);
    for (const Point2& v : p.points) {
      pair(out, 0, "VERTEX");
      pair(out, 8, layer_name(p.layer));
      point(out, v);
    }
    pair(out, 0, "SEQEND");
    pair(out, 8, layer_name(p.layer));
  }
  for (const DrawnText& t : d.texts) {
    pair(out, 0, "TEXT");
    pair(out, 8, layer_name(t.layer));
    point(out, t.at);
    pair(out, 40, t.height);
    pair(out, 1, t.text);
  }
  pair(out, 0, "ENDSEC");
}

}  // namespace

void write_sheet_dxf(const std::string& path, const Drawing& d, const std::string& unit) {
  // The extents of the lines (texts stay inside the pieces they name).
  Point2 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}, hi{-lo[0], -lo[1]};
  for (const DrawnPath& p : d.paths)
    for (const Point2& v : p.points)
      for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
  if (d.paths.empty()) lo = hi = {0, 0};
  write_file_atomically(path, [&](std::ostream& out) {
    pair(out, 999, "straightstrip cut sheet: " + d.title);
    pair(out, 0, "SECTION");
    pair(out, 2, "HEADER");
    pair(out, 9, "$ACADVER");
    pair(out, 1, "AC1009");
    pair(out, 9, "$INSUNITS");
    pair(out, 70, insunits(unit));
    pair(out, 9, "$EXTMIN");
    point(out, lo);
    pair(out, 9, "$EXTMAX");
    point(out, hi);
    pair(out, 0, "ENDSEC");
    tables(out);
    entities(out, d);
    pair(out, 0, "EOF");
  });
}

}  // namespace straightstrip
