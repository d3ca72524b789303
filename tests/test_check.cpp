// Tests of `straightstrip check`, the independent tiling verifier (docs/algorithm.md §1,
// §6; thesis Fig. 3.1).
//
// Tilings are written here by hand in docs/format.md's shape on meshes with closed-form geometry:
// a flat grid with exact decimal coordinates and a cylinder patch (r = 1, 90°), whose
// polyhedral surface unrolls isometrically onto a rectangle (each grid cell is a planar
// rectangle, chord × height). Curves are straight lines of the unrolled rectangle, traced
// through the grid with crossings computed exactly (edge parameters of multiples of 1/4 or
// closed-form fractions). Valid tilings must pass every check with the analytic width
// ratio; each corrupted copy must fail exactly the check it targets.
#include "check/check.h"
#include "kernel/input_number.h"
#include "mesh/mesh_checksum.h"
#include "mesh/raw_mesh.h"
#include "mesh/topology.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <sstream>

using namespace straightstrip;
using nlohmann::json;

namespace {

// A structured grid: vertex (i, j) at unrolled coordinates (i·du, j·dv); cell (i, j) split
// into faces (a, b, c) and (a, c, d) with a = (i, j), b = (i+1, j), c = (i+1, j+1), d = (i, j+1).
// Points below are given in cell units (x, y): x = u / du, y = v / dv.
struct Grid {
  int nx = 0, ny = 0;
  double du = 1, dv = 1;
  RawMesh mesh;
  Topology topology;
  std::function<std::array<double, 3>(int, int)> position;  // vertex (i, j) in 3D

  int vid(int i, int j) const { return j * (nx + 1) + i; }
  std::array<double, 3> P(int i, int j) const {
    const auto& p = mesh.points[vid(i, j)];
    return {p[0].nearest, p[1].nearest, p[2].nearest};
  }
  double area() const { return nx * du * ny * dv; }

  void build() {
    mesh.file = "grid";
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const auto p = position(i, j);
        std::array<InputNumber, 3> q;
        for (int k = 0; k < 3; ++k) {
          // The shortest decimal that reads back to the double: 0.1 stays exactly 1/10.
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.15g", p[k]);
          if (std::stod(buf) != p[k]) std::snprintf(buf, sizeof buf, "%.17g", p[k]);
          q[k] = *parse_decimal(buf);
        }
        mesh.points.push_back(q);
        mesh.point_line.push_back(0);
      }
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int a = vid(i, j), b = vid(i + 1, j), c = vid(i + 1, j + 1), d = vid(i, j + 1);
        mesh.faces.push_back({a, b, c});
        mesh.faces.push_back({a, c, d});
        mesh.face_line.push_back(0);
        mesh.face_line.push_back(0);
      }
    topology = build_disk_topology(mesh);
  }
};

// Flat grid on [0, nx·step] × [0, ny·step], z = 0, coordinates exact decimals.
Grid flat_grid(int nx, int ny, int step_thousandths) {
  Grid g;
  g.nx = nx;
  g.ny = ny;
  g.du = g.dv = step_thousandths / 1000.0;
  g.position = [step_thousandths](int i, int j) {
    char bx[32], by[32];
    std::snprintf(bx, sizeof bx, "%d.%03d", i * step_thousandths / 1000, i * step_thousandths % 1000);
    std::snprintf(by, sizeof by, "%d.%03d", j * step_thousandths / 1000, j * step_thousandths % 1000);
    return std::array<double, 3>{std::stod(bx), std::stod(by), 0.0};
  };
  g.build();
  return g;
}

// Cylinder patch of radius 1 over θ ∈ [0, π/2], z ∈ [0, height], nx columns, ny rows.
Grid cylinder_patch(int nx, int ny, double height) {
  Grid g;
  g.nx = nx;
  g.ny = ny;
  const double dtheta = (std::numbers::pi / 2) / nx;
  g.du = 2 * std::sin(dtheta / 2);  // the chord: each cell is a planar chord × dz rectangle
  g.dv = height / ny;
  g.position = [=](int i, int j) {
    return std::array<double, 3>{std::cos(i * dtheta), std::sin(i * dtheta), j * height / ny};
  };
  g.build();
  return g;
}

// One point of a polyline, in cell units, classified against the grid.
json grid_point(const Grid& g, double x, double y) {
  constexpr double kOnLine = 1e-12;  // cell-unit coincidence (exact inputs land exactly)
  const double fx = std::floor(x + kOnLine), fy = std::floor(y + kOnLine);
  const bool xi = std::fabs(x - std::round(x)) <= kOnLine, yi = std::fabs(y - std::round(y)) <= kOnLine;
  const int i = static_cast<int>(std::round(xi ? std::round(x) : fx));
  const int j = static_cast<int>(std::round(yi ? std::round(y) : fy));
  auto lerp = [](std::array<double, 3> a, std::array<double, 3> b, double t) {
    return std::array<double, 3>{(1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1],
                                 (1 - t) * a[2] + t * b[2]};
  };
  json p;
  if (xi && yi) {
    p["vertex"] = g.vid(i, j);
    p["xyz"] = g.P(i, j);
  } else if (xi) {  // vertical edge (i, j)–(i, j+1)
    const double t = y - fy;
    p["edge"] = {g.vid(i, j), g.vid(i, j + 1)};
    p["t"] = t;
    p["xyz"] = lerp(g.P(i, j), g.P(i, j + 1), t);
  } else if (yi) {  // horizontal edge (i, j)–(i+1, j)
    const double t = x - fx;
    p["edge"] = {g.vid(i, j), g.vid(i + 1, j)};
    p["t"] = t;
    p["xyz"] = lerp(g.P(i, j), g.P(i + 1, j), t);
  } else if (std::fabs((x - fx) - (y - fy)) <= kOnLine) {  // diagonal (i, j)–(i+1, j+1)
    const double t = x - fx;
    p["edge"] = {g.vid(i, j), g.vid(i + 1, j + 1)};
    p["t"] = t;
    p["xyz"] = lerp(g.P(i, j), g.P(i + 1, j + 1), t);
  } else {  // inside a face
    const double sx = x - fx, sy = y - fy;
    const int cell = j * g.nx + i;
    std::array<double, 3> b;
    std::array<std::array<double, 3>, 3> c;
    if (sx > sy) {
      p["face"] = 2 * cell;
      b = {1 - sx, sx - sy, sy};
      c = {g.P(i, j), g.P(i + 1, j), g.P(i + 1, j + 1)};
    } else {
      p["face"] = 2 * cell + 1;
      b = {1 - sy, sx, sy - sx};
      c = {g.P(i, j), g.P(i + 1, j + 1), g.P(i, j + 1)};
    }
    p["bary"] = b;
    std::array<double, 3> xyz{0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int m = 0; m < 3; ++m) xyz[m] += b[k] * c[k][m];
    p["xyz"] = xyz;
  }
  return p;
}

