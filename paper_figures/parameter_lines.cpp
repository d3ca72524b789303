// The parameterisation baseline the thesis argues against (thesis 2.4, Fig. 2.1): flatten the
// mesh (CGAL Surface_mesh_parameterization, LSCM or ARAP), draw straight lines δ apart in the
// parameter domain, map them back to the surface, and measure their real width with check.
//
// The parameter domain is scaled to the surface's area and turned so that the mesh's x axis
// (the tiling's default direction) runs along u; the lines are the levels v = v(p) + kδ, p
// the vertex nearest the bounding-box centre (the tiling's default point). Each level line is
// traced face by face through the edges it crosses, written as a curve of a tiling file
// (docs/format.md §2: level 0 the source, level k > 0 on side +1 with level k − 1 its
// parent), with strips between consecutive levels whose areas are the faces' parts between
// them. `check` then judges the file like any tiling: its geodesic test fails (the lines are
// not geodesics), and its width test measures d/δ, which is the point of the baseline.
//
//   parameter_lines MESH --method lscm|arap [--width δ] -o TILING.json --report CHECK.json
#include "check/check.h"
#include "mesh/raw_mesh.h"
#include "mesh/topology.h"
#include "output/atomic_file.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point2 = Kernel::Point_2;
using Point3 = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
namespace SMP = CGAL::Surface_mesh_parameterization;
using json = nlohmann::json;

struct V3 {
  double x, y, z;
};
V3 lerp(V3 a, V3 b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)}; }
double dist(V3 a, V3 b) { return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z); }
double area3(V3 a, V3 b, V3 c) {
  const V3 u{b.x - a.x, b.y - a.y, b.z - a.z}, w{c.x - a.x, c.y - a.y, c.z - a.z};
  return 0.5 * std::hypot(u.y * w.z - u.z * w.y, u.z * w.x - u.x * w.z, u.x * w.y - u.y * w.x);
}
double signed_area2(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
  return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

struct Surface {
  std::vector<V3> P;
  std::vector<std::array<double, 2>> uv;
  straightstrip::Topology top;
};

// LSCM or ARAP through CGAL, on a Surface_mesh built in the file's vertex and face order so
// that its indices are the file's.
std::vector<std::array<double, 2>> parameterise(const Surface& s, const std::string& method) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> vi;
  for (const V3& p : s.P) vi.push_back(sm.add_vertex(Point3(p.x, p.y, p.z)));
  for (const auto& f : s.top.faces)
    if (sm.add_face(vi[f[0]], vi[f[1]], vi[f[2]]) == SurfaceMesh::null_face())
      throw std::runtime_error("the mesh could not be built as a Surface_mesh");
  const auto border = CGAL::Polygon_mesh_processing::longest_border(sm).first;
  auto uvmap = sm.add_property_map<SurfaceMesh::Vertex_index, Point2>("v:uv").first;
  SMP::Error_code err;
  if (method == "lscm")
    err = SMP::parameterize(sm, SMP::LSCM_parameterizer_3<SurfaceMesh>(), border, uvmap);
  else
    err = SMP::parameterize(sm, SMP::ARAP_parameterizer_3<SurfaceMesh>(), border, uvmap);
  if (err != SMP::OK) throw std::runtime_error(std::string("parameterisation failed: ") + SMP::get_error_message(err));
  std::vector<std::array<double, 2>> uv;
  for (auto v : vi) uv.push_back({uvmap[v].x(), uvmap[v].y()});
  return uv;
}

