// Cutting the mesh along the curves and labelling the pieces by strip (strip_faces.h).
// Faces are cut in barycentric coordinates (b1, b2): an affine image of the face that keeps
// its orientation, so sides (left of a curve), insides and area ratios are the face's own.
#include "output/sheets/strip_faces.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace straightstrip {
namespace {

using B2 = std::array<double, 2>;
using Polygon = std::vector<B2>;

// Points of the file on a face's edge, or on a run split along already, are there up to the
// rounding of their barycentric coordinates (1e-16 on the tilings here).
constexpr double kOnBoundary = 1e-9;
// The offset, in barycentric units, of the point beside a run that says which piece lies on
// which side of it: far above kOnBoundary, far below any piece's size.
constexpr double kBeside = 1e-6;

double cross(const B2& o, const B2& a, const B2& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

double segment_distance(const B2& p, const B2& a, const B2& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

double polygon_area(const Polygon& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) a += cross({0, 0}, p[i], p[(i + 1) % p.size()]);
  return a / 2;
}

bool on_boundary(const Polygon& poly, const B2& q) {
  for (size_t i = 0; i < poly.size(); ++i)
    if (segment_distance(q, poly[i], poly[(i + 1) % poly.size()]) <= kOnBoundary) return true;
  return false;
}

bool strictly_inside(const Polygon& poly, const B2& q) {
  if (on_boundary(poly, q)) return false;
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i][1] > q[1]) != (poly[j][1] > q[1]) &&
        q[0] < poly[j][0] + (q[1] - poly[j][1]) * (poly[i][0] - poly[j][0]) / (poly[i][1] - poly[j][1]))
      in = !in;
  return in;
}

// The index of q among poly's corners, inserting it on the edge it lies on; −1 if off the boundary.
int corner_at(Polygon& poly, const B2& q) {
  int best = -1;
  double best_d = kOnBoundary;
  for (size_t i = 0; i < poly.size(); ++i) {
    const double d = segment_distance(q, poly[i], poly[(i + 1) % poly.size()]);
    if (d <= best_d) best_d = d, best = static_cast<int>(i);
  }
  if (best < 0) return -1;
  const size_t next = (best + 1) % poly.size();
  if (std::hypot(q[0] - poly[best][0], q[1] - poly[best][1]) <= kOnBoundary) return best;
  if (std::hypot(q[0] - poly[next][0], q[1] - poly[next][1]) <= kOnBoundary) return static_cast<int>(next);
  poly.insert(poly.begin() + best + 1, q);
  return best + 1;
}

// A curve's passage through one face: consecutive points of one polyline in that face.
struct Run {
  int face = -1, curve = -1;
  std::vector<B2> points;
};

// Splits `poly` along `run` (its ends on poly's boundary, its inside in poly's inside) into
// the piece right of the run and the piece left of it; false if the ends are not on it.
bool split(Polygon poly, const std::vector<B2>& run, Polygon& right, Polygon& left) {
  int i0 = corner_at(poly, run.front());
  if (i0 < 0) return false;
  const B2 first = poly[i0];
  const int im = corner_at(poly, run.back());
  if (im < 0) return false;
  i0 = static_cast<int>(std::find(poly.begin(), poly.end(), first) - poly.begin());
  if (i0 == im) return false;
  const int n = static_cast<int>(poly.size());
  right.clear();
  left.clear();
  for (int i = i0;; i = (i + 1) % n) {  // boundary from the run's start to its end, then back along it
    right.push_back(poly[i]);
    if (i == im) break;
  }
  for (size_t k = run.size() - 2; k >= 1; --k) right.push_back(run[k]);
  for (int i = im;; i = (i + 1) % n) {
    left.push_back(poly[i]);
    if (i == i0) break;
  }
  for (size_t k = 1; k + 1 < run.size(); ++k) left.push_back(run[k]);
  return true;
}

B2 bary2(const check_detail::CheckMesh& mesh, const check_detail::TPoint& p, int f) {
  const check_detail::Bary b = check_detail::bary_in_face(mesh, p, f);
  return {b[1], b[2]};
}

// The runs of every curve, and the segments lying along a mesh edge (they cut no face but
// separate the faces on either side) as undirected-edge intervals.
struct CurvesInFaces {
  std::vector<Run> runs;
  std::map<std::pair<int, int>, std::vector<B2>> along_edges;  // (a < b) → [t0, t1] from a
};

