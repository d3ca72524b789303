// Reading a tiling for the workshop (docs/format.md §2): check's reader validates the file
// against the mesh, the strips get their names (strip_labels.h) and their neighbours.
#include "output/sheets/workshop_tiling.h"

#include "output/sheets/strip_labels.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace straightstrip {
namespace {

using check_detail::V3;

// A tiling's `mesh.area` is the construction's own sum (docs/format.md §2), the checker's
// recomputation another order of the same terms: they agree to rounding (1e-15 relative on
// the tilings here). Another mesh of the same size differs in area far more than this.
constexpr double kMeshAreaAgreement = 1e-6;
// Written `xyz` and the point recomputed from the mesh agree to rounding (check's structure
// figure max_xyz_error, 1e-16 of the diagonal here); on another mesh they do not.
constexpr double kPointAgreement = 1e-6;

Xyz to_xyz(V3 p) { return {p.x, p.y, p.z}; }

double dist(const Xyz& a, const Xyz& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

WorkshopCurve chain_of(const check_detail::TCurve& c) {
  WorkshopCurve out;
  out.id = c.id;
  out.parent_id = c.has_parent ? c.parent_id : -1;
  out.side = c.side;
  double s = 0;
  for (const auto& polyline : c.polylines) {
    std::vector<Xyz> pts;
    std::vector<double> arc;
    for (size_t i = 0; i < polyline.points.size(); ++i) {
      pts.push_back(to_xyz(polyline.points[i].pos));
      if (i > 0) s += dist(pts[i - 1], pts[i]);
      arc.push_back(s);
    }
    out.points.push_back(std::move(pts));
    out.arclength.push_back(std::move(arc));
  }
  out.length = s;
  return out;
}

std::vector<std::array<double, 2>> read_profile(const nlohmann::json& strip) {
  std::vector<std::array<double, 2>> profile;
  if (!strip.contains("width_profile") || !strip["width_profile"].is_array()) return profile;
  for (const auto& sample : strip["width_profile"])
    if (sample.is_array() && sample.size() == 2 && sample[0].is_number() && sample[1].is_number())
      profile.push_back({sample[0].get<double>(), sample[1].get<double>()});
  std::sort(profile.begin(), profile.end());
  return profile;
}

// Strips sharing a curve are neighbours: across the inner curve, the strip whose outer curve
// it is (or, along S, the other side's first strip); across the outer curve, the strip whose
// inner curve it is.
void find_neighbours(std::vector<WorkshopStrip>& strips) {
  for (size_t i = 0; i < strips.size(); ++i)
    for (size_t j = 0; j < strips.size(); ++j) {
      if (i == j) continue;
      if (strips[j].outer == strips[i].inner || strips[j].inner == strips[i].inner)
        strips[i].inner_neighbours.push_back(static_cast<int>(j));
      if (strips[i].outer >= 0 && strips[j].inner == strips[i].outer)
        strips[i].outer_neighbours.push_back(static_cast<int>(j));
    }
}

}  // namespace

WorkshopTiling read_workshop_tiling(const RawMesh& raw, const Topology& topology, const nlohmann::json& tiling) {
  WorkshopTiling w;
  w.mesh = check_detail::make_check_mesh(raw, topology);
  w.read = check_detail::read_tiling(w.mesh, tiling);
  if (!w.read.has_width || w.read.strips.empty())
    throw InputError("the tiling has no strips (a curve file of `walk`?): nothing to cut");
  w.mesh_file = raw.file;
  w.width = w.read.width;
  w.mesh_area = w.mesh.area;
  mesh_matches_tiling(w, tiling);
  for (const auto& c : w.read.curves) w.curves.push_back(chain_of(c));

  const nlohmann::json& strips = tiling.at("strips");
  std::array<int, 2> count{0, 0};
  for (size_t i = 0; i < w.read.strips.size(); ++i) {
    const auto& ts = w.read.strips[i];
    const nlohmann::json& js = strips[i];
    WorkshopStrip s;
    s.inner = ts.inner;
    s.outer = ts.outer;
    // The file's `side`; a strip without one takes its inner curve's (S: side +1 first).
    s.side = js.contains("side") && js["side"].is_number_integer() ? js["side"].get<int>() : w.curves[s.inner].side;
    if (s.side != 1 && s.side != -1)
      throw InputError("strips[" + std::to_string(i) + "].side: expected 1 or -1, found " + std::to_string(s.side));
    s.order = ++count[s.side > 0 ? 0 : 1];
    s.label = strip_label(s.side, s.order);
    if (!ts.has_area) throw InputError("strips[" + std::to_string(i) + "]: missing field \"area\" (the cut list needs it)");
    s.area = ts.area;
    s.inner_length = w.curves[s.inner].length;
    s.usage = s.area / (w.width * s.inner_length);
    s.profile = read_profile(js);
    if (js.contains("max_width") && js["max_width"].is_number()) {
      s.has_max_width = true;
      s.max_width = js["max_width"].get<double>();
    }
    w.strips.push_back(std::move(s));
  }
  find_neighbours(w.strips);
  for (auto& c : w.curves)
    if (c.parent_id < 0) c.name.assign(1, 'S');  // (not `= "S"`: GCC 12 warns, wrongly, -Wrestrict)
  for (const auto& s : w.strips)
    if (w.curves[s.inner].name.empty()) w.curves[s.inner].name = s.label;
  return w;
}

void mesh_matches_tiling(const WorkshopTiling& w, const nlohmann::json& tiling) {
  // read_tiling has compared the counts and, where the file has one, mesh.checksum (naming
  // both checksums); the area and the points below also hold a file without a checksum.
  const nlohmann::json* mesh = tiling.contains("mesh") ? &tiling["mesh"] : nullptr;
  if (mesh && mesh->contains("area") && (*mesh)["area"].is_number()) {
    const double a = (*mesh)["area"].get<double>();
    if (!(std::abs(a - w.mesh_area) <= kMeshAreaAgreement * w.mesh_area))
      throw InputError("mesh.area: the tiling was made for a mesh of area " + std::to_string(a) + ", this mesh has " +
                       std::to_string(w.mesh_area) + " (a tiling of another mesh?)");
  }
  for (size_t c = 0; c < w.read.curves.size(); ++c)
    for (size_t k = 0; k < w.read.curves[c].polylines.size(); ++k) {
      const auto& pts = w.read.curves[c].polylines[k].points;
      for (size_t i = 0; i < pts.size(); ++i)
        if (check_detail::distance(pts[i].xyz, pts[i].pos) > kPointAgreement * w.mesh.diagonal)
          throw InputError(check_detail::point_path(static_cast<int>(c), static_cast<int>(k), static_cast<long>(i)) +
                           ": xyz " + check_detail::xyz_text(pts[i].xyz) + " is not where this mesh puts the point " +
                           check_detail::xyz_text(pts[i].pos) + " (a tiling of another mesh?)");
    }
}

CurveFoot nearest_on_curve(const WorkshopCurve& curve, const Xyz& x) {
  CurveFoot best;
  best.distance = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < curve.points.size(); ++k) {
    const auto& p = curve.points[k];
    for (size_t i = 0; i + 1 < p.size() || (p.size() == 1 && i == 0); ++i) {
      const Xyz a = p[i], b = p.size() == 1 ? p[i] : p[i + 1];
      Xyz ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
      double t = len2 > 0 ? ((x[0] - a[0]) * ab[0] + (x[1] - a[1]) * ab[1] + (x[2] - a[2]) * ab[2]) / len2 : 0;
      t = std::clamp(t, 0.0, 1.0);
      const Xyz q{a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]};
      const double d = dist(q, x);
      if (d < best.distance) {
        const double s0 = curve.arclength[k][i];
        best = {s0 + t * std::sqrt(len2), d, static_cast<int>(k), q};
      }
    }
  }
  return best;
}

Xyz point_at(const WorkshopCurve& curve, double s) {
  for (size_t k = 0; k < curve.points.size(); ++k) {
    const auto& p = curve.points[k];
    const auto& arc = curve.arclength[k];
    for (size_t i = 0; i + 1 < p.size(); ++i)
      if (s <= arc[i + 1] || (k + 1 == curve.points.size() && i + 2 == p.size())) {
        const double span = arc[i + 1] - arc[i];
        const double t = span > 0 ? std::clamp((s - arc[i]) / span, 0.0, 1.0) : 0.0;
        return {p[i][0] + t * (p[i + 1][0] - p[i][0]), p[i][1] + t * (p[i + 1][1] - p[i][1]),
                p[i][2] + t * (p[i + 1][2] - p[i][2])};
      }
  }
  return curve.points.front().front();
}

}  // namespace straightstrip
