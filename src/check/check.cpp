// `straightstrip check`: the structure, geodesic (docs/algorithm.md §1) and usage
// (docs/algorithm.md §6) checks, the report, and the command. The crossing and width checks
// (thesis Fig. 3.1) live in check_crossings.cpp and check_width.cpp.
#include "check/check.h"

#include "check/check_internal.h"
#include "mesh/repair.h"
#include "output/atomic_file.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <ostream>
#include <sstream>

namespace straightstrip {
namespace check_detail {
namespace {

constexpr double kPi = std::numbers::pi;

std::string fmt(const char* format, auto... args) {
  char buf[640];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

double point_segment_distance(V3 p, V3 a, V3 b) {
  const V3 ab = b - a;
  const double len2 = dot(ab, ab);
  const double u = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return distance(p, a + u * ab);
}

bool relative_mismatch(double a, double b, double tolerance) {
  return std::fabs(a - b) > tolerance * std::max(std::fabs(a), std::fabs(b));
}

std::string point_name(const TPoint& p) {
  switch (p.kind) {
    case TPoint::Kind::vertex: return "vertex " + std::to_string(p.v);
    case TPoint::Kind::edge:
      return fmt("edge (%d, %d) at t = %.9g", p.a, p.b, p.t);
    case TPoint::Kind::face: return "face " + std::to_string(p.f);
  }
  return "";
}

}  // namespace

// ---------------------------------------------------------------------------------------
// 1. Structure (docs/format.md).
void check_structure(const CheckMesh& mesh, const Tiling& tiling, CheckReport& report,
                     const CheckOptions& options) {
  FailureLog log{report.structure, options.max_failures_listed};
  auto& fig = report.structure_figures;
  fig.position_tolerance = mesh.eta;
  fig.curves = static_cast<long>(tiling.curves.size());
  if (tiling.curves.empty()) log.add("structure: the file has no curves");

  // Pieces (consecutive point pairs) by face, for "this end lies on another curve".
  struct PieceRef {
    int curve, polyline;
    size_t index;
  };
  std::vector<std::vector<PieceRef>> pieces(mesh.num_faces());
  for (size_t c = 0; c < tiling.curves.size(); ++c)
    for (size_t k = 0; k < tiling.curves[c].polylines.size(); ++k) {
      const auto& pts = tiling.curves[c].polylines[k].points;
      for (size_t i = 0; i + 1 < pts.size(); ++i)
        for (int f : common_faces(pts[i], pts[i + 1]))
          pieces[f].push_back({static_cast<int>(c), static_cast<int>(k), i});
    }
  auto on_another_polyline = [&](int c, int k, const TPoint& p) {
    for (int f : p.faces)
      for (const PieceRef& r : pieces[f]) {
        if (r.curve == c && r.polyline == k) continue;
        const auto& pts = tiling.curves[r.curve].polylines[r.polyline].points;
        if (point_segment_distance(p.pos, pts[r.index].pos, pts[r.index + 1].pos) <= mesh.eta)
          return true;
      }
    return false;
  };
  // One location as the crossing check counts them (check_crossings.cpp): the same vertex,
  // or points of one edge or one face within η. Points on different mesh elements are
  // different points however near (an exact curve may pass a vertex closer than η, crossing
  // its edges at distinct parameters that the file resolves).
  auto same_location = [&](const TPoint& a, const TPoint& b) {
    if (a.kind != b.kind) return false;
    switch (a.kind) {
      case TPoint::Kind::vertex: return a.v == b.v;
      case TPoint::Kind::edge:
        return std::minmax(a.a, a.b) == std::minmax(b.a, b.b) && distance(a.pos, b.pos) <= mesh.eta;
      case TPoint::Kind::face: return a.f == b.f && distance(a.pos, b.pos) <= mesh.eta;
    }
    return false;
  };
  auto boundary_distance = [&](V3 p) {
    double best = std::numeric_limits<double>::infinity();
    for (int h : mesh.loop)
      best = std::min(best, point_segment_distance(p, mesh.P[mesh.source(h)], mesh.P[mesh.target(h)]));
    return best;
  };

  for (size_t c = 0; c < tiling.curves.size(); ++c) {
    const TCurve& curve = tiling.curves[c];
    const std::string cp = "curves[" + std::to_string(c) + "]";
    if (curve.polylines.empty()) log.add("structure: " + cp + " has no segments");
    if (curve.polylines.size() > 1 && !tiling.severing)
      log.add(fmt("structure: %s (curve %ld) has %zu polylines but parameters.severing is off",
                  cp.c_str(), curve.id, curve.polylines.size()));
    for (size_t k = 0; k < curve.polylines.size(); ++k) {
      ++fig.polylines;
      const auto& pts = curve.polylines[k].points;
      const std::string kp = cp + ".segments[" + std::to_string(k) + "]";
      if (pts.size() < 2) {
        log.add("structure: " + kp + " has " + std::to_string(pts.size()) +
                " point(s); a polyline needs two");
        fig.points += static_cast<long>(pts.size());
        continue;
      }
      for (size_t i = 0; i < pts.size(); ++i) {
        ++fig.points;
        const TPoint& p = pts[i];
        const std::string where = point_path(static_cast<int>(c), static_cast<int>(k),
                                             static_cast<long>(i)) + " " + xyz_text(p.pos);
        if (p.kind == TPoint::Kind::edge && !(p.t > 0 && p.t < 1))
          log.add(fmt("structure: %s: edge parameter t = %.17g is not inside (0, 1)", where.c_str(), p.t));
        if (p.kind == TPoint::Kind::face) {
          const double sum = p.bary[0] + p.bary[1] + p.bary[2];
          const double lo = std::min({p.bary[0], p.bary[1], p.bary[2]});
          if (std::fabs(sum - 1) > kBarycentricTolerance || lo < -kBarycentricTolerance)
            log.add(fmt("structure: %s: barycentric coordinates (%.9g, %.9g, %.9g) are not a point of "
                        "face %d (they must be ≥ 0 and sum to 1)",
                        where.c_str(), p.bary[0], p.bary[1], p.bary[2], p.f));
        }
        const double err = distance(p.xyz, p.pos);
        fig.max_xyz_error = std::max(fig.max_xyz_error, err);
        if (err > mesh.eta)
          log.add(fmt("structure: %s: xyz %s is %.3g away from the point the mesh gives for %s",
                      where.c_str(), xyz_text(p.xyz).c_str(), err, point_name(p).c_str()));
        if (i > 0) {
          if (common_faces(pts[i - 1], p).empty())
            log.add(fmt("structure: %s: points %zu (%s) and %zu (%s) share no face", kp.c_str(), i - 1,
                        point_name(pts[i - 1]).c_str(), i, point_name(p).c_str()));
          else if (same_location(pts[i - 1], p))
            log.add(fmt("structure: %s: repeats the previous point", where.c_str()));
        }
        const bool end = i == 0 || i + 1 == pts.size();
        if (!end && p.on_boundary)
          log.add(fmt("structure: %s: an interior point of the polyline is on the mesh boundary (%s); "
                      "a curve ends there",
                      where.c_str(), point_name(p).c_str()));
        if (end && !p.on_boundary) {
          const bool severed_end = tiling.severing && on_another_polyline(static_cast<int>(c),
                                                                          static_cast<int>(k), p);
          if (!severed_end)
            log.add(fmt("structure: %s: the polyline ends at %s, %.6g from the mesh boundary%s",
                        where.c_str(), point_name(p).c_str(), boundary_distance(p.pos),
                        tiling.severing ? " and not on another curve" : " (severing is off)"));
        }
      }
    }
  }

  // The curve tree: one source (parent null, side 0), children on ±1, sides inherited.
  int sources = 0;
  for (size_t c = 0; c < tiling.curves.size(); ++c) {
    const TCurve& curve = tiling.curves[c];
    const std::string cp = "curves[" + std::to_string(c) + "]";
    if (curve.parent < 0) {
      ++sources;
      if (curve.side != 0) log.add("structure: " + cp + ": the source curve (parent null) must have side 0");
      continue;
    }
    if (curve.side == 0) log.add("structure: " + cp + ": a curve with a parent must have side -1 or +1");
    const TCurve& parent = tiling.curves[curve.parent];
    if (parent.side != 0 && parent.side != curve.side)
      log.add(fmt("structure: %s: side %d differs from its parent curve %ld's side %d", cp.c_str(),
                  curve.side, parent.id, parent.side));
    int p = curve.parent;
    size_t steps = 0;
    while (p >= 0 && steps <= tiling.curves.size()) {
      p = tiling.curves[p].parent;
      ++steps;
    }
    if (p >= 0) log.add("structure: " + cp + ": the parent chain loops");
  }
  if (!tiling.curves.empty() && sources != 1)
    log.add(fmt("structure: %d curves have parent null; a tiling has one source", sources));

  // Strips (docs/algorithm.md §6): each curve is the inner curve of one strip, the source of two;
  // the outer curve is a child of the inner one.
  std::vector<int> inner_count(tiling.curves.size(), 0);
  for (size_t s = 0; s < tiling.strips.size(); ++s) {
    const TStrip& strip = tiling.strips[s];
    ++inner_count[strip.inner];
    if (strip.outer >= 0 && tiling.curves[strip.outer].parent != strip.inner)
      log.add(fmt("structure: strips[%zu]: outer curve %ld is not a child of inner curve %ld", s,
                  strip.outer_id, strip.inner_id));
  }
  for (size_t c = 0; c < tiling.curves.size() && tiling.has_width; ++c) {
    const int expected = tiling.curves[c].parent < 0 ? 2 : 1;
    // A partial file holds the strips made before a side stopped: at most the expected ones.
    if (tiling.partial ? inner_count[c] > expected : inner_count[c] != expected)
      log.add(fmt("structure: curve %ld is the inner curve of %d strips (expected %d)",
                  tiling.curves[c].id, inner_count[c], expected));
  }
  report.structure.summary =
      fmt("%ld curves, %ld polylines, %ld points; max |xyz − point| = %.3g (tolerance %.3g)",
          fig.curves, fig.polylines, fig.points, fig.max_xyz_error, fig.position_tolerance);
}

// ---------------------------------------------------------------------------------------
// 2. Quasi-geodesics (docs/algorithm.md §1).
namespace {

double turn_angle(P2 in, P2 out) {
  return std::fabs(std::atan2(in.x * out.y - in.y * out.x, in.x * out.x + in.y * out.y));
}

}  // namespace

double fan_angle(const CheckMesh& mesh, int v, int f, V3 q) {
  double phi = 0;
  for (int h : mesh.fan(v)) {
    if (CheckMesh::face_of(h) == f)
      return phi + angle_between(mesh.P[mesh.target(h)] - mesh.P[v], q - mesh.P[v]);
    phi += mesh.corner_angle[h];
  }
  return phi;
}

void check_geodesic(const CheckMesh& mesh, const Tiling& tiling, CheckReport& report,
                    const CheckOptions& options) {
  FailureLog log{report.geodesic, options.max_failures_listed};
  auto& fig = report.geodesic_figures;
  fig.angle_tolerance = kAngleTolerance;
  for (size_t c = 0; c < tiling.curves.size(); ++c) {
    const TCurve& curve = tiling.curves[c];
    for (size_t k = 0; k < curve.polylines.size(); ++k) {
      const auto& pts = curve.polylines[k].points;
      for (size_t i = 1; i + 1 < pts.size(); ++i) {
        const TPoint &q = pts[i - 1], &p = pts[i], &r = pts[i + 1];
        if (p.on_boundary) continue;  // a structure failure already
        const std::vector<int> fin = common_faces(q, p), fout = common_faces(p, r);
        if (fin.empty() || fout.empty()) continue;  // a structure failure already
        const double len_in = distance(q.pos, p.pos), len_out = distance(p.pos, r.pos);
        if (!(len_in > mesh.eta) || !(len_out > mesh.eta)) continue;  // repeated point
        // Each direction is uncertain by 2η / length (both of its ends by η).
        const double tolerance = kAngleTolerance + 2 * mesh.eta * (1 / len_in + 1 / len_out);
        const CheckReport::Where where{curve.id, static_cast<int>(k), static_cast<long>(i), 0,
                                       to_array(p.pos)};
        const std::string name = point_path(static_cast<int>(c), static_cast<int>(k),
                                            static_cast<long>(i)) + " " + xyz_text(p.pos);
        if (p.kind == TPoint::Kind::vertex) {
          ++fig.vertex_passages;
          const double theta = mesh.total_angle[p.v];
          const double phi_q = fan_angle(mesh, p.v, fin.front(), q.pos);
          const double phi_r = fan_angle(mesh, p.v, fout.front(), r.pos);
          double left = std::fmod(phi_q - phi_r, theta);
          if (left < 0) left += theta;
          const double right = theta - left;
          const double violation = theta >= 2 * kPi
                                       ? std::max(0.0, kPi - std::min(left, right))
                                       : std::max(0.0, std::max(left, right) - kPi);
          if (violation > fig.max_cone_violation) {
            fig.max_cone_violation = violation;
            fig.cone_where = where;
          }
          if (violation > tolerance)
            log.add(fmt("geodesic: %s: at vertex %d (%s, Θ = %.9g) θl = %.9g, θr = %.9g: %.3g rad "
                        "outside the admissible cone (tolerance %.2g)",
                        name.c_str(), p.v, theta > 2 * kPi ? "saddle" : theta < 2 * kPi ? "spherical" : "flat",
                        theta, left, right, violation, tolerance));
          continue;
        }
        double deviation = 0;
        std::string at;
        if (p.kind == TPoint::Kind::edge) {
          ++fig.edge_crossings;
          const Unfolded u = unfold_edge(mesh, p.a, p.b);
          if (!u.ok) continue;
          const P2 q2 = unfolded_point(mesh, u, q, fin.front());
          const P2 p2 = unfolded_point(mesh, u, p, fin.front());
          const P2 r2 = unfolded_point(mesh, u, r, fout.front());
          deviation = turn_angle({p2.x - q2.x, p2.y - q2.y}, {r2.x - p2.x, r2.y - p2.y});
          at = fmt("crossing edge (%d, %d)", p.a, p.b);
        } else {
          ++fig.face_points;
          deviation = angle_between(p.pos - q.pos, r.pos - p.pos);
          at = fmt("inside face %d", p.f);
        }
        if (deviation > fig.max_straightness_deviation) {
          fig.max_straightness_deviation = deviation;
          fig.straightness_where = where;
        }
        if (deviation > tolerance)
          log.add(fmt("geodesic: %s: bends by %.6g rad %s (straight in the unfolding is 0; "
                      "tolerance %.2g)",
                      name.c_str(), deviation, at.c_str(), tolerance));
      }
    }
  }
  auto at = [](const CheckReport::Where& w) {
    return w.curve < 0 ? std::string("nowhere")
                       : fmt("curve %ld segments[%d][%ld]", w.curve, w.polyline, w.point);
  };
  report.geodesic.summary =
      fmt("max straightness deviation %.3g rad (%s) over %ld edge crossings and %ld face points; "
          "max cone violation %.3g rad (%s) over %ld vertex passages; a point passes within "
          "%.0e rad + 2η/length of each adjacent segment (η = %.2g)",
          fig.max_straightness_deviation, at(fig.straightness_where).c_str(), fig.edge_crossings,
          fig.face_points, fig.max_cone_violation, at(fig.cone_where).c_str(), fig.vertex_passages,
          kAngleTolerance, mesh.eta);
}

// ---------------------------------------------------------------------------------------
// 5. Material usage (docs/algorithm.md §6).
void check_usage(const CheckMesh& mesh, const Tiling& tiling, CheckReport& report,
                 const CheckOptions& options) {
  FailureLog log{report.usage, options.max_failures_listed};
  auto& fig = report.usage_figures;
  fig.relative_tolerance = kUsageRelativeTolerance;
  fig.mesh_area = mesh.area;
  fig.file_usage = tiling.material_usage;
  if (tiling.has_mesh_area) {
    fig.file_mesh_area = tiling.mesh_area;
    if (relative_mismatch(tiling.mesh_area, mesh.area, kUsageRelativeTolerance))
      log.add(fmt("usage: mesh.area is %.12g but the mesh's area is %.12g", tiling.mesh_area, mesh.area));
  }
  for (size_t c = 0; c < tiling.curves.size(); ++c) {
    const TCurve& curve = tiling.curves[c];
    if (curve.has_length && relative_mismatch(curve.file_length, curve.length, kUsageRelativeTolerance))
      log.add(fmt("usage: curves[%zu].length is %.12g but the polyline measures %.12g", c,
                  curve.file_length, curve.length));
  }
  bool all_areas = !tiling.strips.empty();
  for (size_t s = 0; s < tiling.strips.size(); ++s) {
    const TStrip& strip = tiling.strips[s];
    const double length = tiling.curves[strip.inner].length;
    fig.inner_length_sum += length;
    if (strip.has_inner_length && relative_mismatch(strip.inner_length, length, kUsageRelativeTolerance))
      log.add(fmt("usage: strips[%zu].inner_length is %.12g but inner curve %ld measures %.12g", s,
                  strip.inner_length, strip.inner_id, length));
    if (strip.has_area) {
      fig.strip_area_sum += strip.area;
      if (strip.has_usage && length > 0) {
        const double usage = strip.area / (tiling.width * length);
        if (relative_mismatch(strip.usage, usage, kUsageRelativeTolerance))
          log.add(fmt("usage: strips[%zu].usage is %.12g but area / (δ · inner length) = %.12g", s,
                      strip.usage, usage));
      }
    } else {
      all_areas = false;
    }
  }
  if (tiling.partial) {  // its strips cover part of the mesh, and it has no material usage
    report.usage.summary = fmt("partial tiling: %zu strips' inner lengths and usages checked (Σ area %.9g of the "
                               "mesh's %.9g; no material usage)",
                               tiling.strips.size(), fig.strip_area_sum, mesh.area);
    return;
  }
  if (all_areas && relative_mismatch(fig.strip_area_sum, mesh.area, kUsageRelativeTolerance))
    log.add(fmt("usage: the strips' areas sum to %.12g but the mesh's area is %.12g (strips partition "
                "the mesh)",
                fig.strip_area_sum, mesh.area));
  if (!all_areas) fig.strip_area_sum = -1;
  fig.recomputed_usage = fig.inner_length_sum > 0 ? mesh.area / (tiling.width * fig.inner_length_sum) : 0;
  if (relative_mismatch(fig.recomputed_usage, tiling.material_usage, kUsageRelativeTolerance))
    log.add(fmt("usage: material_usage is %.12g but area(M) / (δ · Σ inner length) = %.12g / (%.9g · %.12g) "
                "= %.12g",
                tiling.material_usage, mesh.area, tiling.width, fig.inner_length_sum, fig.recomputed_usage));
  report.usage.summary =
      fmt("material usage recomputed %.9g, file %.9g (area(M) = %.9g, Σ inner length = %.9g, δ = %.6g; "
          "relative tolerance %.0e)",
          fig.recomputed_usage, tiling.material_usage, mesh.area, fig.inner_length_sum, tiling.width,
          kUsageRelativeTolerance);
}

}  // namespace check_detail

// ---------------------------------------------------------------------------------------
namespace {

// The first segment longer than the mesh's bounding-box diagonal (plus η): straight in one
// face, a segment on the mesh is never longer. Empty when there is none.
std::string segment_off_the_mesh(const check_detail::CheckMesh& m, const check_detail::Tiling& tiling) {
  for (size_t c = 0; c < tiling.curves.size(); ++c) {
    const auto& polylines = tiling.curves[c].polylines;
    for (size_t k = 0; k < polylines.size(); ++k) {
      const auto& s = polylines[k].arclength;
      for (size_t i = 1; i < s.size(); ++i)
        if (!(s[i] - s[i - 1] <= m.diagonal + m.eta))
          return check_detail::point_path(static_cast<int>(c), static_cast<int>(k), static_cast<long>(i)) +
                 ": the segment to it is " + std::to_string(s[i] - s[i - 1]) +
                 " long, longer than the mesh's bounding-box diagonal " + std::to_string(m.diagonal);
    }
  }
  return "";
}

}  // namespace

CheckReport check_tiling(const RawMesh& mesh, const Topology& topology, const nlohmann::json& tiling_json,
                         const CheckOptions& options) {
  using namespace check_detail;
  const CheckMesh m = make_check_mesh(mesh, topology);
  const Tiling tiling = read_tiling(m, tiling_json);
  CheckReport report;
  report.partial = tiling.partial;
  report.failure = tiling.failure;
  if (!tiling.has_checksum)
    report.warnings.push_back("the tiling has no mesh.checksum (a file from before it existed): it is checked "
                              "against this mesh (checksum " + m.checksum + ") without proof that it was made on it");
  check_structure(m, tiling, report, options);
  check_geodesic(m, tiling, report, options);
  check_crossings(m, tiling, report, options);
  if (!tiling.has_width) {
    for (CheckReport::Check* c : {&report.width, &report.usage}) {
      c->skipped = true;
      c->summary = "not applicable: a curve file (width null, no strips)";
    }
    return report;
  }
  if (const std::string off = segment_off_the_mesh(m, tiling); !off.empty()) {
    // The width check samples every curve at spacing h, so a segment that cannot lie on the mesh
    // makes both its figure meaningless and its cost unbounded (a fuzzed t of 8e6: 5e8 samples).
    report.width.passed = false;
    report.width.failure_count = 1;
    report.width.failures.push_back("width: " + off);
    report.width.summary = "not measured: a segment leaves the mesh (see structure)";
  } else if (options.run_width) {
    check_width(m, tiling, report, options);
  } else {
    report.width.skipped = true;
    report.width.summary = "skipped";
  }
  check_usage(m, tiling, report, options);
  return report;
}

namespace {

nlohmann::json where_json(const CheckReport::Where& w) {
  return {{"curve", w.curve}, {"polyline", w.polyline}, {"point", w.point},
          {"arclength", w.arclength}, {"xyz", w.xyz}};
}

nlohmann::json check_json(const CheckReport::Check& c) {
  return {{"passed", c.passed},         {"skipped", c.skipped}, {"failure_count", c.failure_count},
          {"failures", c.failures},     {"summary", c.summary}};
}

}  // namespace

nlohmann::json to_json(const CheckReport& r) {
  nlohmann::json j;
  j["format"] = "straightstrip.check.v1";
  j["passed"] = r.passed();
  if (r.partial) j["partial"] = true;
  j["warnings"] = r.warnings;
  auto& checks = j["checks"];
  checks["structure"] = check_json(r.structure);
  checks["structure"]["figures"] = {{"curves", r.structure_figures.curves},
                                    {"polylines", r.structure_figures.polylines},
                                    {"points", r.structure_figures.points},
                                    {"max_xyz_error", r.structure_figures.max_xyz_error},
                                    {"position_tolerance", r.structure_figures.position_tolerance}};
  const auto& g = r.geodesic_figures;
  checks["geodesic"] = check_json(r.geodesic);
  checks["geodesic"]["figures"] = {{"edge_crossings", g.edge_crossings},
                                   {"vertex_passages", g.vertex_passages},
                                   {"face_points", g.face_points},
                                   {"max_straightness_deviation", g.max_straightness_deviation},
                                   {"straightness_where", where_json(g.straightness_where)},
                                   {"max_cone_violation", g.max_cone_violation},
                                   {"cone_where", where_json(g.cone_where)},
                                   {"angle_tolerance", g.angle_tolerance}};
  const auto& x = r.crossing_figures;
  checks["crossings"] = check_json(r.crossings);
  checks["crossings"]["figures"] = {{"pieces", x.pieces},
                                    {"crossings", x.crossings},
                                    {"touchings", x.touchings},
                                    {"boundary_contacts", x.boundary_contacts}};
  const auto& w = r.width_figures;
  checks["width"] = check_json(r.width);
  checks["width"]["figures"] = {{"width", w.width},
                                {"worst_ratio", w.worst_ratio},
                                {"worst_beyond_search", w.worst_beyond_search},
                                {"worst_where", where_json(w.worst_where)},
                                {"worst_side", w.worst_side},
                                {"worst_neighbour", w.worst_neighbour},
                                {"sample_spacing", w.sample_spacing},
                                {"neighbour_spacing", w.neighbour_spacing},
                                {"nudge", w.nudge},
                                {"tolerance", w.tolerance},
                                {"samples", w.samples},
                                {"trees", w.trees},
                                {"queries", w.queries},
                                {"sides_with_whole_boundary", w.sides_with_whole_boundary},
                                {"samples_at_joints", w.samples_at_joints},
                                {"worst_joint_ratio", w.worst_joint_ratio},
                                {"one_way_worst_ratio", w.one_way_worst_ratio}};
  const auto& u = r.usage_figures;
  checks["usage"] = check_json(r.usage);
  checks["usage"]["figures"] = {{"mesh_area", u.mesh_area},
                                {"file_mesh_area", u.file_mesh_area},
                                {"inner_length_sum", u.inner_length_sum},
                                {"recomputed_usage", u.recomputed_usage},
                                {"file_usage", u.file_usage},
                                {"strip_area_sum", u.strip_area_sum},
                                {"relative_tolerance", u.relative_tolerance}};
  return j;
}

int run_check_command(const std::string& mesh_path, const std::string& tiling_path,
                      const std::string& report_json_path, std::ostream& out, std::ostream& err,
                      const CheckOptions& options) {
  RawMesh mesh;
  Topology topology;
  try {
    mesh = read_mesh(mesh_path);
    if (options.repair) mesh = repair_mesh_reporting(mesh, err);
    ValidationOptions validation;
    validation.triangulate_polygons = options.triangulate_polygons;
    topology = build_disk_topology_suggesting_repair(mesh, validation);
  } catch (const std::exception& e) {
    err << "straightstrip: error: " << e.what() << "\n";
    return 2;
  }
  nlohmann::json tiling;
  {
    std::ifstream in(tiling_path, std::ios::binary);
    if (!in) {
      err << "straightstrip: error: cannot open tiling file " << tiling_path << "\n";
      return 2;
    }
    try {
      tiling = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      err << "straightstrip: error: " << tiling_path << ": not a JSON document (" << e.what() << ")\n";
      return 2;
    }
  }
  CheckReport report;
  try {
    report = check_tiling(mesh, topology, tiling, options);
  } catch (const InputError& e) {
    err << "straightstrip: error: " << tiling_path << ": " << e.what() << "\n";
    return 2;
  }
  if (report.partial)
    out << "partial: the file is a partial tiling (\"complete\": false), checked as far as it goes"
        << (report.failure.empty() ? std::string() : "; it stopped with " + report.failure) << "\n";
  for (const std::string& w : report.warnings) err << "straightstrip: warning: " << w << "\n";
  for (const CheckReport::Check* c : report.checks()) {
    for (const std::string& line : c->failures) out << line << "\n";
    const long unlisted = c->failure_count - static_cast<long>(c->failures.size());
    if (unlisted > 0) out << c->name << ": ... and " << unlisted << " more failures\n";
  }
  for (const CheckReport::Check* c : report.checks())
    out << c->name << ": " << (c->skipped ? "SKIPPED" : c->passed ? "PASS" : "FAIL") << " — "
        << c->summary << "\n";
  if (!report_json_path.empty()) {
    try {
      write_file_atomically(report_json_path, to_json(report).dump(2) + "\n");
    } catch (const FileWriteError&) {
      err << "straightstrip: error: cannot write report " << report_json_path << "\n";
      return 2;
    }
  }
  return report.passed() ? 0 : 1;
}

}  // namespace straightstrip
