// The command's documents (docs/format.md) for the source geodesic (thesis 3.1), one side's
// upper bound (thesis 3.2, ch. 4) and the tiling (thesis 3.2-3.4).
#include "output/tiling_document.h"

#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"

#include <cmath>
#include <map>

namespace straightstrip {
namespace {

nlohmann::json triple_json(const std::array<InputNumber, 3>& p) {
  return nlohmann::json::array({p[0].nearest, p[1].nearest, p[2].nearest});
}

}  // namespace

nlohmann::json degeneracies_json(const DegeneracyLog& log) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : log.events()) {
    out.push_back({{"kind", std::string(to_string(e.kind))},
                   {"vertices", e.vertices},
                   {"faces", e.faces},
                   {"decision", e.decision}});
  }
  return out;
}

template <Kernel K>
void add_run_stats(nlohmann::json& stats, const DegeneracyLog& log, const std::array<long, 3>& counted_in_sides) {
  std::map<std::string, long> by_kind;
  for (const auto& e : log.events()) ++by_kind[std::string(to_string(e.kind))];
  stats["degenerate_events"] = log.size();
  stats["degenerate_events_by_kind"] = by_kind;
  const std::array<long, 3> here = K::is_exact ? std::array<long, 3>{ExactReal::refined_signs(),
                                                                     ExactReal::field_zeros(), ExactReal::core_signs()}
                                               : std::array<long, 3>{0, 0, 0};
  int k = 0;
  for (const char* key : {"exact_refined_signs", "exact_field_zeros", "exact_core_signs"}) {
    const long held = stats.contains(key) ? stats[key].get<long>() : 0;
    stats[key] = held + (here[k] - counted_in_sides[k]);
    ++k;
  }
}

template <Kernel K>
nlohmann::json walk_document(const Mesh<K>& mesh, const RunInput& input, const SourceGeodesic<K>& walk,
                             const DegeneracyLog& log, double seconds) {
  const auto& user = walk.curve.points[walk.user_index];
  nlohmann::json stats = {{"seconds", seconds}};
  WalkStats::fields([&](const char* name, auto member) { stats[name] = walk.stats.*member; });
  nlohmann::json doc = {
      {"format", kTilingFormat},
      {"mesh", mesh_json(mesh, input.mesh_file)},
      {"parameters",
       {{"width", nullptr},
        {"point", triple_json(input.point)},
        {"direction", triple_json(input.direction)},
        {"kernel", std::string(K::name)},
        {"severing", false},
        {"snapped_point", point_json(mesh, user)},
        {"snap_distance", walk.snap_distance},
        {"tangent", walk.direction}}},
      {"curves", nlohmann::json::array({curve_json(mesh, 0, nullptr, 0, walk.curve)})},
      {"strips", nlohmann::json::array()},
      {"material_usage", nullptr},
      {"stats", stats},
      {"degeneracies", degeneracies_json(log)}};
  add_run_stats<K>(doc["stats"], log);
  return doc;
}

namespace {

// U's points in order, all components one after another, each with its component and
// completion flag (docs/format.md §4).
template <Kernel K>
nlohmann::json upper_bound_json(const Mesh<K>& mesh, const std::vector<std::vector<UpperBoundPoint<K>>>& polylines) {
  nlohmann::json upper = nlohmann::json::array();
  for (size_t c = 0; c < polylines.size(); ++c) {
    for (const auto& p : polylines[c]) {
      nlohmann::json j = point_json(mesh, p.point);
      j["component"] = c;
      j["completion"] = p.completion;
      upper.push_back(std::move(j));
    }
  }
  return upper;
}

}  // namespace

template <Kernel K>
nlohmann::json bound_document(const Mesh<K>& mesh, const RunInput& input, const BoundRun<K>& run,
                              const DegeneracyLog& log) {
  const UpperBound<K>& bound = run.bound;
  const nlohmann::json upper = upper_bound_json(mesh, bound.polylines);
  nlohmann::json corners = nlohmann::json::array();
  auto unit = [](const Vec3<K>& v) {
    auto d = v.to_double();
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    return nlohmann::json::array({d[0] / n, d[1] / n, d[2] / n});
  };
  for (const auto& c : bound.convex_corners) {
    corners.push_back({{"point", point_json(mesh, c.point)},
                       {"component", c.component},
                       {"index", c.index},
                       {"cone", nlohmann::json::array({unit(c.incoming), unit(c.outgoing)})},
                       {"cone_angle", c.cone_angle}});
  }
  const nlohmann::json degeneracies = degeneracies_json(log);
  const WindowStats& w = run.windows;
  nlohmann::json doc = {
      {"format", "straightstrip.bound.v1"},
      {"mesh", mesh_json(mesh, input.mesh_file)},
      {"parameters",
       {{"width", run.width.nearest},
        {"point", triple_json(input.point)},
        {"direction", triple_json(input.direction)},
        {"side", run.side},
        {"kernel", std::string(K::name)}}},
      {"source", curve_json(mesh, 0, nullptr, 0, run.walk.curve)},
      {"status", bound.status == UpperBoundStatus::found ? "found" : "reaches_boundary_everywhere"},
      {"upper_bound", upper},
      {"convex_corners", corners},
      {"stats",
       {{"seconds", run.seconds},
        {"seconds_walk", run.seconds_walk},
        {"seconds_windows", run.seconds_windows},
        {"seconds_upper_bound", run.seconds_upper_bound},
        {"windows", w.windows_created},
        {"splits", w.splits},
        {"spherical_splits", w.spherical_splits},
        {"pseudo_sources", w.pseudo_sources},
        {"faces_visited", w.faces_visited},
        {"peak_windows", w.peak_windows},
        {"peak_window_bytes", w.peak_windows * sizeof(Window<K>)},
        {"upper_bound_pieces", bound.stats.pieces},
        {"upper_bound_chords", bound.stats.chords},
        {"upper_bound_envelope_switches", bound.stats.envelope_switches},
        {"upper_bound_completion_points", bound.stats.completion_points},
        {"upper_bound_components", bound.components.size()},
        {"upper_bound_gaps", bound.stats.gaps},
        {"convex_corners", bound.convex_corners.size()}}},
      {"degeneracies", degeneracies}};
  add_run_stats<K>(doc["stats"], log);
  return doc;
}