// The straight segment (x0, y0)–(x1, y1) of the unrolled rectangle traced through the grid:
// its ends and every crossing with a grid line x = i, y = j or a diagonal x − y = k, plus any
// extra parameters (points inside faces).
json trace(const Grid& g, double x0, double y0, double x1, double y1, std::vector<double> extra = {}) {
  std::vector<double> ls{0.0, 1.0};
  ls.insert(ls.end(), extra.begin(), extra.end());
  const double dx = x1 - x0, dy = y1 - y0;
  auto add_lines = [&](double from, double d, double lo, double hi) {
    if (d == 0) return;
    for (int k = static_cast<int>(std::ceil(std::min(lo, hi))); k <= static_cast<int>(std::floor(std::max(lo, hi))); ++k) {
      const double l = (k - from) / d;
      if (l > 0 && l < 1) ls.push_back(l);
    }
  };
  add_lines(x0, dx, x0, x1);
  add_lines(y0, dy, y0, y1);
  add_lines(x0 - y0, dx - dy, x0 - y0, x1 - y1);
  std::sort(ls.begin(), ls.end());
  json out = json::array();
  double last = -1;
  for (double l : ls) {
    if (l - last < 1e-12) continue;
    last = l;
    // Snap to the exact end values so that ends sit exactly on the boundary.
    const double x = l == 1.0 ? x1 : x0 + l * dx, y = l == 1.0 ? y1 : y0 + l * dy;
    out.push_back(grid_point(g, x, y));
  }
  return out;
}

double polyline_length(const json& line) {
  double s = 0;
  for (size_t i = 1; i < line.size(); ++i) {
    const auto a = line[i - 1]["xyz"].get<std::array<double, 3>>();
    const auto b = line[i]["xyz"].get<std::array<double, 3>>();
    s += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }
  return s;
}

struct CurveSpec {
  long id;
  long parent;  // −1: the source
  int side;
  std::vector<json> polylines;
};
struct StripSpec {
  long inner, outer;  // outer −1: the boundary
  double area;
};

// A docs/format.md tiling with every length and usage figure computed from the polylines.
json tiling_json(const Grid& g, double width, const std::vector<CurveSpec>& curves,
                 const std::vector<StripSpec>& strips, bool severing = false) {
  json t;
  t["format"] = "straightstrip.tiling.v1";
  t["mesh"] = {{"file", "grid"}, {"vertices", g.mesh.points.size()}, {"faces", g.mesh.faces.size()},
               {"area", g.area()}, {"checksum", mesh_checksum(g.mesh, g.topology)}};
  t["parameters"] = {{"width", width}, {"point", {0, 0, 0}}, {"direction", {0, 1, 0}},
                     {"kernel", "double"}, {"severing", severing}};
  std::map<long, double> length;
  t["curves"] = json::array();
  for (const CurveSpec& c : curves) {
    json jc;
    jc["id"] = c.id;
    jc["parent"] = c.parent < 0 ? json(nullptr) : json(c.parent);
    jc["side"] = c.side;
    jc["segments"] = c.polylines;
    double len = 0;
    for (const json& l : c.polylines) len += polyline_length(l);
    jc["length"] = len;
    length[c.id] = len;
    t["curves"].push_back(jc);
  }
  t["strips"] = json::array();
  double sum = 0;
  for (const StripSpec& s : strips) {
    const double len = length[s.inner];
    sum += len;
    t["strips"].push_back({{"inner", s.inner},
                           {"outer", s.outer < 0 ? json(nullptr) : json(s.outer)},
                           {"area", s.area},
                           {"inner_length", len},
                           {"max_width", width},
                           {"usage", s.area / (width * len)},
                           {"width_profile", json::array()}});
  }
  t["material_usage"] = g.area() / (width * sum);
  t["stats"] = {{"seconds", 0}, {"windows", 0}, {"degenerate_events", 0}};
  return t;
}

// A family of straight lines from the bottom (y = 0) to the top (y = ny) of the grid, given by
// their bottom and top x in cell units, ordered left to right; line `source` is the source,
// lines to its left are side −1 and to its right side +1. Strip areas are the unrolled
// quadrilaterals between consecutive lines (the grid is developable: areas are planar).
struct Family {
  std::vector<double> bottom, top;
  int source = 0;
  std::vector<std::vector<double>> extra;  // extra trace parameters per line
};

