// A tiling file read for the workshop (docs/format.md §2; thesis 3.2-3.5, Fig. 1.1b): its
// curves as 3D chains with arclength, and its strips named by side and order (strip_labels.h)
// with their width profiles (docs/algorithm.md §15), areas and neighbours. Everything is in
// mesh units; the writers convert.
#pragma once

#include "check/check_internal.h"
#include "mesh/raw_mesh.h"
#include "mesh/topology.h"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace straightstrip {

using Xyz = std::array<double, 3>;

// One curve of the file: its segments (one for a geodesic, several for a severed chain), each
// a polyline of 3D points with the arclength of every point along the whole curve (segment
// k + 1 starts where segment k ends: a joint).
struct WorkshopCurve {
  long id = -1;
  long parent_id = -1;  // −1 for the source S
  int side = 0;
  std::vector<std::vector<Xyz>> points;
  std::vector<std::vector<double>> arclength;
  double length = 0;
  std::string name;  // "S", or the label of the strip it is the inner curve of
};

struct WorkshopStrip {
  std::string label;  // strip_label(side, order)
  int side = 1, order = 1;
  int inner = -1, outer = -1;  // indices into WorkshopTiling::curves; outer −1: the boundary
  double area = 0, inner_length = 0, usage = 0;
  bool has_max_width = false;
  double max_width = 0;
  std::vector<std::array<double, 2>> profile;  // (s, w), sorted by s
  std::vector<int> inner_neighbours;  // strips across its inner curve
  std::vector<int> outer_neighbours;  // strips across its outer curve (none: the boundary)
};

struct WorkshopTiling {
  std::string mesh_file;
  double width = 0;      // δ
  double mesh_area = 0;  // recomputed from the mesh
  std::vector<WorkshopCurve> curves;
  std::vector<WorkshopStrip> strips;
  check_detail::CheckMesh mesh;   // the mesh, as the file's points are read against
  check_detail::Tiling read;      // the file as check reads it (points with their faces)
};

// Reads `tiling` against the mesh. Throws InputError naming the problem: a file that is not a
// tiling (docs/format.md §5, as `check` reads it), a tiling without strips, or a tiling of
// another mesh (mesh_matches_tiling).
WorkshopTiling read_workshop_tiling(const RawMesh& raw, const Topology& topology, const nlohmann::json& tiling);

// Whether the tiling was made on this mesh: `mesh.vertices` and `mesh.faces` (read_tiling
// compares them), `mesh.area` within kMeshAreaAgreement, and every curve point's written
// `xyz` on the point the mesh puts there. Throws InputError saying which differs.
void mesh_matches_tiling(const WorkshopTiling& workshop, const nlohmann::json& tiling);

// Point and arclength along the curve of the chain's point nearest to `x` (3D, straight-line
// distance): (s, distance, segment).
struct CurveFoot {
  double s = 0, distance = 0;
  int segment = 0;
  Xyz point{0, 0, 0};
};
CurveFoot nearest_on_curve(const WorkshopCurve& curve, const Xyz& x);
// The point at arclength s along the curve (clamped to [0, length]).
Xyz point_at(const WorkshopCurve& curve, double s);

}  // namespace straightstrip
