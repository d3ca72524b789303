// SVG of a cut sheet (sheet_svg.h).
#include "output/sheets/sheet_svg.h"

#include "mesh/raw_mesh.h"
#include "output/atomic_file.h"

#include <algorithm>
#include <cstdio>

namespace straightstrip {
namespace {

constexpr int kTextSize = 100;

const char* layer_colour(Layer layer) {
  switch (layer) {
    case Layer::cut: return "#d01010";
    case Layer::etch: return "#1040d0";
    case Layer::label: return "#000000";
  }
  return "#000000";
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

double millimetres_per(const std::string& unit) {
  if (unit == "mm") return 1;
  if (unit == "m") return 1000;
  if (unit == "in") return 25.4;
  throw InputError("--units '" + unit + "': expected mm, m or in");
}

std::string drawing_number(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

void write_sheet_svg(const std::string& path, const Drawing& d, const std::string& unit) {
  const double mm = millimetres_per(unit);
  const double H = d.height;
  // Lines a tenth of a millimetre wide whatever the unit, and never wider than the sheet's
  // thousandth: hairlines, as laser cutters expect.
  const double stroke = std::min(0.1 / mm, 1e-3 * std::max(d.width, d.height));
  auto y = [H](double v) { return H - v; };  // the drawing's y is up, SVG's down
  write_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version='1.0' encoding='UTF-8'?>\n"
        << "<svg xmlns='http://www.w3.org/2000/svg' xmlns:inkscape='http://www.inkscape.org/namespaces/inkscape'"
        << " width='" << drawing_number(d.width * mm) << "mm' height='" << drawing_number(d.height * mm) << "mm'"
        << " viewBox='0 0 " << drawing_number(d.width) << " " << drawing_number(d.height) << "'>\n"
        << "<title>" << xml_escape(d.title) << "</title>\n"
        << "<rect x='0' y='0' width='" << drawing_number(d.width) << "' height='" << drawing_number(d.height)
        << "' fill='white'/>\n";
    for (Layer layer : kLayers) {
      const std::string name = lower(layer_name(layer));
      out << "<g id='" << name << "' inkscape:groupmode='layer' inkscape:label='" << name << "' stroke='"
          << layer_colour(layer) << "' fill='none' stroke-width='" << drawing_number(stroke) << "'>\n";
      for (const DrawnPath& p : d.paths) {
        if (p.layer != layer) continue;
        out << (p.closed ? "<polygon" : "<polyline") << " points='";
        for (size_t i = 0; i < p.points.size(); ++i)
          out << (i ? " " : "") << drawing_number(p.points[i][0]) << "," << drawing_number(y(p.points[i][1]));
        out << "'/>\n";
      }
      for (const DrawnText& t : d.texts) {
        if (t.layer != layer) continue;
        // Set at kTextSize and scaled down: renderers round a font size of a fraction of a
        // user unit (a metre sheet's centimetre text) to nothing.
        out << "<text transform='translate(" << drawing_number(t.at[0]) << "," << drawing_number(y(t.at[1]))
            << ") scale(" << drawing_number(t.height / kTextSize) << ")' font-size='" << kTextSize
            << "' font-family='sans-serif' stroke='none' fill='" << layer_colour(layer) << "'>" << xml_escape(t.text)
            << "</text>\n";
      }
      out << "</g>\n";
    }
    out << "</svg>\n";
  });
}

}  // namespace straightstrip