json family_tiling(const Grid& g, double width, const Family& fam, std::vector<json>* lines_out = nullptr) {
  const int n = static_cast<int>(fam.bottom.size());
  std::vector<json> lines(n);
  for (int k = 0; k < n; ++k)
    lines[k] = trace(g, fam.bottom[k], 0, fam.top[k], g.ny,
                     k < static_cast<int>(fam.extra.size()) ? fam.extra[k] : std::vector<double>{});
  if (lines_out) *lines_out = lines;
  const Family& af = fam;
  auto gap = [&](double left_b, double left_t, double right_b, double right_t) {
    return 0.5 * ((right_b - left_b) + (right_t - left_t)) * g.du * g.ny * g.dv;
  };
  std::vector<CurveSpec> curves;
  std::vector<StripSpec> strips;
  for (int k = 0; k < n; ++k) {
    CurveSpec c;
    c.id = k;
    c.side = k == fam.source ? 0 : k < fam.source ? -1 : +1;
    c.parent = k == fam.source ? -1 : k < fam.source ? k + 1 : k - 1;
    c.polylines = {lines[k]};
    curves.push_back(c);
    // The strip outward of curve k (the source has one on each side).
    if (k <= fam.source) {
      const double a = k == 0 ? gap(0, 0, af.bottom[0], af.top[0])
                              : gap(af.bottom[k - 1], af.top[k - 1], af.bottom[k], af.top[k]);
      strips.push_back({k, k == 0 ? -1 : k - 1, a});
    }
    if (k >= fam.source) {
      const double a = k == n - 1 ? gap(af.bottom[k], af.top[k], g.nx, g.nx)
                                  : gap(af.bottom[k], af.top[k], af.bottom[k + 1], af.top[k + 1]);
      strips.push_back({k, k == n - 1 ? -1 : k + 1, a});
    }
  }
  return tiling_json(g, width, curves, strips);
}

void require_all_pass(const CheckReport& r) {
  for (const CheckReport::Check* c : r.checks()) {
    INFO(c->name << ": " << c->summary);
    for (const std::string& f : c->failures) INFO(f);
    CHECK(c->passed);
  }
}

// Exactly the named check fails.
void require_only_failure(const CheckReport& r, const std::string& name) {
  for (const CheckReport::Check* c : r.checks()) {
    INFO(c->name << ": " << c->summary);
    for (const std::string& f : c->failures) INFO(f);
    CHECK(c->passed == (c->name != name));
    if (c->name == name) CHECK(c->failure_count > 0);
  }
}

// The flat 1 × 1 grid of 0.1 cells and five vertical lines 0.2 apart, δ = 0.25: every
// strip is 0.8 δ wide, the boundary strips 0.6 δ and 0.2 δ.
struct FlatCase {
  Grid g = flat_grid(10, 10, 100);
  double width = 0.25;
  Family fam;
  FlatCase() {
    fam.bottom = {1.5, 3.5, 5.5, 7.5, 9.5};
    fam.top = fam.bottom;
    fam.source = 2;
    fam.extra = {{}, {}, {0.537}};  // the user's point, inside a face of the source
  }
};

}  // namespace

TEST_CASE("check: a valid flat tiling passes every check with width ratio 0.8", "[check]") {
  FlatCase c;
  const json t = family_tiling(c.g, c.width, c.fam);
  const CheckReport r = check_tiling(c.g.mesh, c.g.topology, t);
  require_all_pass(r);
  const auto& w = r.width_figures;
  INFO(r.width.summary);
  CHECK(w.worst_ratio <= 1.0);
  CHECK(w.worst_ratio == Approx(0.8).margin(w.tolerance / c.width));
  CHECK(w.tolerance < 0.05 * c.width);
  CHECK(r.geodesic_figures.max_straightness_deviation < 1e-9);
  CHECK(r.geodesic_figures.face_points == 1);
  CHECK(r.crossing_figures.crossings == 0);
  CHECK(r.usage_figures.recomputed_usage == Approx(1.0 / (0.25 * 6)).epsilon(1e-12));
}

TEST_CASE("check: lines spaced exactly δ give width ratio 1 within the stated tolerance", "[check]") {
  FlatCase c;
  c.width = 0.2;
  const json t = family_tiling(c.g, c.width, c.fam);
  const CheckReport r = check_tiling(c.g.mesh, c.g.topology, t);
  require_all_pass(r);
  const auto& w = r.width_figures;
  CHECK(w.worst_ratio == Approx(1.0).margin(w.tolerance / c.width));
  CHECK(w.worst_ratio <= 1.0 + (0.5 * w.neighbour_spacing + 2 * w.nudge) / c.width);
}

// A strip 0.2 % wider than δ: the coarse figure lies in the band the neighbour spacing h_N
// leaves undecided (below δ + h_N/2 + 2ν), so the sample is measured again against refined
// targets, on a tree over the faces near it; the failure found there is certain, and the same
// on a tree over the whole mesh (docs/algorithm.md §14.1).
TEST_CASE("check: a strip 1.002 δ wide, inside the undecided band, fails after refinement", "[check]") {
  FlatCase c;
  c.width = 0.2;
  Family wide = c.fam;
  wide.bottom[3] = wide.top[3] = 5.5 + 2 * 1.002;  // 0.2004 right of the source
  const json t = family_tiling(c.g, c.width, wide);
  std::vector<CheckReport> reports;
  for (auto region : {CheckOptions::TreeRegion::ellipses, CheckOptions::TreeRegion::whole_mesh}) {
    CheckOptions options;
    options.tree_region = region;
    reports.push_back(check_tiling(c.g.mesh, c.g.topology, t, options));
  }
  const CheckReport& r = reports[0];
  require_only_failure(r, "width");
  const auto& w = r.width_figures;
  INFO(r.width.summary);
  REQUIRE(1.002 * c.width < c.width + 0.5 * w.neighbour_spacing);  // inside the band
  CHECK(w.samples_refined > 0);
  CHECK(w.worst_ratio == Approx(1.002).margin((0.5 * w.refined_spacing + 2 * w.nudge) / c.width));
  CHECK(reports[1].width_figures.worst_ratio == Approx(w.worst_ratio).epsilon(1e-12));
  CHECK(reports[1].width.failures == r.width.failures);
}

TEST_CASE("check: curves along grid edges and through flat vertices pass", "[check]") {
  Grid g = flat_grid(10, 10, 100);
  Family fam;
  fam.bottom = {2, 4, 6, 8};
  fam.top = fam.bottom;
  fam.source = 1;
  const json t = family_tiling(g, 0.25, fam);
  const CheckReport r = check_tiling(g.mesh, g.topology, t);
  require_all_pass(r);
  CHECK(r.geodesic_figures.vertex_passages == 4 * 9);
  CHECK(r.geodesic_figures.max_cone_violation < 1e-9);
  CHECK(r.width_figures.worst_ratio == Approx(0.8).margin(r.width_figures.tolerance / 0.25));
}

