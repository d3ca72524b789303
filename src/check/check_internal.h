// Internals of the tiling verifier: its own mesh geometry, the tiling file as read,
// and the five checks (docs/algorithm.md §1, §6, §14; thesis Fig. 3.1). Independent of the
// construction path on purpose: plain double geometry, written for checking only.
#pragma once

#include "check/check.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace straightstrip::check_detail {

// ---------------------------------------------------------------------------------------
// Tolerances, each named once (every one is relative to the mesh or to δ, never absolute).

// Positions: a point of the file is given by double data (edge parameter t, barycentric
// coordinates, xyz), which a careful writer gets right to about 1e-15 of the mesh size and a
// writer that chains constructions (unfoldings along a window) loses a few more digits of.
// 1e-9 of the bounding-box diagonal is far above both and far below any feature the checks
// measure (δ, edge lengths of any sensible mesh): points closer than this are the same point.
inline constexpr double kPositionTolerance = 1e-9;

// Angles: double evaluation of an angle between two directions (atan2 of exact-ish vectors)
// and of a total vertex angle (a sum of at most a few dozen corner angles) errs by ~1e-15 rad.
// The floor is 1e-9 rad; on top of it each angle gets the uncertainty of its directions,
// position tolerance / segment length per end, so that short segments are judged fairly.
inline constexpr double kAngleTolerance = 1e-9;

// Barycentric coordinates of a `face` point must sum to 1 and be ≥ 0 up to this much, the
// same relative precision as positions.
inline constexpr double kBarycentricTolerance = 1e-9;

// Usage: lengths and areas are sums of double terms (relative error ~1e-15 per term, a
// few thousand terms); the file's own figures have similar error. 1e-6 relative is far above
// rounding and far below any difference in usage worth reporting (a millionth of the figure).
inline constexpr double kUsageRelativeTolerance = 1e-6;

// Samples handed to CGAL's shortest-path oracle are moved strictly inside a face (docs/algorithm.md §14:
// points exactly on an edge or vertex were sometimes rooted wrongly) until every barycentric
// coordinate is at least this. The largest resulting displacement ν is measured and enters
// the width tolerance (4ν), so the value only has to be small against δ and large against
// double rounding of barycentric coordinates.
inline constexpr double kNudgeBarycentric = 1e-6;

// ---------------------------------------------------------------------------------------
struct V3 {
  double x = 0, y = 0, z = 0;
  friend V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
};
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(V3 a) { return std::sqrt(dot(a, a)); }
inline double distance(V3 a, V3 b) { return norm(a - b); }
// The unsigned angle between two non-zero vectors, in [0, π].
inline double angle_between(V3 a, V3 b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }
inline std::array<double, 3> to_array(V3 a) { return {a.x, a.y, a.z}; }

struct P2 {
  double x = 0, y = 0;
};

using Bary = std::array<double, 3>;

// The mesh as the checker sees it: double positions and its own derived tables, computed
// from Topology::faces and Topology::twin only.
struct CheckMesh {
  std::vector<V3> P;
  std::vector<std::array<int, 3>> F;
  std::vector<int> twin;
  std::vector<int> out_halfedge;     // per vertex; the outgoing boundary one if any
  std::vector<char> boundary_vertex;
  std::vector<int> loop;             // boundary halfedges in loop order (interior on the left)
  std::vector<int> loop_index;       // per halfedge: its index in `loop`, −1 if interior
  std::vector<double> corner_angle;  // per halfedge h: the angle of face(h) at source(h)
  std::vector<double> total_angle;   // per vertex Θ(v)
  std::vector<double> face_area;
  double area = 0;
  double diagonal = 0;               // bounding-box diagonal: the scale of positions
  double eta = 0;                    // kPositionTolerance · diagonal
  std::string checksum;              // mesh_checksum.h, which a tiling's mesh.checksum must equal
  std::unordered_map<std::uint64_t, int> halfedge_of;  // directed (a, b) → halfedge

  int num_vertices() const { return static_cast<int>(P.size()); }
  int num_faces() const { return static_cast<int>(F.size()); }
  static int face_of(int h) { return h / 3; }
  static int next(int h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }
  static int prev(int h) { return 3 * (h / 3) + (h % 3 + 2) % 3; }
  int source(int h) const { return F[h / 3][h % 3]; }
  int target(int h) const { return F[h / 3][(h % 3 + 1) % 3]; }
  int halfedge(int a, int b) const;  // −1 if a→b is not a halfedge
  bool is_edge(int a, int b) const { return halfedge(a, b) >= 0 || halfedge(b, a) >= 0; }
  bool is_boundary_edge(int a, int b) const;
  int corner(int f, int v) const;    // 0..2, or −1 if v is not a vertex of f
  // Faces around v in counter-clockwise order, as outgoing halfedges; for a boundary vertex
  // the fan starts at the outgoing boundary halfedge.
  std::vector<int> fan(int v) const;
  V3 point(int f, const Bary& b) const {
    return b[0] * P[F[f][0]] + b[1] * P[F[f][1]] + b[2] * P[F[f][2]];
  }
};