// The mesh edge (a, b), a < b, of face f that holds both points (in f's coordinates), and
// their parameters along it from a; edge (−1, −1) if no edge holds both.
struct OnEdge {
  std::pair<int, int> edge{-1, -1};
  double t0 = -1, t1 = -1;
};
OnEdge edge_position(const check_detail::CheckMesh& mesh, int f, const B2& p, const B2& q) {
  const std::array<double, 3> u{1 - p[0] - p[1], p[0], p[1]}, v{1 - q[0] - q[1], q[0], q[1]};
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;  // edge corner i → corner j: corner k's weight is zero
    if (std::abs(u[k]) > kOnBoundary || std::abs(v[k]) > kOnBoundary) continue;
    const int a = mesh.F[f][i], b = mesh.F[f][j];
    if (a < b) return {{a, b}, u[j], v[j]};
    return {{b, a}, 1 - u[j], 1 - v[j]};
  }
  return {};
}

CurvesInFaces curves_in_faces(const WorkshopTiling& tiling) {
  CurvesInFaces out;
  const auto& mesh = tiling.mesh;
  for (size_t c = 0; c < tiling.read.curves.size(); ++c)
    for (const auto& polyline : tiling.read.curves[c].polylines) {
      Run run;
      for (size_t i = 0; i + 1 < polyline.points.size(); ++i) {
        const auto& p = polyline.points[i];
        const auto& q = polyline.points[i + 1];
        const std::vector<int> common = check_detail::common_faces(p, q);
        if (common.size() != 1) {  // along an edge (or nowhere: the structure check's failure)
          if (!common.empty()) {
            const OnEdge e = edge_position(mesh, common[0], bary2(mesh, p, common[0]), bary2(mesh, q, common[0]));
            if (e.edge.first >= 0) out.along_edges[e.edge].push_back({std::min(e.t0, e.t1), std::max(e.t0, e.t1)});
          }
          if (run.points.size() >= 2) out.runs.push_back(run);
          run = {};
          continue;
        }
        const int f = common[0];
        if (run.face != f || run.points.empty()) {
          if (run.points.size() >= 2) out.runs.push_back(run);
          run = {f, static_cast<int>(c), {bary2(mesh, p, f)}};
        }
        run.points.push_back(bary2(mesh, q, f));
      }
      if (run.points.size() >= 2) out.runs.push_back(run);
    }
  return out;
}

}  // namespace

Xyz face_point(const check_detail::CheckMesh& mesh, int f, const std::array<double, 2>& b) {
  const check_detail::V3 p = mesh.point(f, {1 - b[0] - b[1], b[0], b[1]});
  return {p.x, p.y, p.z};
}