TEST_CASE("check: slanted lines on a flat grid pass with the perpendicular spacing ratio", "[check]") {
  Grid g = flat_grid(10, 10, 100);
  Family fam;
  fam.bottom = {0.5, 2.5, 4.5, 6.5, 8.5};
  for (double b : fam.bottom) fam.top.push_back(b + 1);
  fam.source = 2;
  const double width = 0.25;
  const json t = family_tiling(g, width, fam);
  const CheckReport r = check_tiling(g.mesh, g.topology, t);
  require_all_pass(r);
  const double perpendicular = 0.2 * std::cos(std::atan(0.1));  // spacing · cos(slope)
  CHECK(r.width_figures.worst_ratio == Approx(perpendicular / width).margin(r.width_figures.tolerance / width));
}

TEST_CASE("check: helices on a cylinder patch pass with the unrolled spacing ratio", "[check]") {
  Grid g = cylinder_patch(12, 10, 1.0);
  Family fam;
  fam.bottom = {0.75, 2.75, 4.75, 6.75, 8.75, 10.75};
  for (double b : fam.bottom) fam.top.push_back(b + 1);
  fam.source = 2;
  const double width = 0.27;
  const json t = family_tiling(g, width, fam);
  const CheckReport r = check_tiling(g.mesh, g.topology, t);
  require_all_pass(r);
  // Lines 2 chords apart horizontally, slope 1 chord over the height 1.
  const double perpendicular = 2 * g.du * std::cos(std::atan(g.du / 1.0));
  INFO(r.width.summary);
  CHECK(r.width_figures.worst_ratio <= 1.0);
  CHECK(r.width_figures.worst_ratio == Approx(perpendicular / width).margin(r.width_figures.tolerance / width));
  CHECK(r.geodesic_figures.max_straightness_deviation < 1e-9);
}

TEST_CASE("check: generators of a cylinder patch pass", "[check]") {
  Grid g = cylinder_patch(12, 10, 1.0);
  Family fam;
  fam.bottom = {1.5, 3.5, 5.5, 7.5, 9.5, 11.5};
  fam.top = fam.bottom;
  fam.source = 3;
  const double width = 2 * g.du;  // exactly the spacing
  const json t = family_tiling(g, width, fam);
  const CheckReport r = check_tiling(g.mesh, g.topology, t);
  require_all_pass(r);
  CHECK(r.width_figures.worst_ratio == Approx(1.0).margin(r.width_figures.tolerance / width));
}

TEST_CASE("check: curves fanning out of one boundary vertex", "[check]") {
  // Five lines from the bottom vertex (5, 0) to the top at x = 1, 3, 5, 7, 9 (cells of 0.1).
  // Every pair meets on the boundary (allowed); each curve's sides are told apart by the order
  // of the directions around the shared vertex, so no side falls back to the whole boundary.
  Grid g = flat_grid(10, 10, 100);
  Family fam;
  fam.bottom = {5, 5, 5, 5, 5};
  fam.top = {1, 3, 5, 7, 9};
  fam.source = 2;
  const double width = 0.4;
  const CheckReport r = check_tiling(g.mesh, g.topology, family_tiling(g, width, fam));
  require_all_pass(r);
  CHECK(r.crossing_figures.boundary_contacts == 10);
  CHECK(r.width_figures.sides_with_whole_boundary == 0);
  // The widest point: the outer lines against the side and bottom boundary, at
  // min(0.5 − 0.4 t, t) (t the height), largest at t = 5/14.
  CHECK(r.width_figures.worst_ratio == Approx((5.0 / 14) / width).margin(r.width_figures.tolerance / width));
}

TEST_CASE("check: a line spaced 1.5 δ fails the width check with ratio 1.5", "[check]") {
  FlatCase c;
  Family bad = c.fam;
  bad.bottom[3] = bad.top[3] = 5.5 + 1.5 * c.width / 0.1;  // 0.375 right of the source
  const json t = family_tiling(c.g, c.width, bad);
  const CheckReport r = check_tiling(c.g.mesh, c.g.topology, t);
  require_only_failure(r, "width");
  const auto& w = r.width_figures;
  CHECK(w.worst_ratio == Approx(1.5).margin(w.tolerance / c.width));
  CHECK_FALSE(w.worst_beyond_search);
  REQUIRE_FALSE(r.width.failures.empty());
  CHECK(r.width.failures.front().find("curve") != std::string::npos);
}

TEST_CASE("check: a kinked line fails the geodesic check by the kink angle", "[check]") {
  FlatCase c;
  std::vector<json> lines;
  const json t0 = family_tiling(c.g, c.width, c.fam, &lines);
  // The source runs straight up to the edge point (5.5, 5) and then turns by κ.
  const double kappa = 0.05;
  json kinked = trace(c.g, 5.5, 0, 5.5, 5);
  const json upper = trace(c.g, 5.5, 5, 5.5 + 5 * std::tan(kappa), 10);
  for (size_t i = 1; i < upper.size(); ++i) kinked.push_back(upper[i]);
  json t = t0;
  t["curves"][2]["segments"] = {kinked};
  // Keep the file's figures consistent with the new geometry: only the kink is wrong.
  const double len = polyline_length(kinked);
  t["curves"][2]["length"] = len;
  double sum = 0;
  for (auto& s : t["strips"]) {
    if (s["inner"] == 2) s["inner_length"] = len;
    sum += s["inner_length"].get<double>();
  }
  // Strip areas: the source's two strips change by the triangle the kink adds on its right.
  const double triangle = 0.5 * 0.5 * (0.5 * std::tan(kappa));
  for (auto& s : t["strips"]) {
    if (s["inner"] == 2 && s["outer"] == 1) s["area"] = s["area"].get<double>() + triangle;
    if (s["inner"] == 2 && s["outer"] == 3) s["area"] = s["area"].get<double>() - triangle;
    s["usage"] = s["area"].get<double>() / (c.width * s["inner_length"].get<double>());
  }
  t["material_usage"] = 1.0 / (c.width * sum);
  const CheckReport r = check_tiling(c.g.mesh, c.g.topology, t);
  require_only_failure(r, "geodesic");
  CHECK(r.geodesic_figures.max_straightness_deviation == Approx(kappa).epsilon(1e-9));
  CHECK(r.geodesic.failure_count == 1);
  CHECK(r.geodesic_figures.straightness_where.curve == 2);
}