template <Kernel K>
NamedPolylines bound_polylines(const SourceGeodesic<K>& walk, const UpperBound<K>& bound) {
  NamedPolylines out{{polyline_xyz(walk.curve)}, {"source_geodesic"}};
  for (size_t c = 0; c < bound.polylines.size(); ++c) {
    std::vector<std::array<double, 3>> line;
    for (const auto& p : bound.polylines[c]) line.push_back(p.point.xyz.to_double());
    out.lines.push_back(std::move(line));
    out.names.push_back("upper_bound_" + std::to_string(c));
  }
  return out;
}

template <Kernel K>
nlohmann::json tiling_document(const Mesh<K>& mesh, const RunInput& input, const InputNumber& width, bool severing,
                               const SourceGeodesic<K>& walk, const Tiling<K>& tiling) {
  return {{"format", kTilingFormat},
          {"mesh", mesh_json(mesh, input.mesh_file)},
          {"parameters",
           {{"width", width.nearest},
            {"point", triple_json(input.point)},
            {"direction", triple_json(input.direction)},
            {"kernel", std::string(K::name)},
            {"severing", severing},
            {"snapped_point", point_json(mesh, walk.curve.points[walk.user_index])},
            {"snap_distance", walk.snap_distance}}},
          {"curves", tiling_curves_json(mesh, tiling)},
          {"strips", tiling_strips_json(tiling.strips)},
          {"material_usage", tiling.material_usage}};
}

template <Kernel K>
nlohmann::json partial_tiling_document(const Mesh<K>& mesh, const RunInput& input, const InputNumber& width,
                                       bool severing, const SourceGeodesic<K>& walk, const Tiling<K>& tiling,
                                       int side, int curve, const SideFailure<K>& failure) {
  nlohmann::json doc = tiling_document(mesh, input, width, severing, walk, tiling);
  doc["complete"] = false;
  doc["material_usage"] = nullptr;
  doc["failure"] = {{"class", failure.failure_class},
                    {"message", failure.message},
                    {"side", side},
                    {"curve", curve},
                    {"upper_bound", upper_bound_json(mesh, failure.upper_bound)}};
  return doc;
}

template <Kernel K>
void add_tiling_stats(nlohmann::json& doc, const Tiling<K>& tiling, const DegeneracyLog& log, double seconds,
                      const std::array<long, 3>& counted_in_sides) {
  // "seconds" is the whole run's; the sides' own time (over all their runs) is beside it.
  nlohmann::json stats = {{"seconds", seconds}, {"strips", tiling.strips.size()}};
  TilingStats::fields([&](const std::string& name, auto member) {
    stats[name == "seconds" ? "seconds_tiling_sides" : name] = tiling.stats.*member;
  });
  doc["stats"] = std::move(stats);
  doc["degeneracies"] = degeneracies_json(log);
  add_run_stats<K>(doc["stats"], log, counted_in_sides);
}

template <Kernel K>
NamedPolylines tiling_polylines(const Tiling<K>& tiling) {
  NamedPolylines out;
  for (const auto& c : tiling.curves) {
    out.lines.push_back(polyline_xyz(c.curve));
    out.names.push_back("curve_" + std::to_string(c.id));
  }
  return out;
}

template <Kernel K>
std::vector<StripProfile> strip_profiles(const Tiling<K>& tiling) {
  std::vector<StripProfile> out;
  for (const auto& s : tiling.strips) out.push_back({s.inner, s.outer, s.inner_length, s.usage, s.width_profile});
  return out;
}

#define STRAIGHTSTRIP_INSTANTIATE_DOCUMENTS(K)                                                                     \
  template void add_run_stats<K>(nlohmann::json&, const DegeneracyLog&, const std::array<long, 3>&);             \
  template nlohmann::json walk_document<K>(const Mesh<K>&, const RunInput&, const SourceGeodesic<K>&,            \
                                           const DegeneracyLog&, double);                                       \
  template nlohmann::json bound_document<K>(const Mesh<K>&, const RunInput&, const BoundRun<K>&,                 \
                                            const DegeneracyLog&);                                              \
  template NamedPolylines bound_polylines<K>(const SourceGeodesic<K>&, const UpperBound<K>&);                    \
  template nlohmann::json tiling_document<K>(const Mesh<K>&, const RunInput&, const InputNumber&, bool,          \
                                             const SourceGeodesic<K>&, const Tiling<K>&);                       \
  template void add_tiling_stats<K>(nlohmann::json&, const Tiling<K>&, const DegeneracyLog&, double,             \
                                    const std::array<long, 3>&);                                                \
  template nlohmann::json partial_tiling_document<K>(const Mesh<K>&, const RunInput&, const InputNumber&, bool,  \
                                                     const SourceGeodesic<K>&, const Tiling<K>&, int, int,      \
                                                     const SideFailure<K>&);                                    \
  template NamedPolylines tiling_polylines<K>(const Tiling<K>&);                                                 \
  template std::vector<StripProfile> strip_profiles<K>(const Tiling<K>&);
STRAIGHTSTRIP_INSTANTIATE_DOCUMENTS(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_DOCUMENTS(ExactKernel)

}  // namespace straightstrip
