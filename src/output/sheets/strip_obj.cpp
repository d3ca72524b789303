// OBJ and MTL of the strips (strip_obj.h).
#include "output/sheets/strip_obj.h"

#include "output/atomic_file.h"
#include "output/sheets/strip_labels.h"

#include <cstdio>
#include <filesystem>
#include <ostream>

namespace straightstrip {

void write_strip_obj(const std::string& obj_path, const std::string& mtl_path, const WorkshopTiling& tiling) {
  write_file_atomically(mtl_path, [&](std::ostream& out) {
    for (size_t i = 0; i < tiling.strips.size(); ++i) {
      const auto c = strip_colour(static_cast<int>(i));
      char kd[64];
      std::snprintf(kd, sizeof kd, "%.4f %.4f %.4f", c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
      out << "newmtl strip_" << tiling.strips[i].label << "\nKd " << kd << "\nKa 0 0 0\nd 1\nillum 1\n\n";
    }
  });
  write_file_atomically(obj_path, [&](std::ostream& out) {
    out << "# straightstrip: the curves by strip (inner curves; docs/format.md)\n"
        << "mtllib " << std::filesystem::path(mtl_path).filename().string() << "\n";
    long next = 1;
    char buf[96];
    for (const WorkshopStrip& s : tiling.strips) {
      out << "g strip_" << s.label << "\nusemtl strip_" << s.label << "\n";
      for (const auto& segment : tiling.curves[s.inner].points) {
        for (const Xyz& p : segment) {
          std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
          out << buf;
        }
        out << "l";
        for (size_t k = 0; k < segment.size(); ++k) out << " " << next + static_cast<long>(k);
        out << "\n";
        next += static_cast<long>(segment.size());
      }
    }
  });
}

}  // namespace straightstrip
