// `--repair`: turning a polygon soup (an STL, a scan export) into the disk the tiling needs
// (docs/algorithm.md §0 refuses anything else), with CGAL's polygon-soup repair
// (Polygon_mesh_processing) and every change said with its count.
//
// Without --repair nothing is changed: build_disk_topology refuses the mesh, and
// repair_advice says what --repair would change, so that the refusal can suggest it.
#pragma once

#include "mesh/raw_mesh.h"
#include "mesh/topology.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace straightstrip {

// Vertices closer than this fraction of the bounding box's diagonal are merged: far below
// any width a tiling uses (δ is a few percent of the size), far above the rounding of
// coordinates stored as 32-bit floats (2^-24 ≈ 6e-8 of a coordinate), which is what
// separates copies of one vertex in STL exports.
inline constexpr double kNearlyCoincidentFraction = 1e-6;

struct RepairReport {
  long merged_duplicates = 0;      // vertices with equal coordinates merged into one
  long merged_near = 0;            // vertices within the tolerance merged into one
  double tolerance = 0;            // that tolerance, in mesh units
  long degenerate_faces = 0;       // faces dropped: a repeated vertex or exactly collinear corners
  long duplicate_faces = 0;        // faces dropped: the same vertices as another face
  long other_soup_fixes = 0;       // points or polygons changed by the rest of repair_polygon_soup
  long reversed_faces = 0;         // faces turned over to agree with their neighbours
  long split_vertices = 0;         // vertices duplicated where no consistent orientation exists
  long components = 1;             // connected components found
  long dropped_component_faces = 0;  // faces of the components dropped
  long isolated_vertices = 0;      // vertices no face uses, dropped
  // One line per change made, e.g. "merged 12 vertices with exactly equal coordinates".
  std::vector<std::string> changes() const;
};

// The soup repaired: duplicate and nearly coincident vertices merged (the first vertex of
// each cluster keeps its exact coordinates), degenerate and duplicate faces dropped, the
// faces oriented consistently (CGAL orient_polygon_soup), the largest connected component
// (by faces) kept, isolated vertices dropped. Exact coordinates are kept: only the
// connectivity changes.
RawMesh repair_mesh(const RawMesh& mesh, RepairReport& report);

// What --repair would change in `mesh`, as one sentence ("--repair would merge 12 vertices
// with exactly equal coordinates and reverse 3 faces"); empty when it would change nothing.
std::string repair_advice(const RawMesh& mesh);

// repair_mesh, saying each change on `err` ("straightstrip: repair: merged 12 vertices ...").
RawMesh repair_mesh_reporting(const RawMesh& mesh, std::ostream& err);

// build_disk_topology, but a refusal that --repair would mend says so: its message gains
// "; --repair would have ...: rerun with --repair".
Topology build_disk_topology_suggesting_repair(const RawMesh& mesh, const ValidationOptions& options = {},
                                               std::vector<std::string>* notes = nullptr);

}  // namespace straightstrip