TEST_CASE("check: two crossing lines fail the crossing check", "[check]") {
  FlatCase c;
  c.width = 0.4;  // wide enough that the crossing pair still meets the width bound
  SECTION("crossing inside a face") {
    Family bad = c.fam;
    bad.bottom[3] = 7.0 + 0.3;
    bad.top[3] = 8.5 + 0.3;
    bad.bottom[4] = 8.6 + 0.3;
    bad.top[4] = 7.1 + 0.3;
    const json t = family_tiling(c.g, c.width, bad);
    const CheckReport r = check_tiling(c.g.mesh, c.g.topology, t);
    require_only_failure(r, "crossings");
    CHECK(r.crossing_figures.crossings == 1);
    CHECK(r.crossings.failures.front().find("inside face") != std::string::npos);
  }
  SECTION("crossing exactly on an edge") {
    Family bad = c.fam;
    bad.bottom[3] = 7.0;
    bad.top[3] = 8.5;
    bad.bottom[4] = 8.5;
    bad.top[4] = 7.0;  // both cross y = 5 at x = 7.75
    const json t = family_tiling(c.g, c.width, bad);
    const CheckReport r = check_tiling(c.g.mesh, c.g.topology, t);
    require_only_failure(r, "crossings");
    CHECK(r.crossing_figures.crossings == 1);
    CHECK(r.crossings.failures.front().find("edge") != std::string::npos);
  }
}

TEST_CASE("check: an endpoint short of the boundary fails the structure check", "[check]") {
  FlatCase c;
  std::vector<json> lines;
  json t = family_tiling(c.g, c.width, c.fam, &lines);
  // Curve 0 (x = 0.15) now stops at the diagonal crossing (1.5, 9.5), 0.05 short of the top.
  json line = lines[0];
  line.erase(line.size() - 1);
  REQUIRE(line.back().contains("edge"));
  t["curves"][0]["segments"] = {line};
  const double len = polyline_length(line);
  t["curves"][0]["length"] = len;
  double sum = 0;
  for (auto& s : t["strips"]) {
    if (s["inner"] == 0) {
      s["inner_length"] = len;
      s["usage"] = s["area"].get<double>() / (c.width * len);
    }
    sum += s["inner_length"].get<double>();
  }
  t["material_usage"] = 1.0 / (c.width * sum);
  const CheckReport r = check_tiling(c.g.mesh, c.g.topology, t);
  require_only_failure(r, "structure");
  REQUIRE(r.structure.failure_count == 1);
  CHECK(r.structure.failures.front().find("curves[0].segments[0]") != std::string::npos);
  CHECK(r.structure.failures.front().find("0.05 from the mesh boundary") != std::string::npos);
}

TEST_CASE("check: a wrong usage figure fails the usage check", "[check]") {
  FlatCase c;
  json t = family_tiling(c.g, c.width, c.fam);
  t["material_usage"] = t["material_usage"].get<double>() * 1.01;
  const CheckReport r = check_tiling(c.g.mesh, c.g.topology, t);
  require_only_failure(r, "usage");
  CHECK(r.usage.failure_count == 1);
  CHECK(r.usage_figures.recomputed_usage == Approx(1.0 / (0.25 * 6)).epsilon(1e-12));
}

TEST_CASE("check: touching curves fail without severing", "[check]") {
  FlatCase c;
  c.width = 0.4;
  Family bad = c.fam;
  bad.bottom[3] = 7.0;
  bad.top[3] = 8.5;  // crosses y = 5 at x = 7.75 ...
  bad.bottom[4] = 8.5;
  bad.top[4] = 8.5;
  const json base = family_tiling(c.g, c.width, bad);
  json t = base;
  // ... where curve 4 is bent to touch it: (8.5, 0) → (7.75, 5) → (9, 10), then refused by
  // the geodesic check too; the crossing check must call it a touch, not a crossing.
  json touching = trace(c.g, 8.5, 0, 7.75, 5);
  const json upper = trace(c.g, 7.75, 5, 9, 10);
  for (size_t i = 1; i < upper.size(); ++i) touching.push_back(upper[i]);
  t["curves"][4]["segments"] = {touching};
  CheckOptions options;
  options.run_width = false;
  const CheckReport r = check_tiling(c.g.mesh, c.g.topology, t, options);
  CHECK_FALSE(r.crossings.passed);
  CHECK(r.crossing_figures.crossings == 0);
  CHECK(r.crossing_figures.touchings == 1);
  CHECK(r.crossings.failures.front().find("touch") != std::string::npos);
}