// Scale to the surface's area, mirror to keep the faces' orientation (so that left of +u
// is left on the surface, the file's side +1), and turn the image of the x axis onto +u.
void normalise(Surface& s) {
  double a3 = 0, a2 = 0, ux = 0, uy = 0;
  for (const auto& f : s.top.faces) {
    a3 += area3(s.P[f[0]], s.P[f[1]], s.P[f[2]]);
    a2 += signed_area2(s.uv[f[0]], s.uv[f[1]], s.uv[f[2]]);
  }
  const double mirror = a2 < 0 ? -1 : 1, scale = std::sqrt(a3 / std::abs(a2));
  for (auto& q : s.uv) q = {scale * q[0], mirror * scale * q[1]};
  // The x axis's image: per edge, Δuv weighted by Δx (a least-squares gradient would do as
  // well; this is what fixes a direction, not a measurement).
  for (const auto& f : s.top.faces)
    for (int i = 0; i < 3; ++i) {
      const int a = f[i], b = f[(i + 1) % 3];
      const double dx = s.P[b].x - s.P[a].x;
      ux += dx * (s.uv[b][0] - s.uv[a][0]);
      uy += dx * (s.uv[b][1] - s.uv[a][1]);
    }
  const double n = std::hypot(ux, uy), c = ux / n, sn = uy / n;
  for (auto& q : s.uv) q = {c * q[0] + sn * q[1], -sn * q[0] + c * q[1]};
}

struct EdgePoint {
  int a, b;
  double t;
  V3 xyz;
};

// The level line v = c as polylines of edge points, boundary to boundary, each running
// towards +u. Assumes no vertex lies on the level (the caller shifts c).
std::vector<std::vector<EdgePoint>> level_lines(const Surface& s, double c) {
  const auto& top = s.top;
  auto crosses = [&](int h) {
    return (s.uv[top.source(h)][1] - c) * (s.uv[top.target(h)][1] - c) < 0;
  };
  auto point = [&](int h) {
    const int a = top.source(h), b = top.target(h);
    const double t = (c - s.uv[a][1]) / (s.uv[b][1] - s.uv[a][1]);
    return EdgePoint{a, b, t, lerp(s.P[a], s.P[b], t)};
  };
  std::vector<char> used(top.twin.size(), 0);
  std::vector<std::vector<EdgePoint>> lines;
  for (int start : top.boundary_loop) {
    if (!crosses(start) || used[start]) continue;
    std::vector<EdgePoint> line{point(start)};
    used[start] = 1;
    int h = start;
    for (;;) {
      int out = -1;
      for (int g : {straightstrip::Topology::next(h), straightstrip::Topology::prev(h)})
        if (crosses(g)) out = g;
      if (out < 0) throw std::logic_error("a level line entered a face and did not leave it");
      line.push_back(point(out));
      used[out] = 1;
      if (top.twin[out] < 0) break;
      h = top.twin[out];
      used[h] = 1;
    }
    const auto u_at = [&](const EdgePoint& p) {
      return (1 - p.t) * s.uv[p.a][0] + p.t * s.uv[p.b][0];
    };
    if (u_at(line.back()) < u_at(line.front())) std::reverse(line.begin(), line.end());
    lines.push_back(std::move(line));
  }
  return lines;
}

// Area of the part of face f with lo < v < hi (either may be ±infinity): the uv triangle
// clipped to the slab, times the face's area ratio (the map is affine on a face).
double slab_area(const Surface& s, int f, double lo, double hi) {
  const auto& F = s.top.faces[f];
  std::vector<std::array<double, 2>> poly{s.uv[F[0]], s.uv[F[1]], s.uv[F[2]]};
  auto clip = [&](double level, double sign) {  // keep sign·(v − level) ≥ 0
    std::vector<std::array<double, 2>> out;
    for (size_t i = 0; i < poly.size(); ++i) {
      const auto& p = poly[i];
      const auto& q = poly[(i + 1) % poly.size()];
      const double dp = sign * (p[1] - level), dq = sign * (q[1] - level);
      if (dp >= 0) out.push_back(p);
      if ((dp < 0) != (dq < 0)) {
        const double t = dp / (dp - dq);
        out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
      }
    }
    poly = out;
  };
  if (std::isfinite(lo)) clip(lo, 1);
  if (std::isfinite(hi) && !poly.empty()) clip(hi, -1);
  double a = 0;
  for (size_t i = 2; i < poly.size(); ++i) a += signed_area2(poly[0], poly[i - 1], poly[i]);
  const double full = signed_area2(s.uv[F[0]], s.uv[F[1]], s.uv[F[2]]);
  return std::abs(a / full) * area3(s.P[F[0]], s.P[F[1]], s.P[F[2]]);
}

