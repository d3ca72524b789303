// A flat drawing of cut sheets (the material pieces of thesis Fig. 1.1b), in the workshop's
// length unit with y up: polylines and texts on the three layers a cutter reads (cut, etch,
// label). The SVG and DXF writers draw the same
// Drawing, so the two files of a sheet hold the same lines.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace straightstrip {

enum class Layer { cut, etch, label };
inline constexpr std::array<Layer, 3> kLayers{Layer::cut, Layer::etch, Layer::label};
// "CUT", "ETCH", "LABEL" (the DXF's layer names; the SVG's groups in lower case).
const char* layer_name(Layer layer);

using Point2 = std::array<double, 2>;

struct DrawnPath {
  Layer layer = Layer::cut;
  std::vector<Point2> points;
  bool closed = false;
};

struct DrawnText {
  Layer layer = Layer::label;
  Point2 at{0, 0};  // left end of the baseline
  double height = 0;
  std::string text;
};

struct Drawing {
  std::string title;        // the SVG's title; not drawn
  double width = 0, height = 0;  // the sheet, from (0, 0)
  std::vector<DrawnPath> paths;
  std::vector<DrawnText> texts;
};

}  // namespace straightstrip