TEST_CASE("check: severed ends on another curve pass only with severing", "[check]") {
  FlatCase c;
  std::vector<json> lines;
  json base = family_tiling(c.g, c.width, c.fam, &lines);
  // Curve 3 becomes two segments: one from a point of the source inside a face (5.5, 3.25)
  // to the top at (9.5, 10) (where curve 4 ends too), one from the bottom (7.5, 0) to the
  // source's edge point (5.5, 2).
  const json upper = trace(c.g, 5.5, 3.25, 9.5, 10);
  const json lower = trace(c.g, 7.5, 0, 5.5, 2);
  REQUIRE(upper.front().contains("face"));
  REQUIRE(lower.back().contains("edge"));
  for (const bool severing : {true, false}) {
    json t = base;
    t["parameters"]["severing"] = severing;
    t["curves"][3]["segments"] = {upper, lower};
    const double len = polyline_length(upper) + polyline_length(lower);
    t["curves"][3]["length"] = len;
    double sum = 0;
    for (auto& s : t["strips"]) {
      if (s["inner"] == 3) {
        s["inner_length"] = len;
        s["usage"] = s["area"].get<double>() / (c.width * len);
      }
      sum += s["inner_length"].get<double>();
    }
    t["material_usage"] = 1.0 / (c.width * sum);
    CheckOptions options;
    options.run_width = false;
    const CheckReport r = check_tiling(c.g.mesh, c.g.topology, t, options);
    CHECK(r.geodesic.passed);
    CHECK(r.usage.passed);
    CHECK(r.crossing_figures.crossings == 0);
    CHECK(r.crossing_figures.touchings == 2);  // one inside a face, one at an edge point
    CHECK(r.crossing_figures.boundary_contacts == 1);
    if (severing) {
      CHECK(r.structure.passed);
      CHECK(r.crossings.passed);
    } else {
      CHECK_FALSE(r.structure.passed);
      CHECK(r.structure.failure_count == 3);  // two ends off the boundary, two polylines
      CHECK_FALSE(r.crossings.passed);
    }
  }
}

TEST_CASE("check: a curve passing a vertex closer than η is not a repeated point; a repeated one is", "[check]") {
  // On the unit grid (0.1 cells, η = 1e-9 of the diagonal ≈ 1.4e-9) the source runs from
  // (4.5 + ε, 0) to (5.5 + ε, 10) in cells, ε = 1e-10 cells: it passes vertex (5, 5) at about
  // 1e-11, crossing its vertical edge, its diagonal and its horizontal edge at three points of
  // three different edges within η of one another, as an exact curve may. They are three
  // points; the same edge point written twice is one.
  FlatCase c;
  const double eps = 1e-10;
  c.fam.bottom = {1.5, 3.5, 4.5 + eps, 7.5, 9.5};
  c.fam.top = {1.5, 3.5, 5.5 + eps, 7.5, 9.5};
  c.fam.extra = {};
  std::vector<json> lines;
  json t = family_tiling(c.g, c.width, c.fam, &lines);
  long near = 0;  // consecutive points of the source within η of each other
  for (size_t i = 1; i < lines[2].size(); ++i) {
    const auto a = lines[2][i - 1]["xyz"].get<std::array<double, 3>>(), b = lines[2][i]["xyz"].get<std::array<double, 3>>();
    if (std::hypot(a[0] - b[0], a[1] - b[1]) < 1e-9) ++near;
  }
  REQUIRE(near == 2);
  CheckOptions options;
  options.run_width = false;
  const CheckReport grazing = check_tiling(c.g.mesh, c.g.topology, t, options);
  CHECK(grazing.structure.passed);
  CHECK(grazing.geodesic.passed);
  // (The crossing check resolves contacts to η in the faces' planes: this curve, 1e-11 from
  // the vertex, meets it there and is reported touching itself. The structure check decides
  // by the file's own elements.)
  // The same edge point twice in a row.
  json& source = t["curves"][2]["segments"][0];
  size_t k = 1;
  while (!source[k].contains("edge")) ++k;
  source.insert(source.begin() + static_cast<long>(k), source[k]);
  const CheckReport repeated = check_tiling(c.g.mesh, c.g.topology, t, options);
  CHECK_FALSE(repeated.structure.passed);
  REQUIRE(repeated.structure.failures.size() == 1);
  CHECK(repeated.structure.failures[0].find("repeats the previous point") != std::string::npos);
}

TEST_CASE("check: a severed chain's joint is held to δ on both sides, with no allowance", "[check][severing]") {
  // A flat 10 × 10 grid of 0.05 cells, δ = 0.1 = 2 cells (coordinates below in cells). S runs
  // along y = 3.6, curve 5 below it along y = 1.8. Curve 1 is severed on S: S's part up to the
  // joint J = (6, 3.6), then a segment turning by α (tan(α/2) = 0.2) up to the right edge. The
  // region within δ of it ends, above J, at the corner C = (6 − 2·0.2, 3.6 + 2) where the two
  // segments' lines at distance δ meet, δ / cos(α/2) = 1.0198 δ from J. Curve 2 touches that
  // corner along the bisector (slope 0.2): every point of curve 2 is within δ of curve 1, but J
  // is 1.0198 δ from curve 2, which the width bound does not allow (docs/algorithm.md §14.1).
  // Curves 3 and 4 go on parallel to curve 2, 0.9 δ apart, the last one within δ of the top
  // edge. (A severed curve's sides count the whole mesh boundary: J lies 1.8 δ from it, so only
  // curve 2 can hold it.)
  const Grid g = flat_grid(10, 10, 50);
  const double width = 0.1, y0 = 3.6, tan_half = 0.2;
  const double tan_alpha = 2 * tan_half / (1 - tan_half * tan_half);
  const double step = 1.8 * std::sqrt(1 + tan_half * tan_half);  // 0.9 δ apart, vertically
  auto family = [&](double lift) {
    auto line = [&](double b) {  // y = b + 0.2 x, from x = 0 to the right or the top edge
      const double x1 = std::min(10.0, (10 - b) / tan_half);
      return trace(g, 0, b, x1, b + tan_half * x1);
    };
    const double b2 = y0 + 2 - tan_half * (6 - 2 * tan_half) + lift;
    std::vector<CurveSpec> curves = {
        {0, -1, 0, {trace(g, 0, y0, 10, y0)}},
        {1, 0, +1, {trace(g, 0, y0, 6, y0), trace(g, 6, y0, 10, y0 + 4 * tan_alpha)}},
        {2, 1, +1, {line(b2)}},
        {3, 2, +1, {line(b2 + step)}},
        {4, 3, +1, {line(b2 + 2 * step)}},
        {5, 0, -1, {trace(g, 0, 1.8, 10, 1.8)}}};
    // Areas are not what this test is about: the usage check is not asserted.
    std::vector<StripSpec> strips = {{0, 5, 0}, {5, -1, 0}, {0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 4, 0}, {4, -1, 0}};
    return tiling_json(g, width, curves, strips, true);
  };
  // Curve 2 on the corner: the joint fails, with its distance, 1.0198 δ (J is a sample: it
  // ends curve 1's first segment and starts its second).
  const CheckReport on_corner = check_tiling(g.mesh, g.topology, family(0));
  CHECK(on_corner.structure.passed);
  CHECK(on_corner.crossings.passed);
  CHECK(on_corner.geodesic.passed);
  CHECK_FALSE(on_corner.width.passed);
  CHECK(on_corner.width_figures.samples_at_joints == 1);
  CHECK(on_corner.width_figures.worst_ratio ==
        Approx(std::sqrt(1 + tan_half * tan_half))  // δ / cos(α/2), over δ
            .margin(on_corner.width_figures.tolerance / width));
  bool at_joint = false;
  for (const std::string& f : on_corner.width.failures) {
    INFO(f);
    at_joint = at_joint || (f.find("curve 1 outward") != std::string::npos && f.find("d/δ up to 1.01") != std::string::npos);
  }
  CHECK(at_joint);
  // The thesis' one-way figure (each curve to its source) is reported beside it, and holds.
  CHECK(on_corner.width_figures.one_way_worst_ratio < 1 + on_corner.width_figures.tolerance / width);
  // Curve 2 lowered by 0.08 cells: J is then 1.98 cells = 0.99 δ from it, and everything passes.
  const CheckReport lowered = check_tiling(g.mesh, g.topology, family(-0.08));
  INFO(lowered.width.summary);
  CHECK(lowered.width.passed);
  CHECK(lowered.width_figures.worst_ratio <= 1 + lowered.width_figures.tolerance / width);
}

