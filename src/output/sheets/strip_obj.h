// The curves as OBJ polylines grouped by strip (`g strip_A3`), each group its own material
// (`usemtl strip_A3`) from an MTL of distinct colours (strip_labels.h): each strip's group
// holds its inner curve, the curve its panel is laid along (thesis Fig. 1.1b), every segment
// of a severed one (thesis 3.5); S is in the groups of A1 and B1.
#pragma once

#include "output/sheets/workshop_tiling.h"

#include <string>

namespace straightstrip {

// Writes `obj_path` and `mtl_path` (named in the OBJ by its file name) atomically, in mesh
// coordinates: the OBJ opens over the mesh.
void write_strip_obj(const std::string& obj_path, const std::string& mtl_path, const WorkshopTiling& tiling);

}  // namespace straightstrip
