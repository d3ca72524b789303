// Mesh input as read from a file, before any checking (docs/algorithm.md §0).
//
// A RawMesh keeps what a precise error message needs: the file name and the line each
// vertex and face came from. Every reader and generator produces one; topology.h checks it
// and builds the halfedge connectivity; mesh.h adds kernel geometry.
#pragma once

#include "kernel/input_number.h"

#include <array>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace straightstrip {

// Bad input: the message names the problem and the element (vertex/face id, file line).
// The command line turns it into exit status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RawMesh {
  std::string file;                                 // as given by the user, for messages
  std::vector<std::array<InputNumber, 3>> points;   // vertex coordinates, exact
  std::vector<std::vector<int>> faces;              // 0-based vertex ids, file order
  std::vector<long> point_line;                     // 1-based source line, 0 when unknown
  std::vector<long> face_line;                      // (binary files, generated meshes)

  // "vertex 12 (line 15)" / "face 3 (line 40)": how messages name elements.
  std::string vertex_name(int v) const;
  std::string face_name(int f) const;
};

// Reads OFF, OBJ, PLY (ASCII or binary little/big endian) or STL (ASCII or binary), chosen
// by the file extension (case-insensitive). Throws InputError for unreadable, truncated or
// malformed files, naming the file and line (binary files: the facet or record and byte).
// Polygons are returned as read; see topology.h.
RawMesh read_mesh(const std::string& path);
RawMesh read_off(std::istream& in, const std::string& name);
RawMesh read_obj(std::istream& in, const std::string& name);
RawMesh read_ply(std::istream& in, const std::string& name);
// STL has no shared vertices: corners with exactly equal coordinates become one vertex (in
// the order they first occur), and face k is facet k. Binary when the size is that of the
// binary layout its header announces, else ASCII when it starts with "solid".
RawMesh read_stl(std::istream& in, const std::string& name);

// Writes an ASCII OFF whose coordinates are the exact values of `points` (shortest exact
// decimal when one exists, which it does for every value produced by parse_decimal).
void write_off(const RawMesh& mesh, std::ostream& out);
void write_off_file(const RawMesh& mesh, const std::string& path);  // atomic: temp + rename

}  // namespace straightstrip
