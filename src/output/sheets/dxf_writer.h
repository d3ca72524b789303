// A cut sheet as DXF (AutoCAD R12 ASCII, AC1009), the format every cutter and CAM program
// reads: layers CUT, ETCH and LABEL (cut_sheets.h), each line a POLYLINE (closed for a
// piece's rectangle), each text a TEXT entity; $INSUNITS names the unit.
#pragma once

#include "output/sheets/drawing.h"

#include <string>

namespace straightstrip {

// Written atomically (atomic_file.h). `unit`: "mm", "m" or "in".
void write_sheet_dxf(const std::string& path, const Drawing& drawing, const std::string& unit);

}  // namespace straightstrip
