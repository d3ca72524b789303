// The mesh checksum: which mesh a tiling was computed on (docs/format.md §2, `mesh.checksum`;
// docs/algorithm.md §0 on input identity).
//
// A tiling's ids and coordinates mean something only on the mesh it was made for; `check`
// (and `sheets`) refuse a tiling of another mesh by comparing this checksum, naming both.
#pragma once

#include "mesh/raw_mesh.h"
#include "mesh/topology.h"

#include <string>

namespace straightstrip {

// "fnv1a64:<16 hex digits>": FNV-1a (64 bits) over a canonical text of the mesh as the
// tiling's ids see it: the vertex count, each vertex's three exact coordinates
// (exact_text: the shortest exact decimal, or p/q), the triangle count and each triangle's
// three 0-based vertex ids, in order. It depends on the geometry and the ids only, so the same
// mesh written as OFF, OBJ or PLY (with exact coordinates) has one checksum, and a reordered
// or moved vertex changes it. `topology.faces` are the triangles after --triangulate.
std::string mesh_checksum(const RawMesh& mesh, const Topology& topology);

// The checksum text's shape ("fnv1a64:" and 16 lower-case hex digits), for readers.
bool is_mesh_checksum(const std::string& text);

}  // namespace straightstrip
