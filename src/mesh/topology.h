// Validation and halfedge connectivity of a disk-like triangle mesh (docs/algorithm.md §0).
//
// The straight strip tiling needs a connected, oriented 2-manifold triangle mesh with
// exactly one boundary loop (thesis 5.4: closed surfaces and holes are out of scope). Every
// other input is refused with an InputError naming what is wrong and where — never a silent
// repair, never a crash.
#pragma once

#include "mesh/raw_mesh.h"

#include <array>
#include <string>
#include <vector>

namespace straightstrip {

// Halfedge h = 3*f + i runs from faces[f][i] to faces[f][(i+1)%3], with face f on its left.
struct Topology {
  std::vector<std::array<int, 3>> faces;
  std::vector<int> twin;             // per halfedge; -1 on the boundary
  std::vector<int> vertex_halfedge;  // per vertex: an outgoing halfedge; for a boundary
                                     // vertex the outgoing boundary halfedge, so that turning
                                     // counter-clockwise from it visits the whole fan
  std::vector<int> boundary_loop;    // the boundary halfedges in loop order

  static int face_of(int h) { return h / 3; }
  static int next(int h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }
  static int prev(int h) { return 3 * (h / 3) + (h % 3 + 2) % 3; }
  int source(int h) const { return faces[h / 3][h % 3]; }
  int target(int h) const { return faces[h / 3][(h % 3 + 1) % 3]; }
  bool is_boundary_halfedge(int h) const { return twin[h] < 0; }
  bool is_boundary_vertex(int v) const { return twin[vertex_halfedge[v]] < 0; }
  // The next outgoing halfedge counter-clockwise around source(h); -1 past the boundary.
  int ccw_around_source(int h) const { return twin[prev(h)]; }
  int num_vertices() const { return static_cast<int>(vertex_halfedge.size()); }
  int num_faces() const { return static_cast<int>(faces.size()); }
};

struct ValidationOptions {
  // Split faces with more than three vertices into fans (and say so in `notes`) instead of
  // refusing them.
  bool triangulate_polygons = false;
};

// Checks, in this order, and throws InputError at the first failure: faces with fewer than
// three or repeated vertex ids, vertex ids out of range, polygons (unless triangulated),
// duplicate vertices (exactly equal coordinates), unreferenced vertices, zero-area faces
// (exactly collinear corners), non-manifold edges (three or more faces), inconsistent
// orientation (an edge used twice in the same direction), non-manifold vertices (a vertex
// whose faces form more than one fan), several components, no boundary (closed), several
// boundary loops (holes), handles (one boundary loop but Euler characteristic other than 1). Messages name the element ids (and file lines where known).
Topology build_disk_topology(const RawMesh& mesh, const ValidationOptions& options = {},
                             std::vector<std::string>* notes = nullptr);

}  // namespace straightstrip
