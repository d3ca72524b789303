// A cut sheet (thesis Fig. 1.1b's pieces, cut_sheets.h) as SVG at true scale: the page is the sheet, sized in
// millimetres, its user unit the workshop's unit; one Inkscape layer (group) per Layer, each
// in its own colour: cut red, etch blue, labels black.
#pragma once

#include "output/sheets/drawing.h"

#include <string>

namespace straightstrip {

// Millimetres per unit: "mm" 1, "m" 1000, "in" 25.4. Throws InputError for another name.
double millimetres_per(const std::string& unit);

// Written atomically (atomic_file.h).
void write_sheet_svg(const std::string& path, const Drawing& drawing, const std::string& unit);

// A number as SVG and DXF write it: enough digits for a cutter (%.10g).
std::string drawing_number(double v);
// Text escaped for XML.
std::string xml_escape(const std::string& text);

}  // namespace straightstrip
