// The mesh cut along the curves as an ASCII PLY (strip_faces.h): one polygon per piece, each
// with an int `strip` (index into the cut list's rows, −1 unlabelled) and its strip's colour
// (strip_labels.h) as `red green blue`, so that MeshLab or Blender shows which strip covers
// what; `comment strip <index> <label>` lines name the indices.
#pragma once

#include "output/sheets/strip_faces.h"

#include <string>

namespace straightstrip {

// Written atomically (atomic_file.h), in mesh coordinates.
void write_cut_mesh_ply(const std::string& path, const WorkshopTiling& tiling, const StripFaces& faces);

}  // namespace straightstrip
