// `straightstrip check`: an independent verifier for any tiling file.
//
// Checks a tiling file (docs/format.md) against its mesh without trusting the code that made it:
// it shares nothing with the construction path beyond mesh loading (raw_mesh.h,
// topology.h). The five checks and what they measure:
//   1. structure — point shapes, `xyz` against the exact point, consecutive points on a
//      common face, polylines ending on the boundary (or, severed, on another curve);
//   2. geodesic  — every polyline is a quasi-geodesic (docs/algorithm.md §1): straightness at
//      edge crossings (unfolded) and the cone condition at interior vertices, in radians;
//   3. crossings — no two curves cross, no curve crosses itself; touching only with severing;
//   4. width     — every point of every curve within δ of the neighbouring curve or the
//      boundary on each side (docs/algorithm.md §14.1, thesis Fig. 3.1), distances from CGAL's
//      Surface_mesh_shortest_path (docs/algorithm.md §14), never from the construction's windows;
//   5. usage     — material usage recomputed from the geometry (docs/algorithm.md §6).
#pragma once

#include "mesh/raw_mesh.h"
#include "mesh/topology.h"

#include <nlohmann/json.hpp>

#include <array>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace straightstrip {

struct CheckOptions {
  // Width check (4): each curve is sampled at arclength spacing at most
  // `sample_spacing · δ`; the neighbours (curves and boundary) at `neighbour_spacing · δ`.
  // The stated tolerance of the width figure follows from these two and the nudge
  // (see check_width.cpp and CheckReport::WidthFigures::tolerance).
  double sample_spacing = 1.0 / 20.0;
  double neighbour_spacing = 1.0 / 100.0;
  // Distances are resolved exactly up to `search_radius · δ`; beyond it a sample only
  // reports "farther than search_radius · δ" (and fails).
  double search_radius = 3.0;
  // The faces each shortest-path tree is built on (check_width.cpp). All three give the same
  // distances; the default is the fastest, the others are references for tests.
  enum class TreeRegion { ellipses, balls, whole_mesh };
  TreeRegion tree_region = TreeRegion::ellipses;
  // At most this many failure lines are listed per check (the count is always exact).
  int max_failures_listed = 50;
  // Turns checks off (tests of one check on a large file, or a quick structural pass).
  bool run_width = true;
  // Load the mesh as `walk --triangulate` did, so face ids match a tiling made that way.
  bool triangulate_polygons = false;
  // Repair the mesh first (mesh/repair.h), as `tile --repair` did.
  bool repair = false;
};

struct CheckReport {
  struct Check {
    std::string name;                   // "structure", "geodesic", ...
    bool passed = true;
    long failure_count = 0;             // every failure, listed or not
    std::vector<std::string> failures;  // one line each: what and where
    std::string summary;                // one line with the figure(s)
    bool skipped = false;
    explicit Check(std::string check_name = {}) : name(std::move(check_name)) {}
  };
  Check structure{"structure"}, geodesic{"geodesic"}, crossings{"crossings"}, width{"width"},
      usage{"usage"};
  // Remarks that decide nothing, e.g. a file without `mesh.checksum` (written before it existed),
  // checked against the mesh given without proof that it is the one it was made on.
  std::vector<std::string> warnings;

  struct Where {  // a place on a curve, for the worst figures
    long curve = -1;          // the curve's id in the file
    int polyline = -1;        // index into its `segments`
    long point = -1;          // index of the polyline point (geodesic figures)
    double arclength = 0;     // along the polyline (width figure)
    std::array<double, 3> xyz{0, 0, 0};
  };

  struct StructureFigures {
    long curves = 0, polylines = 0, points = 0;
    double max_xyz_error = 0;  // largest |xyz − point recomputed from the mesh|
    double position_tolerance = 0;
  } structure_figures;