TEST_CASE("check: the cone condition at a spherical vertex", "[check]") {
  // A 2 × 2 grid of 0.5 cells whose centre vertex (1, 1) is lifted: Θ < 2π there.
  Grid g;
  g.nx = g.ny = 2;
  g.du = g.dv = 0.5;
  g.position = [](int i, int j) {
    return std::array<double, 3>{0.5 * i, 0.5 * j, i == 1 && j == 1 ? 0.25 : 0.0};
  };
  g.build();
  auto vertex = [&](int i, int j) { return json{{"vertex", g.vid(i, j)}, {"xyz", g.P(i, j)}}; };
  auto tiling_of = [&](const json& line) {
    return tiling_json(g, 1.0, {{0, -1, 0, {line}}}, {{0, -1, 0.5}, {0, -1, 0.5}});
  };
  CheckOptions options;
  options.run_width = false;
  auto angle = [&](std::array<int, 2> p, std::array<int, 2> q) {
    const auto c = g.P(1, 1), a = g.P(p[0], p[1]), b = g.P(q[0], q[1]);
    double d = 0, na = 0, nb = 0;
    for (int k = 0; k < 3; ++k) {
      d += (a[k] - c[k]) * (b[k] - c[k]);
      na += (a[k] - c[k]) * (a[k] - c[k]);
      nb += (b[k] - c[k]) * (b[k] - c[k]);
    }
    return std::acos(d / std::sqrt(na * nb));
  };
  // The fan around the centre, counter-clockwise: (1,0), (2,1), (2,2), (1,2), (0,1), (0,0).
  const double theta = angle({1, 0}, {2, 1}) + angle({2, 1}, {2, 2}) + angle({2, 2}, {1, 2}) +
                       angle({1, 2}, {0, 1}) + angle({0, 1}, {0, 0}) + angle({0, 0}, {1, 0});
  REQUIRE(theta < 2 * std::numbers::pi);
  SECTION("through the apex with equal sides: allowed") {
    const CheckReport r = check_tiling(g.mesh, g.topology, tiling_of({vertex(0, 1), vertex(1, 1), vertex(2, 1)}), options);
    CHECK(r.geodesic.passed);
    CHECK(r.geodesic_figures.vertex_passages == 1);
    CHECK(r.geodesic_figures.max_cone_violation == 0);
  }
  SECTION("turning to the corner: one side exceeds π") {
    const CheckReport r = check_tiling(g.mesh, g.topology, tiling_of({vertex(0, 1), vertex(1, 1), vertex(2, 2)}), options);
    CHECK_FALSE(r.geodesic.passed);
    const double left = angle({2, 2}, {1, 2}) + angle({1, 2}, {0, 1});
    CHECK(r.geodesic_figures.max_cone_violation == Approx(theta - left - std::numbers::pi).epsilon(1e-9));
    CHECK(r.geodesic.failures.front().find("spherical") != std::string::npos);
  }
}

TEST_CASE("check: trees on ellipses, balls and the whole mesh give the same widths", "[check]") {
  // A curved, non-developable grid: z = 0.15 sin(πx) sin(πy) over the unit square. Distances
  // are not planar, and the lines below are not geodesics (only the width check matters here).
  Grid g;
  g.nx = g.ny = 12;
  g.du = g.dv = 1.0 / 12;
  g.position = [](int i, int j) {
    return std::array<double, 3>{i / 12.0, j / 12.0,
                                 0.15 * std::sin(std::numbers::pi * i / 12) * std::sin(std::numbers::pi * j / 12)};
  };
  g.build();
  Family fam;
  fam.bottom = {1.5, 4.25, 7, 9.5};
  fam.top = {2.5, 5.0, 7, 10.75};
  fam.source = 1;
  const json t = family_tiling(g, 0.24, fam);
  std::vector<CheckReport> reports;
  for (auto region : {CheckOptions::TreeRegion::ellipses, CheckOptions::TreeRegion::balls,
                      CheckOptions::TreeRegion::whole_mesh}) {
    CheckOptions options;
    options.tree_region = region;
    reports.push_back(check_tiling(g.mesh, g.topology, t, options));
  }
  INFO(reports[0].width.summary);
  CHECK_FALSE(reports[0].width.passed);  // the bump widens the middle strips beyond δ
  CHECK(reports[0].width_figures.worst_ratio > 1.0);
  for (size_t k = 1; k < reports.size(); ++k) {
    INFO(reports[k].width.summary);
    CHECK(reports[k].width_figures.worst_ratio == Approx(reports[0].width_figures.worst_ratio).epsilon(1e-12));
    CHECK(reports[k].width.failures == reports[0].width.failures);
  }
}

