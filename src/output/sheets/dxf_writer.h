// A cut sheet (thesis Fig. 1.1b's pieces, cut_sheets.h) as DXF, AutoCAD R12 ASCII (AC1009),
// the format every cutter and CAM program reads: layers CUT, ETCH and LABEL, each line a
// POLYLINE (closed for a piece's rectangle), each text a TEXT entity; $INSUNITS the unit.
#pragma once

#include "output/sheets/drawing.h"

#include <string>

namespace straightstrip {

// Written atomically (atomic_file.h). `unit`: "mm", "m" or "in".
void write_sheet_dxf(const std::string& path, const Drawing& drawing, const std::string& unit);

}  // namespace straightstrip