json point_json(const EdgePoint& p) {
  return {{"edge", {p.a, p.b}}, {"t", p.t}, {"xyz", {p.xyz.x, p.xyz.y, p.xyz.z}}};
}

struct Level {
  double c;
  std::vector<std::vector<EdgePoint>> lines;
  double length = 0;
};

// A level c shifted off every vertex value, so that each crossing is strictly inside an edge.
double off_vertices(const Surface& s, double c, double delta) {
  for (int tries = 0; tries < 100; ++tries) {
    bool hit = false;
    for (const auto& q : s.uv) hit = hit || std::abs(q[1] - c) < 1e-9 * delta;
    if (!hit) return c;
    c += 1e-6 * delta;
  }
  return c;
}

json tiling_document(const Surface& s, const std::string& mesh_file, const std::string& method, double delta,
                     std::vector<Level>& below, std::vector<Level>& above, double seconds) {
  // Curves: level 0 the source (id 0), then side +1 outward, then side −1 outward.
  json curves = json::array(), strips = json::array();
  std::vector<std::pair<const Level*, int>> order;  // (level, side)
  order.push_back({&above[0], 0});
  for (size_t k = 1; k < above.size(); ++k) order.push_back({&above[k], 1});
  for (size_t k = 0; k < below.size(); ++k) order.push_back({&below[k], -1});
  std::map<const Level*, int> id;
  for (size_t i = 0; i < order.size(); ++i) id[order[i].first] = static_cast<int>(i);
  auto parent_of = [&](int side, size_t k) -> json {  // k: index in its side's list
    if (side == 0) return nullptr;
    if (side == 1) return id[&above[k - 1]];
    return k == 0 ? id[&above[0]] : id[&below[k - 1]];
  };
  double total_length = 0, total_area = 0;
  for (size_t i = 0; i < order.size(); ++i) {
    const Level& L = *order[i].first;
    const int side = order[i].second;
    const size_t k = side == -1 ? static_cast<size_t>(&L - below.data()) : static_cast<size_t>(&L - above.data());
    json segs = json::array();
    for (const auto& line : L.lines) {
      json seg = json::array();
      for (const auto& p : line) seg.push_back(point_json(p));
      segs.push_back(seg);
    }
    curves.push_back({{"id", id[&L]}, {"parent", parent_of(side, k)}, {"side", side}, {"segments", segs},
                      {"length", L.length}, {"origin", method + " level v = " + std::to_string(L.c)}});
  }
  // Strips: each level as inner curve, outward on its side (level 0 on both sides).
  auto add_strip = [&](const Level& inner, const Level* outer, int side) {
    double area = 0;
    const double lo = side > 0 ? inner.c : (outer ? outer->c : -INFINITY);
    const double hi = side > 0 ? (outer ? outer->c : INFINITY) : inner.c;
    for (int f = 0; f < static_cast<int>(s.top.faces.size()); ++f) area += slab_area(s, f, lo, hi);
    total_area += area;
    total_length += inner.length;
    strips.push_back({{"inner", id[&inner]}, {"outer", outer ? json(id[outer]) : json(nullptr)}, {"side", side},
                      {"area", area}, {"inner_length", inner.length}, {"usage", area / (delta * inner.length)},
                      {"max_width", nullptr}, {"width_profile", json::array()}});
  };
  for (size_t k = 0; k < above.size(); ++k) add_strip(above[k], k + 1 < above.size() ? &above[k + 1] : nullptr, 1);
  for (size_t k = 0; k <= below.size(); ++k)
    add_strip(k == 0 ? above[0] : below[k - 1], k < below.size() ? &below[k] : nullptr, -1);
  return {{"format", "straightstrip.tiling.v1"},
          {"mesh", {{"file", mesh_file}, {"vertices", s.P.size()}, {"faces", s.top.faces.size()}, {"area", total_area}}},
          {"parameters", {{"width", delta}, {"kernel", "double"}, {"severing", false}, {"method", method},
                          {"direction", {1.0, 0.0, 0.0}}}},
          {"curves", curves},
          {"strips", strips},
          {"material_usage", total_area / (delta * total_length)},
          {"stats", {{"seconds", seconds}, {"strips", strips.size()}}},
          {"degeneracies", json::array()}};
}

