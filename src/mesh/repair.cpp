// `--repair` (docs/algorithm.md §0): a polygon soup made into an oriented, connected mesh by
// CGAL's polygon-soup repair (Polygon_mesh_processing: merge_duplicate_points_in_polygon_soup,
// merge_duplicate_polygons_in_polygon_soup, repair_polygon_soup, orient_polygon_soup,
// keep_largest_connected_components), each change counted. See repair.h.
#include "mesh/repair.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <unordered_map>

namespace straightstrip {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Epick::Point_3;
using Polygon = std::vector<std::size_t>;
using D3 = std::array<double, 3>;

D3 key_of(const Point& p) { return {p.x(), p.y(), p.z()}; }

std::string counted(long n, const std::string& singular, const std::string& plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

// Merges every vertex within `tolerance` of an earlier kept vertex into it (a hash grid of
// cells `tolerance` wide: a partner lies in one of the 27 cells around), in vertex order, so
// that the result does not depend on anything but the input. Returns the vertices merged.
long merge_nearly_coincident(const std::vector<Point>& points, std::vector<Polygon>& polygons, double tolerance) {
  if (!(tolerance > 0)) return 0;
  using Cell = std::array<long long, 3>;
  std::map<Cell, std::vector<std::size_t>> grid;
  std::vector<std::size_t> representative(points.size());
  long merged = 0;
  for (std::size_t v = 0; v < points.size(); ++v) {
    const D3 p = key_of(points[v]);
    const Cell c{static_cast<long long>(std::floor(p[0] / tolerance)), static_cast<long long>(std::floor(p[1] / tolerance)),
                 static_cast<long long>(std::floor(p[2] / tolerance))};
    representative[v] = v;
    bool found = false;
    for (long long dx = -1; dx <= 1 && !found; ++dx)
      for (long long dy = -1; dy <= 1 && !found; ++dy)
        for (long long dz = -1; dz <= 1 && !found; ++dz) {
          const auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (std::size_t w : it->second)
            if (std::sqrt(CGAL::squared_distance(points[v], points[w])) <= tolerance) {
              representative[v] = w;
              found = true;
              break;
            }
        }
    if (found) ++merged;
    else grid[c].push_back(v);
  }
  for (Polygon& polygon : polygons)
    for (std::size_t& v : polygon) v = representative[v];
  return merged;
}

// Drops polygons with a repeated vertex or exactly collinear corners (a triangle's cross
// product, exactly, from the exact coordinates); returns how many.
long drop_degenerate(std::vector<Polygon>& polygons, const std::vector<Point>& points,
                     const std::map<D3, std::array<InputNumber, 3>>& exact) {
  const auto before = polygons.size();
  auto degenerate = [&](const Polygon& f) {
    for (std::size_t i = 0; i < f.size(); ++i)
      for (std::size_t j = i + 1; j < f.size(); ++j)
        if (f[i] == f[j]) return true;
    if (f.size() != 3) return f.size() < 3;
    const auto& a = exact.at(key_of(points[f[0]]));
    const auto& b = exact.at(key_of(points[f[1]]));
    const auto& c = exact.at(key_of(points[f[2]]));
    std::array<mpq_class, 3> u, w;
    for (int k = 0; k < 3; ++k) {
      u[k] = b[k].exact - a[k].exact;
      w[k] = c[k].exact - a[k].exact;
    }
    return u[1] * w[2] - u[2] * w[1] == 0 && u[2] * w[0] - u[0] * w[2] == 0 && u[0] * w[1] - u[1] * w[0] == 0;
  };
  polygons.erase(std::remove_if(polygons.begin(), polygons.end(), degenerate), polygons.end());
  return static_cast<long>(before - polygons.size());
}

// Whether polygon b is polygon a with its cyclic order reversed.
bool reversed(const Polygon& a, const Polygon& b) {
  if (a.size() != b.size() || a.empty()) return false;
  Polygon r(a.rbegin(), a.rend());
  for (std::size_t shift = 0; shift < r.size(); ++shift) {
    std::rotate(r.begin(), r.begin() + 1, r.end());
    if (r == b) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> RepairReport::changes() const {
  std::vector<std::string> out;
  if (merged_duplicates)
    out.push_back("merged " + counted(merged_duplicates, "vertex", "vertices") +
                  " with exactly equal coordinates into another");
  if (merged_near) {
    char tol[80];
    std::snprintf(tol, sizeof tol, "within %.3g, %.0e of the bounding box's diagonal", tolerance,
                  kNearlyCoincidentFraction);
    out.push_back("merged " + counted(merged_near, "vertex", "vertices") + " nearly coincident with another (" + tol +
                  ")");
  }
  if (degenerate_faces)
    out.push_back("dropped " + counted(degenerate_faces, "degenerate face", "degenerate faces") +
                  " (a repeated vertex or zero area)");
  if (duplicate_faces)
    out.push_back("dropped " + counted(duplicate_faces, "duplicate face", "duplicate faces") +
                  " (the same vertices as another)");
  if (other_soup_fixes)
    out.push_back("made " + counted(other_soup_fixes, "further polygon-soup fix", "further polygon-soup fixes") +
                  " (pinched or invalid polygons)");
  if (reversed_faces)
    out.push_back("reversed " + counted(reversed_faces, "face", "faces") + " to orient the faces consistently");
  if (split_vertices)
    out.push_back("duplicated " + counted(split_vertices, "vertex", "vertices") +
                  " where the faces around them cannot be oriented consistently (non-manifold)");
  if (components > 1)
    out.push_back("kept the largest of " + std::to_string(components) + " connected components, dropping " +
                  counted(dropped_component_faces, "face", "faces"));
  if (isolated_vertices)
    out.push_back("dropped " + counted(isolated_vertices, "isolated vertex", "isolated vertices") +
                  " (used by no face)");
  return out;
}

RawMesh repair_mesh(const RawMesh& mesh, RepairReport& report) {
  report = RepairReport{};
  // The soup in double, with the exact coordinates of the first vertex at each double point.
  std::vector<Point> points;
  std::map<D3, std::array<InputNumber, 3>> exact;
  points.reserve(mesh.points.size());
  D3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const auto& p : mesh.points) {
    const D3 d{p[0].nearest, p[1].nearest, p[2].nearest};
    points.emplace_back(d[0], d[1], d[2]);
    exact.emplace(d, p);
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], d[k]);
      hi[k] = std::max(hi[k], d[k]);
    }
  }
  std::vector<Polygon> polygons;
  for (const auto& f : mesh.faces) polygons.emplace_back(f.begin(), f.end());
  const std::size_t used_before = [&] {
    std::vector<char> used(points.size(), 0);
    for (const auto& f : polygons)
      for (std::size_t v : f) used[v] = 1;
    return static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));
  }();
  report.isolated_vertices = static_cast<long>(points.size() - used_before);

  report.merged_duplicates = static_cast<long>(PMP::merge_duplicate_points_in_polygon_soup(points, polygons));
  report.tolerance = mesh.points.empty() ? 0
                                         : kNearlyCoincidentFraction * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) +
                                                                                 (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                                                                 (hi[2] - lo[2]) * (hi[2] - lo[2]));
  report.merged_near = merge_nearly_coincident(points, polygons, report.tolerance);
  report.degenerate_faces = drop_degenerate(polygons, points, exact);
  report.duplicate_faces = static_cast<long>(PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons));
  PMP::remove_isolated_points_in_polygon_soup(points, polygons);  // the merged-away ones: counted above
  {
    const std::size_t np = points.size(), nf = polygons.size();
    PMP::repair_polygon_soup(points, polygons);  // what remains: pinched and invalid polygons
    report.other_soup_fixes = static_cast<long>((np > points.size() ? np - points.size() : points.size() - np) +
                                                (nf > polygons.size() ? nf - polygons.size() : polygons.size() - nf));
  }
  {
    const std::vector<Polygon> before = polygons;
    const std::size_t np = points.size();
    PMP::orient_polygon_soup(points, polygons);
    report.split_vertices = static_cast<long>(points.size() - np);
    for (std::size_t f = 0; f < polygons.size(); ++f)
      if (reversed(before[f], polygons[f])) ++report.reversed_faces;
  }

  CGAL::Surface_mesh<Point> sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  const std::size_t faces_before = sm.number_of_faces();
  {
    auto component = sm.add_property_map<CGAL::Surface_mesh<Point>::Face_index, std::size_t>("f:component").first;
    report.components = static_cast<long>(PMP::connected_components(sm, component));
  }
  if (report.components > 1) {
    PMP::keep_largest_connected_components(sm, 1);
    sm.collect_garbage();
  }
  report.dropped_component_faces = static_cast<long>(faces_before - sm.number_of_faces());

  RawMesh out;
  out.file = mesh.file;
  std::unordered_map<std::size_t, int> id;  // Surface_mesh vertex → output vertex, in the soup's order
  for (auto v : sm.vertices()) {
    if (sm.is_isolated(v)) continue;
    id.emplace(static_cast<std::size_t>(v), static_cast<int>(out.points.size()));
    out.points.push_back(exact.at(key_of(sm.point(v))));
  }
  for (auto f : sm.faces()) {
    std::vector<int> face;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) face.push_back(id.at(static_cast<std::size_t>(v)));
    out.faces.push_back(std::move(face));
  }
  out.point_line.assign(out.points.size(), 0);
  out.face_line.assign(out.faces.size(), 0);
  return out;
}