namespace {

// Splits each face along its runs; a run whose ends are not yet on a piece's boundary (it
// ends on a run not split along yet) waits for the next pass.
void split_faces(const WorkshopTiling& tiling, const std::vector<Run>& runs, StripFaces& out,
                 std::vector<std::vector<int>>& pieces_of_face) {
  const int faces = tiling.mesh.num_faces();
  pieces_of_face.assign(faces, {});
  std::vector<std::vector<int>> runs_of_face(faces);
  for (size_t r = 0; r < runs.size(); ++r) runs_of_face[runs[r].face].push_back(static_cast<int>(r));
  for (int f = 0; f < faces; ++f) {
    std::vector<Polygon> polys{{{0, 0}, {1, 0}, {0, 1}}};
    std::vector<int> waiting = runs_of_face[f];
    for (bool progress = true; progress && !waiting.empty();) {
      progress = false;
      std::vector<int> still;
      for (int r : waiting) {
        const auto& pts = runs[r].points;
        const B2 mid{(pts[0][0] + pts[1][0]) / 2, (pts[0][1] + pts[1][1]) / 2};
        auto holder = std::find_if(polys.begin(), polys.end(), [&](const Polygon& p) { return strictly_inside(p, mid); });
        if (holder == polys.end()) {  // along a cut made already
          ++out.coincident_runs;
          progress = true;
          continue;
        }
        Polygon right, left;
        if (!split(*holder, pts, right, left)) {
          still.push_back(r);
          continue;
        }
        *holder = std::move(right);
        polys.push_back(std::move(left));
        progress = true;
      }
      waiting = std::move(still);
    }
    out.runs_not_split += static_cast<long>(waiting.size());
    for (Polygon& p : polys) {
      pieces_of_face[f].push_back(static_cast<int>(out.pieces.size()));
      const double area = 2 * polygon_area(p) * tiling.mesh.face_area[f];
      out.pieces.push_back({f, std::move(p), -1, area});
    }
  }
}

struct Regions {  // union-find over pieces
  std::vector<int> parent;
  int find(int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

// Pieces meeting along a stretch of a mesh edge that no curve runs along are one region.
void join_across_edges(const WorkshopTiling& tiling, const CurvesInFaces& curves, const StripFaces& out, Regions& regions) {
  struct Side {
    int piece;
    double t0, t1;
  };
  std::map<std::pair<int, int>, std::vector<Side>> sides;
  for (size_t i = 0; i < out.pieces.size(); ++i) {
    const FacePiece& p = out.pieces[i];
    for (size_t k = 0; k < p.bary.size(); ++k) {
      const OnEdge e = edge_position(tiling.mesh, p.face, p.bary[k], p.bary[(k + 1) % p.bary.size()]);
      if (e.edge.first < 0 || std::abs(e.t1 - e.t0) <= kOnBoundary) continue;
      sides[e.edge].push_back({static_cast<int>(i), std::min(e.t0, e.t1), std::max(e.t0, e.t1)});
    }
  }
  for (const auto& [edge, list] : sides) {
    const auto blocked = curves.along_edges.find(edge);
    for (size_t a = 0; a < list.size(); ++a)
      for (size_t b = a + 1; b < list.size(); ++b) {
        if (out.pieces[list[a].piece].face == out.pieces[list[b].piece].face) continue;
        const double lo = std::max(list[a].t0, list[b].t0), hi = std::min(list[a].t1, list[b].t1);
        if (hi - lo <= kOnBoundary) continue;
        const double mid = (lo + hi) / 2;
        bool covered = false;
        if (blocked != curves.along_edges.end())
          for (const B2& span : blocked->second) covered = covered || (span[0] <= mid && mid <= span[1]);
        if (!covered) regions.join(list[a].piece, list[b].piece);
      }
  }
}

// Each run says, beside its longest segment, which strip lies on its strip's side (for S,
// both sides); a region takes the vote of highest order.
void label_regions(const WorkshopTiling& tiling, const std::vector<Run>& runs,
                   const std::vector<std::vector<int>>& pieces_of_face, StripFaces& out, Regions& regions) {
  std::vector<int> vote(out.pieces.size(), -1);  // per region root: a strip index
  for (const Run& run : runs) {
    size_t longest = 0;
    double best = -1;
    for (size_t k = 0; k + 1 < run.points.size(); ++k) {
      const double len = std::hypot(run.points[k + 1][0] - run.points[k][0], run.points[k + 1][1] - run.points[k][1]);
      if (len > best) best = len, longest = k;
    }
    const B2 a = run.points[longest], b = run.points[longest + 1];
    const B2 mid{(a[0] + b[0]) / 2, (a[1] + b[1]) / 2};
    const B2 left{-(b[1] - a[1]) / best, (b[0] - a[0]) / best};
    for (size_t s = 0; s < tiling.strips.size(); ++s) {
      const WorkshopStrip& strip = tiling.strips[s];
      if (strip.inner != run.curve) continue;
      const B2 q{mid[0] + strip.side * kBeside * left[0], mid[1] + strip.side * kBeside * left[1]};
      for (int piece : pieces_of_face[run.face]) {
        if (!strictly_inside(out.pieces[piece].bary, q)) continue;
        int& v = vote[regions.find(piece)];
        if (v < 0 || tiling.strips[v].order < strip.order) v = static_cast<int>(s);
      }
    }
  }
  out.strip_area.assign(tiling.strips.size(), 0);
  for (size_t i = 0; i < out.pieces.size(); ++i) {
    FacePiece& p = out.pieces[i];
    p.strip = vote[regions.find(static_cast<int>(i))];
    if (p.strip < 0) ++out.unlabelled_pieces;
    else out.strip_area[p.strip] += p.area;
  }
}

}  // namespace

StripFaces cut_mesh_along_curves(const WorkshopTiling& tiling) {
  StripFaces out;
  const CurvesInFaces curves = curves_in_faces(tiling);
  out.runs = static_cast<long>(curves.runs.size());
  std::vector<std::vector<int>> pieces_of_face;
  split_faces(tiling, curves.runs, out, pieces_of_face);
  Regions regions;
  regions.parent.resize(out.pieces.size());
  std::iota(regions.parent.begin(), regions.parent.end(), 0);
  join_across_edges(tiling, curves, out, regions);
  label_regions(tiling, curves.runs, pieces_of_face, out, regions);
  return out;
}

}  // namespace straightstrip
