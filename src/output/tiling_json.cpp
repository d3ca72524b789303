#include "output/tiling_json.h"

#include "output/atomic_file.h"

#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/mesh_checksum.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace straightstrip {

namespace {
nlohmann::json xyz_json(const std::array<double, 3>& p) { return nlohmann::json::array({p[0], p[1], p[2]}); }

}  // namespace

template <Kernel K>
nlohmann::json point_json(const Mesh<K>& mesh, const SurfacePoint<K>& p) {
  nlohmann::json j;
  switch (p.kind) {
    case PointKind::vertex: j["vertex"] = p.vertex; break;
    case PointKind::edge:
      j["edge"] = {mesh.source(p.halfedge), mesh.target(p.halfedge)};
      j["t"] = K::to_double(p.t);
      break;
    case PointKind::face:
      j["face"] = p.face;
      j["bary"] = {K::to_double(p.bary[0]), K::to_double(p.bary[1]), K::to_double(p.bary[2])};
      break;
  }
  j["xyz"] = xyz_json(p.xyz.to_double());
  return j;
}

namespace {
// A severed curve's chain is written as its geodesic segments, split at the joints (each
// joint ends one segment and starts the next).
template <Kernel K>
nlohmann::json chain_json(const Mesh<K>& mesh, int id, const nlohmann::json& parent, int side,
                          const Polyline<K>& polyline, const std::vector<std::size_t>& joints) {
  nlohmann::json segments = nlohmann::json::array();
  nlohmann::json points = nlohmann::json::array();
  size_t next_joint = 0;
  for (size_t i = 0; i < polyline.points.size(); ++i) {
    points.push_back(point_json(mesh, polyline.points[i]));
    if (next_joint < joints.size() && joints[next_joint] == i) {
      ++next_joint;
      segments.push_back(std::move(points));
      points = nlohmann::json::array();
      points.push_back(point_json(mesh, polyline.points[i]));
    }
  }
  segments.push_back(std::move(points));
  return {{"id", id}, {"parent", parent}, {"side", side}, {"segments", segments}, {"length", polyline.length()}};
}
}  // namespace

template <Kernel K>
nlohmann::json curve_json(const Mesh<K>& mesh, int id, const nlohmann::json& parent, int side,
                          const Polyline<K>& polyline) {
  return chain_json(mesh, id, parent, side, polyline, {});
}

template <Kernel K>
nlohmann::json mesh_json(const Mesh<K>& mesh, const std::string& file) {
  return {{"file", file},
          {"vertices", mesh.num_vertices()},
          {"faces", mesh.num_faces()},
          {"area", mesh.area()},
          {"checksum", mesh_checksum(mesh.raw(), mesh.topology())}};
}

void write_json_file(const std::string& path, const nlohmann::json& doc) { write_file_atomically(path, doc.dump(1) + "\n"); }

std::string polylines_obj(const std::vector<std::vector<std::array<double, 3>>>& lines,
                          const std::vector<std::string>& names) {
  // Appended piecewise throughout: GCC 12 warns falsely (-Wrestrict) on `" " + string`.
  std::string text = "# straightstrip curves: open together with the mesh\n";
  long base = 1;
  char buffer[128];
  for (size_t i = 0; i < lines.size(); ++i) {
    text += "o ";
    if (i < names.size()) {
      text += names[i];
    } else {
      text += "curve";
      text += std::to_string(i);
    }
    text += '\n';
    for (const auto& p : lines[i]) {
      std::snprintf(buffer, sizeof buffer, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
      text += buffer;
    }
    if (lines[i].size() >= 2) {
      text += "l";
      for (size_t k = 0; k < lines[i].size(); ++k) {
        text += ' ';
        text += std::to_string(base + static_cast<long>(k));
      }
      text += "\n";
    }
    base += static_cast<long>(lines[i].size());
  }
  return text;
}

void write_polylines_obj(const std::string& path, const std::vector<std::vector<std::array<double, 3>>>& lines,
                         const std::vector<std::string>& names) {
  write_file_atomically(path, polylines_obj(lines, names));
}

template <Kernel K>
nlohmann::json tiling_curves_json(const Mesh<K>& mesh, const Tiling<K>& tiling) {
  nlohmann::json curves = nlohmann::json::array();
  for (const auto& c : tiling.curves) {
    nlohmann::json j = chain_json(mesh, c.id, c.parent < 0 ? nlohmann::json(nullptr) : nlohmann::json(c.parent),
                                  c.side, c.curve, c.curve.joints);
    j["origin"] = c.origin;
    curves.push_back(std::move(j));
  }
  return curves;
}

nlohmann::json tiling_strips_json(const std::vector<TilingStrip>& strips) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : strips) {
    nlohmann::json profile = nlohmann::json::array();
    for (const auto& p : s.width_profile) profile.push_back({p[0], p[1]});
    out.push_back({{"inner", s.inner},
                   {"outer", s.outer < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.outer)},
                   {"side", s.side},
                   {"area", s.area},
                   {"inner_length", s.inner_length},
                   {"max_width", s.width_profile.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.max_width)},
                   {"usage", s.usage},
                   {"width_profile", profile}});
  }
  return out;
}

std::string sibling_path(const std::string& path, const std::string& new_extension) {
  std::filesystem::path p(path);
  p.replace_extension(new_extension);
  return p.string();
}

#define STRAIGHTSTRIP_INSTANTIATE_OUTPUT(K)                                                          \
  template nlohmann::json point_json<K>(const Mesh<K>&, const SurfacePoint<K>&);                    \
  template nlohmann::json curve_json<K>(const Mesh<K>&, int, const nlohmann::json&, int, const Polyline<K>&); \
  template nlohmann::json mesh_json<K>(const Mesh<K>&, const std::string&);                        \
  template nlohmann::json tiling_curves_json<K>(const Mesh<K>&, const Tiling<K>&);
STRAIGHTSTRIP_INSTANTIATE_OUTPUT(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_OUTPUT(ExactKernel)

}  // namespace straightstrip