std::string repair_advice(const RawMesh& mesh) {
  RepairReport report;
  try {
    repair_mesh(mesh, report);
  } catch (const std::exception&) {
    return "";  // a soup CGAL cannot read as one: --repair would not help either
  }
  const std::vector<std::string> changes = report.changes();
  if (changes.empty()) return "";
  std::string text = "--repair would have ";
  for (std::size_t i = 0; i < changes.size(); ++i)
    text += (i == 0 ? "" : i + 1 == changes.size() ? " and " : ", ") + changes[i];
  return text;
}

RawMesh repair_mesh_reporting(const RawMesh& mesh, std::ostream& err) {
  RepairReport report;
  RawMesh repaired = repair_mesh(mesh, report);
  const std::vector<std::string> changes = report.changes();
  if (changes.empty()) err << "straightstrip: repair: nothing to repair in " << mesh.file << "\n";
  for (const std::string& change : changes) err << "straightstrip: repair: " << change << "\n";
  if (!changes.empty())
    err << "straightstrip: repair: " << mesh.points.size() << " vertices, " << mesh.faces.size() << " faces became "
        << repaired.points.size() << " vertices, " << repaired.faces.size() << " faces\n";
  return repaired;
}

Topology build_disk_topology_suggesting_repair(const RawMesh& mesh, const ValidationOptions& options,
                                               std::vector<std::string>* notes) {
  try {
    return build_disk_topology(mesh, options, notes);
  } catch (const InputError& e) {
    const std::string advice = repair_advice(mesh);
    if (advice.empty()) throw;
    throw InputError(std::string(e.what()) + "; " + advice + ": rerun with --repair");
  }
}

}  // namespace straightstrip
