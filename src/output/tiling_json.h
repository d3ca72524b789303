// The tiling file (docs/format.md, "straightstrip.tiling.v1") and the OBJ polylines beside it.
//
// Every command that writes curves writes this one shape, so viewers, the checker and the
// figure scripts read them all alike. Files are written through atomic_file.h, so a failed run
// leaves no partial file.
#pragma once

#include "kernel/kernel.h"
#include "mesh/mesh.h"
#include "mesh/surface_point.h"
#include "tiling/tiling.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace straightstrip {

inline constexpr const char* kTilingFormat = "straightstrip.tiling.v1";

// {"vertex": v} | {"edge": [a, b], "t": t} | {"face": f, "bary": [..]}, each with "xyz".
template <Kernel K>
nlohmann::json point_json(const Mesh<K>& mesh, const SurfacePoint<K>& p);

// A docs/format.md curve object holding one unsevered polyline.
template <Kernel K>
nlohmann::json curve_json(const Mesh<K>& mesh, int id, const nlohmann::json& parent, int side,
                          const Polyline<K>& polyline);

// A tiling's docs/format.md "curves" (each with its "origin") and "strips": the part of the file
// that `check` measures against the mesh, written alike by `tile` and by the tests that check
// tilings in-process.
template <Kernel K>
nlohmann::json tiling_curves_json(const Mesh<K>& mesh, const Tiling<K>& tiling);
nlohmann::json tiling_strips_json(const std::vector<TilingStrip>& strips);

// {"file", "vertices", "faces", "area"}.
template <Kernel K>
nlohmann::json mesh_json(const Mesh<K>& mesh, const std::string& file);

// Writes `doc` (pretty-printed) to `path` atomically; throws FileWriteError on failure.
void write_json_file(const std::string& path, const nlohmann::json& doc);

// An OBJ file of polylines (`v` and `l` records), one object per polyline, so that mesh and
// curves open together in MeshLab or Blender.
void write_polylines_obj(const std::string& path, const std::vector<std::vector<std::array<double, 3>>>& lines,
                         const std::vector<std::string>& names);
// That file's text (`serve` hands it to the page to download).
std::string polylines_obj(const std::vector<std::vector<std::array<double, 3>>>& lines,
                          const std::vector<std::string>& names);

template <Kernel K>
std::vector<std::array<double, 3>> polyline_xyz(const Polyline<K>& polyline) {
  std::vector<std::array<double, 3>> out;
  out.reserve(polyline.points.size());
  for (const auto& p : polyline.points) out.push_back(p.xyz.to_double());
  return out;
}

// "out/walk.json" -> "out/walk.obj".
std::string sibling_path(const std::string& path, const std::string& new_extension);

}  // namespace straightstrip