CheckMesh make_check_mesh(const RawMesh& mesh, const Topology& topology);

struct TPoint;
// Two faces at an interior edge (a, b) laid into one plane: a at the origin, b on +x, the
// face holding the halfedge a→b above (y > 0), the other below.
struct Unfolded {
  bool ok = false;  // false for a boundary edge
  int f_left = -1, f_right = -1;
  P2 corner[2][3];  // 2D corners of the two faces, in their corner order
};
Unfolded unfold_edge(const CheckMesh& mesh, int a, int b);
// A point of the file in face f (one of the two) in the unfolding's plane.
P2 unfolded_point(const CheckMesh& mesh, const Unfolded& u, const TPoint& p, int f);
// Face f laid into the plane: corner 0 at the origin, corner 1 on +x, corner 2 above.
std::array<P2, 3> face_frame(const CheckMesh& mesh, int f);
// Angular position of q around vertex v (0 ≤ φ ≤ Θ(v)), counter-clockwise from the fan's
// first halfedge, for q in face f (a face of v).
double fan_angle(const CheckMesh& mesh, int v, int f, V3 q);

// ---------------------------------------------------------------------------------------
// The tiling file, as read (tiling_reader.cpp).
struct TPoint {
  enum class Kind { vertex, edge, face } kind = Kind::vertex;
  int v = -1;              // vertex
  int a = -1, b = -1;      // edge, as written
  double t = 0;            // edge
  int f = -1;              // face
  Bary bary{0, 0, 0};      // face, as written
  V3 xyz;                  // as written
  V3 pos;                  // recomputed from the mesh
  std::vector<int> faces;  // the faces that contain the point
  bool on_boundary = false;
};

struct TPolyline {
  std::vector<TPoint> points;
  std::vector<double> arclength;  // recomputed, per point (from pos)
  double length = 0;
};

struct TCurve {
  long id = 0;
  bool has_parent = false;
  long parent_id = -1;
  int parent = -1;  // index into Tiling::curves, −1 for the source
  int side = 0;
  std::vector<TPolyline> polylines;
  bool has_length = false;
  double file_length = 0;
  double length = 0;  // recomputed
};

struct TStrip {
  int inner = -1;  // index into Tiling::curves
  int outer = -1;  // −1 for the boundary
  long inner_id = -1, outer_id = -1;
  bool has_area = false, has_inner_length = false, has_usage = false;
  double area = 0, inner_length = 0, usage = 0;
  int side = 0;  // `side` when present (partial files: which side of the source a last strip is on)
};

struct Tiling {
  // false for a curve file (e.g. from `walk`): width null and no strips. The structure and
  // geodesic checks still apply; width and usage have nothing to measure.
  bool has_width = true;
  double width = 0;
  bool severing = false;
  // "complete": false (tile --keep-partial): the curves and strips before a side stopped. Each
  // is checked; a side of a curve that no strip of the file closes has no neighbours yet and
  // is not measured, and the strips need not cover the mesh (docs/algorithm.md §14).
  bool partial = false;
  std::string failure;  // the partial file's failure class and message, for the report
  std::vector<TCurve> curves;
  std::vector<TStrip> strips;
  double material_usage = 0;
  bool has_mesh_area = false;
  double mesh_area = 0;
  bool has_checksum = false;  // files written before mesh.checksum existed have none
};

// Reads `tiling` (docs/format.md v1) against `mesh`; throws InputError naming the JSON path.
Tiling read_tiling(const CheckMesh& mesh, const nlohmann::json& tiling);

// "curves[3].segments[0][7]" — how failures name a point.
std::string point_path(int curve, int polyline, long point);
std::string xyz_text(V3 p);

// Faces shared by two points of the file (usually one; two along an edge).
std::vector<int> common_faces(const TPoint& p, const TPoint& q);
// Barycentric coordinates of a point with respect to a face that contains it.
Bary bary_in_face(const CheckMesh& mesh, const TPoint& p, int f);

// Collects failures of one check: keeps the count, lists the first few.
struct FailureLog {
  CheckReport::Check& check;
  int max_listed;
  void add(const std::string& line) {
    check.passed = false;
    ++check.failure_count;
    if (static_cast<long>(check.failures.size()) < max_listed) check.failures.push_back(line);
  }
};

// The checks (each fills its part of the report).
void check_structure(const CheckMesh& mesh, const Tiling& tiling, CheckReport& report,
                     const CheckOptions& options);
void check_geodesic(const CheckMesh& mesh, const Tiling& tiling, CheckReport& report,
                    const CheckOptions& options);
void check_crossings(const CheckMesh& mesh, const Tiling& tiling, CheckReport& report,
                     const CheckOptions& options);
void check_width(const CheckMesh& mesh, const Tiling& tiling, CheckReport& report,
                 const CheckOptions& options);
void check_usage(const CheckMesh& mesh, const Tiling& tiling, CheckReport& report,
                 const CheckOptions& options);

}  // namespace straightstrip::check_detail
