// PLY of the mesh cut by strip (cut_mesh_ply.h).
#include "output/sheets/cut_mesh_ply.h"

#include "output/atomic_file.h"
#include "output/sheets/strip_labels.h"

#include <cstdio>
#include <ostream>

namespace straightstrip {

void write_cut_mesh_ply(const std::string& path, const WorkshopTiling& tiling, const StripFaces& faces) {
  size_t corners = 0;
  for (const FacePiece& p : faces.pieces) corners += p.bary.size();
  write_file_atomically(path, [&](std::ostream& out) {
    out << "ply\nformat ascii 1.0\ncomment straightstrip: the mesh cut along the curves, faces by strip\n";
    for (size_t s = 0; s < tiling.strips.size(); ++s) out << "comment strip " << s << " " << tiling.strips[s].label << "\n";
    out << "element vertex " << corners << "\nproperty double x\nproperty double y\nproperty double z\n"
        << "element face " << faces.pieces.size() << "\nproperty list uchar int vertex_indices\nproperty int strip\n"
        << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
    char buf[96];
    for (const FacePiece& p : faces.pieces)
      for (const auto& b : p.bary) {
        const Xyz x = face_point(tiling.mesh, p.face, b);
        std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g\n", x[0], x[1], x[2]);
        out << buf;
      }
    size_t next = 0;
    for (const FacePiece& p : faces.pieces) {
      out << p.bary.size();
      for (size_t k = 0; k < p.bary.size(); ++k) out << " " << next++;
      const std::array<int, 3> c = p.strip >= 0 ? strip_colour(p.strip) : std::array<int, 3>{160, 160, 160};
      out << " " << p.strip << " " << c[0] << " " << c[1] << " " << c[2] << "\n";
    }
  });
}

}  // namespace straightstrip