TEST_CASE("check: malformed tilings are refused with the JSON path", "[check]") {
  FlatCase c;
  const json good = family_tiling(c.g, c.width, c.fam);
  auto message = [&](const json& t) {
    try {
      (void)check_tiling(c.g.mesh, c.g.topology, t);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  json t = good;
  t["curves"][3]["segments"][0][7]["edge"] = {4, 9};
  CHECK(message(t) == "curves[3].segments[0][7]: edge (4, 9) is not an edge of the mesh");
  t = good;
  t["curves"][1].erase("side");
  CHECK(message(t) == "curves[1]: missing field \"side\"");
  t = good;
  t["curves"][0]["segments"][0][0]["vertex"] = 5000;
  t["curves"][0]["segments"][0][0].erase("edge");
  CHECK(message(t).find("curves[0].segments[0][0].vertex: vertex 5000 is out of range") == 0);
  t = good;
  t["parameters"]["width"] = "wide";
  CHECK(message(t).find("parameters.width: expected a number") == 0);
  t = good;
  t["strips"][0]["inner"] = 42;
  CHECK(message(t) == "strips[0].inner: no curve has id 42");
  t = good;
  t["mesh"]["faces"] = 12;
  CHECK(message(t).find("mesh.faces: the tiling was made for a mesh with 12 faces") == 0);
  t = good;
  t["format"] = "something.else";
  CHECK(message(t).find("format:") == 0);
  // A tiling of another mesh of the same size (one vertex moved) names both checksums.
  const std::string own = mesh_checksum(c.g.mesh, c.g.topology);
  RawMesh moved = c.g.mesh;
  moved.points[0][2] = *parse_decimal("0.001");
  const std::string other = mesh_checksum(moved, c.g.topology);
  REQUIRE(other != own);
  t = good;
  t["mesh"]["checksum"] = other;
  CHECK(message(t) == "mesh.checksum: the tiling was made for the mesh with checksum " + other +
                          "; this mesh has checksum " + own + " (another mesh, or this one edited)");
  t["mesh"]["checksum"] = "fnv1a64:12";
  CHECK(message(t).find("mesh.checksum: expected a string") == 0);
  // A file from before the checksum existed is checked, with a warning naming this mesh's.
  t = good;
  t["mesh"].erase("checksum");
  const CheckReport r = check_tiling(c.g.mesh, c.g.topology, t);
  REQUIRE(r.warnings.size() == 1);
  CHECK(r.warnings[0].find("no mesh.checksum") != std::string::npos);
  CHECK(r.warnings[0].find(own) != std::string::npos);
  CHECK(check_tiling(c.g.mesh, c.g.topology, good).warnings.empty());
}

TEST_CASE("check: the command's exit codes, failure lines and report", "[check]") {
  FlatCase c;
  const auto dir = std::filesystem::temp_directory_path() / "straightstrip_test_check";
  std::filesystem::create_directories(dir);
  const std::string mesh_path = (dir / "grid.off").string();
  write_off_file(c.g.mesh, mesh_path);
  const std::string good_path = (dir / "good.json").string(), bad_path = (dir / "bad.json").string();
  const std::string report_path = (dir / "report.json").string();
  json t = family_tiling(c.g, c.width, c.fam);
  std::ofstream(good_path) << t.dump();
  t["material_usage"] = 0.5;
  std::ofstream(bad_path) << t.dump();

  std::ostringstream out, err;
  CHECK(run_check_command(mesh_path, good_path, report_path, out, err) == 0);
  CHECK(err.str().empty());
  CHECK(out.str().find("width: PASS") != std::string::npos);
  const json report = json::parse(std::ifstream(report_path));
  CHECK(report["passed"] == true);
  CHECK(report["checks"]["width"]["figures"]["worst_ratio"].get<double>() == Approx(0.8).margin(0.05));

  std::ostringstream out1, err1;
  CHECK(run_check_command(mesh_path, bad_path, "", out1, err1) == 1);
  CHECK(out1.str().find("usage: material_usage is 0.5") == 0);
  CHECK(out1.str().find("usage: FAIL") != std::string::npos);

  std::ostringstream out2, err2;
  CHECK(run_check_command(mesh_path, (dir / "missing.json").string(), "", out2, err2) == 2);
  CHECK(err2.str().find("straightstrip: error: ") == 0);
  std::ofstream(dir / "garbage.json") << "{ not json";
  std::ostringstream out3, err3;
  CHECK(run_check_command(mesh_path, (dir / "garbage.json").string(), "", out3, err3) == 2);
  CHECK(err3.str().find("straightstrip: error: ") == 0);
  std::ostringstream out4, err4;
  CHECK(run_check_command((dir / "nothing.off").string(), good_path, "", out4, err4) == 2);
  CHECK(err4.str().find("straightstrip: error: ") == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("check: a 20K-face flat tiling is checked quickly", "[check]") {
  // 100 × 100 cells of 0.01 (20,000 faces), δ = 0.05, twenty lines exactly δ apart.
  Grid g = flat_grid(100, 100, 10);
  Family fam;
  for (int k = 0; k < 20; ++k) fam.bottom.push_back(2.5 + 5 * k);
  fam.top = fam.bottom;
  fam.source = 10;
  const json t = family_tiling(g, 0.05, fam);
  const CheckReport r = check_tiling(g.mesh, g.topology, t);
  require_all_pass(r);
  CHECK(r.width_figures.worst_ratio == Approx(1.0).margin(r.width_figures.tolerance / 0.05));
}
