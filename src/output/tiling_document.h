// The documents the commands write (docs/format.md): the tiling file of `tile` (thesis
// 3.2-3.4: curves, strips, material usage), the same shape holding only the source geodesic
// for `walk` (thesis 3.1), and `bound`'s file of one side's upper bound U (thesis 3.2, ch. 4),
// with the polylines and width profiles drawn beside them. The command and the tests that
// check tilings in-process build them here, so both hand `check` the same file.
#pragma once

#include "kernel/degeneracy.h"
#include "kernel/input_number.h"
#include "kernel/kernel.h"
#include "mesh/mesh.h"
#include "output/tiling_json.h"
#include "output/width_profile_svg.h"
#include "tiling/tiling.h"
#include "upper_bound/upper_bound.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace straightstrip {

// What every document's "mesh" and "parameters" say of the user's input.
struct RunInput {
  std::string mesh_file;
  std::array<InputNumber, 3> point, direction;
};

// Polylines for write_polylines_obj, each with its object name.
struct NamedPolylines {
  std::vector<std::vector<std::array<double, 3>>> lines;
  std::vector<std::string> names;
};

// The "degeneracies" list (docs/format.md, degeneracies; docs/algorithm.md §8).
nlohmann::json degeneracies_json(const DegeneracyLog& log);

// The counters every command reports in "stats": degenerate events, and how hard the exact
// kernel had to work (signs its double filter could not decide, settled by MPFR intervals,
// and of those the exact zeros proved by CORE). This process's counts, less
// `counted_in_sides` (work already in the sides' counts that `stats` holds), are added to what
// `stats` holds of them.
template <Kernel K>
void add_run_stats(nlohmann::json& stats, const DegeneracyLog& log,
                   const std::array<long, 3>& counted_in_sides = {0, 0, 0});

// `walk`'s file: the source geodesic as the tiling file's only curve, no strips.
template <Kernel K>
nlohmann::json walk_document(const Mesh<K>& mesh, const RunInput& input, const SourceGeodesic<K>& walk,
                             const DegeneracyLog& log, double seconds);

// What `bound` computed on one side, and how long each stage took.
template <Kernel K>
struct BoundRun {
  int side = 1;
  InputNumber width;
  const SourceGeodesic<K>& walk;
  const WindowStats& windows;
  const UpperBound<K>& bound;
  double seconds = 0, seconds_walk = 0, seconds_windows = 0, seconds_upper_bound = 0;
};

// `bound`'s file ("straightstrip.bound.v1"): U's points by component, its convex corners with
// their cones, and the windows' and U's counters.
template <Kernel K>
nlohmann::json bound_document(const Mesh<K>& mesh, const RunInput& input, const BoundRun<K>& run,
                              const DegeneracyLog& log);
// S, then U's components, for the OBJ beside it.
template <Kernel K>
NamedPolylines bound_polylines(const SourceGeodesic<K>& walk, const UpperBound<K>& bound);

// The tiling file without "stats" and "degeneracies": format, mesh, parameters, curves, strips
// and material usage, which is all that `check` measures.
template <Kernel K>
nlohmann::json tiling_document(const Mesh<K>& mesh, const RunInput& input, const InputNumber& width, bool severing,
                               const SourceGeodesic<K>& walk, const Tiling<K>& tiling);
// A partial tiling file (docs/format.md §2, `tile --keep-partial`): tiling_document of the
// curves and strips made before side `side` stopped, with "complete": false, "material_usage"
// null and "failure": the class, the message, the side, the curve (its id in `tiling`) beyond
// which no next curve was found, and that curve's U (points as `bound` writes them).
template <Kernel K>
nlohmann::json partial_tiling_document(const Mesh<K>& mesh, const RunInput& input, const InputNumber& width,
                                       bool severing, const SourceGeodesic<K>& walk, const Tiling<K>& tiling,
                                       int side, int curve, const SideFailure<K>& failure);
// Its "stats" (the tiling's, then add_run_stats with `counted_in_sides`: the exact kernel's
// counts this process made inside the sides, which the sides' stats hold already) and
// "degeneracies".
template <Kernel K>
void add_tiling_stats(nlohmann::json& doc, const Tiling<K>& tiling, const DegeneracyLog& log, double seconds,
                      const std::array<long, 3>& counted_in_sides);
// The curves for the OBJ beside it, and the strips' width profiles for the SVG.
template <Kernel K>
NamedPolylines tiling_polylines(const Tiling<K>& tiling);
template <Kernel K>
std::vector<StripProfile> strip_profiles(const Tiling<K>& tiling);

}  // namespace straightstrip