// Levels from the source level outward while they cross the mesh.
std::vector<Level> levels_from(const Surface& s, double c0, double step, double delta) {
  std::vector<Level> out;
  for (int k = 0;; ++k) {
    Level L{off_vertices(s, c0 + k * step, delta), {}, 0};
    L.lines = level_lines(s, L.c);
    if (L.lines.empty()) break;
    for (const auto& line : L.lines)
      for (size_t i = 1; i < line.size(); ++i) L.length += dist(line[i - 1].xyz, line[i].xyz);
    out.push_back(std::move(L));
  }
  return out;
}

int run(int argc, char** argv) {
  std::string mesh_path, method = "lscm", out_path, report_path;
  double delta = 0.1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--method") method = value();
    else if (a == "--width") delta = std::stod(value());
    else if (a == "-o") out_path = value();
    else if (a == "--report") report_path = value();
    else if (mesh_path.empty()) mesh_path = a;
    else throw std::invalid_argument("unexpected argument '" + a + "'");
  }
  if (mesh_path.empty() || out_path.empty() || report_path.empty() || (method != "lscm" && method != "arap") ||
      !(delta > 0))
    throw std::invalid_argument("usage: parameter_lines MESH --method lscm|arap [--width δ] -o TILING.json --report CHECK.json");
  const auto t0 = std::chrono::steady_clock::now();
  const straightstrip::RawMesh raw = straightstrip::read_mesh(mesh_path);
  Surface s;
  s.top = straightstrip::build_disk_topology(raw);
  for (const auto& p : raw.points) s.P.push_back({p[0].nearest, p[1].nearest, p[2].nearest});
  s.uv = parameterise(s, method);
  normalise(s);
  // The source level through the vertex nearest the bounding-box centre (tile's default point).
  V3 lo = s.P[0], hi = s.P[0];
  for (const V3& p : s.P) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const V3 centre = lerp(lo, hi, 0.5);
  size_t nearest = 0;
  for (size_t v = 0; v < s.P.size(); ++v)
    if (dist(s.P[v], centre) < dist(s.P[nearest], centre)) nearest = v;
  const double c0 = s.uv[nearest][1];
  std::vector<Level> above = levels_from(s, c0, delta, delta);
  std::vector<Level> below = levels_from(s, c0 - delta, -delta, delta);
  if (above.empty()) throw std::runtime_error("the source level crosses no edge");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const json doc = tiling_document(s, mesh_path, method, delta, below, above, seconds);
  straightstrip::write_file_atomically(out_path, doc.dump(1));

  // check's own judgement, every failing run listed (the figure draws them).
  straightstrip::CheckOptions options;
  options.max_failures_listed = 1 << 30;
  const straightstrip::CheckReport report = straightstrip::check_tiling(raw, s.top, doc, options);
  straightstrip::write_file_atomically(report_path, straightstrip::to_json(report).dump(1));
  std::cout << method << " on " << mesh_path << ": " << doc["curves"].size() << " lines, usage "
            << doc["material_usage"].get<double>() << ", worst d/δ " << report.width_figures.worst_ratio << ", "
            << report.width.failure_count << " failing runs; check " << (report.passed() ? "pass" : "fail") << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::invalid_argument& e) {  // bad arguments
    std::cerr << "parameter_lines: error: " << e.what() << "\n";
    return 2;
  } catch (const straightstrip::InputError& e) {  // a mesh that cannot be read or is no disk
    std::cerr << "parameter_lines: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "parameter_lines: error: " << e.what() << "\n";
    return 1;
  }
}