  struct GeodesicFigures {
    long edge_crossings = 0, vertex_passages = 0, face_points = 0;
    double max_straightness_deviation = 0;  // radians; 0 for straight in the unfolding
    Where straightness_where;
    double max_cone_violation = 0;          // radians outside the admissible cone (§1)
    Where cone_where;
    double angle_tolerance = 0;             // the floor of the per-point tolerance
  } geodesic_figures;

  struct CrossingFigures {
    long pieces = 0;           // polyline pieces (segments inside one face) examined
    long crossings = 0;        // transversal crossings (always a failure)
    long touchings = 0;        // contacts in the interior (a failure unless severing)
    long boundary_contacts = 0;  // curves meeting on the mesh boundary (allowed)
  } crossing_figures;

  struct WidthFigures {
    double width = 0;            // δ from the file
    double worst_ratio = 0;      // max over samples and sides of d/δ
    bool worst_beyond_search = false;  // the worst is only known to exceed search radius
    Where worst_where;
    int worst_side = 0;          // −1 / +1 (file convention); 0 if undetermined
    std::string worst_neighbour; // "curve 3" or "boundary"
    double sample_spacing = 0;   // h (absolute)
    double neighbour_spacing = 0;// h_N (absolute)
    double nudge = 0;            // largest displacement used to move samples into faces
    double tolerance = 0;        // |reported worst d − true sup d| ≤ tolerance, see .cpp
    long samples = 0, trees = 0, queries = 0;
    long samples_refined = 0;    // measured again at the finest neighbour spacing (.cpp)
    double refined_spacing = 0;  // that spacing (absolute)
    long samples_at_joints = 0;  // severed curves: joints, each sampled and held to δ
    double worst_joint_ratio = 0;    // max d/δ at those joints, over both sides
    double one_way_worst_ratio = 0;  // max d/δ from each curve to its source only (the
                                     // thesis' one-way statement, reported beside worst_ratio)
    long sides_with_whole_boundary = 0;  // sides whose boundary part could not be
                                         // delimited (severed curves): whole boundary used
  } width_figures;

  struct UsageFigures {
    double mesh_area = 0;             // recomputed
    double file_mesh_area = -1;       // `mesh.area`, −1 if absent
    double inner_length_sum = 0;      // Σ_strips recomputed length(inner)
    double recomputed_usage = 0;      // area / (δ · Σ inner length)
    double file_usage = 0;            // `material_usage`
    double strip_area_sum = 0;        // Σ `strips[].area` (should be the mesh area)
    double relative_tolerance = 0;
  } usage_figures;

  // A partial tiling ("complete": false, tile --keep-partial): what it holds is checked, and the
  // report says so first, with the file's failure class and message.
  bool partial = false;
  std::string failure;

  bool passed() const {
    return structure.passed && geodesic.passed && crossings.passed && width.passed &&
           usage.passed;
  }
  std::vector<const Check*> checks() const {
    return {&structure, &geodesic, &crossings, &width, &usage};
  }
};

// Runs the five checks. Throws InputError when the tiling does not follow docs/format.md well
// enough to be checked at all (missing fields, wrong types, ids out of range, an edge that
// is not an edge of the mesh, a mesh of another size), naming the JSON path:
// "curves[3].segments[0][7]: edge (4, 9) is not an edge of the mesh".
CheckReport check_tiling(const RawMesh& mesh, const Topology& topology,
                         const nlohmann::json& tiling, const CheckOptions& options = {});

nlohmann::json to_json(const CheckReport& report);

// The command `straightstrip check MESH TILING.json [--json report.json]`. Writes every
// failure as one line, then one summary line per check, to `out`; returns 0 when every check
// passes, 1 when any fails, 2 when the mesh or tiling cannot be read (one line on `err`
// starting "straightstrip: error: "). An empty `report_json_path` writes no report.
int run_check_command(const std::string& mesh_path, const std::string& tiling_path,
                      const std::string& report_json_path, std::ostream& out, std::ostream& err,
                      const CheckOptions& options = {});

}  // namespace straightstrip
