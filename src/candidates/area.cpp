// The area between S and a candidate (thesis 3.3, Fig. 3.5): the face-by-face sum, in double,
// over the faces between the curves (whole, or clipped by the curves' segments in each face's
// chart), and the closed-form carry of an area within one butterfly window.
#include "candidates/area.h"

#include "mesh/incidence.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace straightstrip {
namespace {

// Areas are measurements, not decisions: both kernels sum them in double (docs/exactness.md).
// A cut shorter than this in a face's chart (a segment of S or N rounding to a point) has no
// line to clip by. It is absolute, in mesh units: a few ulps of a coordinate of order one.
constexpr double kNullCut = 1e-15;
// The flood fill crosses an edge into the next face only where more than this fraction of the
// edge lies in the region: a stretch below it is the rounding of two cuts meeting on the edge,
// not a passage.
constexpr double kEdgeStretch = 1e-9;
// The relative difference of a carried area is taken against at least this (a zero summed
// area would divide by zero).
constexpr double kTinyArea = 1e-300;

struct P2 {
  double x, y;
};
double cross2(P2 a, P2 b) { return a.x * b.y - a.y * b.x; }

// Face f's chart: its first corner at the origin, the first edge along x.
struct Chart {
  std::array<double, 3> o, ex, ey;
  P2 map(const std::array<double, 3>& p) const {
    const double d[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
    return {d[0] * ex[0] + d[1] * ex[1] + d[2] * ex[2], d[0] * ey[0] + d[1] * ey[1] + d[2] * ey[2]};
  }
};
template <Kernel K>
Chart chart_of(const Mesh<K>& mesh, int f) {
  const auto& t = mesh.face(f);
  const auto a = mesh.point_xyz(t[0]), b = mesh.point_xyz(t[1]), c = mesh.point_xyz(t[2]);
  std::array<double, 3> ex{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double l = std::sqrt(ex[0] * ex[0] + ex[1] * ex[1] + ex[2] * ex[2]);
  for (double& v : ex) v /= l;
  std::array<double, 3> w{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double dw = w[0] * ex[0] + w[1] * ex[1] + w[2] * ex[2];
  std::array<double, 3> ey{w[0] - dw * ex[0], w[1] - dw * ex[1], w[2] - dw * ex[2]};
  const double m = std::sqrt(ey[0] * ey[0] + ey[1] * ey[1] + ey[2] * ey[2]);
  for (double& v : ey) v /= m;
  return {a, ex, ey};
}

// Keeps the part of polygon `poly` left of the directed line a→b, in `out`.
void clip_left(const std::vector<P2>& poly, P2 a, P2 b, std::vector<P2>& out) {
  out.clear();
  const P2 d{b.x - a.x, b.y - a.y};
  auto side = [&](P2 p) { return cross2(d, {p.x - a.x, p.y - a.y}); };
  for (size_t i = 0; i < poly.size(); ++i) {
    const P2 p = poly[i], q = poly[(i + 1) % poly.size()];
    const double sp = side(p), sq = side(q);
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) {
      const double t = sp / (sp - sq);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
}
double polygon_area(const std::vector<P2>& poly) {
  double a = 0;
  for (size_t i = 0; i < poly.size(); ++i) a += cross2(poly[i], poly[(i + 1) % poly.size()]);
  return std::abs(a) / 2;
}

// A cut of a face by a segment of S or N: the region lies on its left.
struct Cut {
  std::array<double, 3> a, b;
};

// The fill's bookkeeping, per face: the cuts through it (in the order the curves lay them) and
// whether the fill has reached it. The mesh-sized arrays are made once per thread and reset
// face by face, so that a call costs the faces of its region, not the mesh's.
class FillScratch {
 public:
  // Empties what the last call left (also when it ended in an exception) and fits the mesh.
  void start(int faces) {
    for (int f : touched_) head_[static_cast<size_t>(f)] = tail_[static_cast<size_t>(f)] = -1, seen_[static_cast<size_t>(f)] = 0;
    touched_.clear();
    cuts_.clear();
    next_.clear();
    if (head_.size() < static_cast<size_t>(faces)) {
      head_.resize(static_cast<size_t>(faces), -1);
      tail_.resize(static_cast<size_t>(faces), -1);
      seen_.resize(static_cast<size_t>(faces), 0);
    }
  }
  void add_cut(int f, const Cut& c) {
    const int id = static_cast<int>(cuts_.size());
    cuts_.push_back(c);
    next_.push_back(-1);
    const size_t i = static_cast<size_t>(f);
    if (tail_[i] < 0) {
      head_[i] = id;
      touch(f);
    } else {
      next_[static_cast<size_t>(tail_[i])] = id;
    }
    tail_[i] = id;
  }
  // Face f's cuts, in the order they were added, into `out`.
  void cuts_of(int f, std::vector<Cut>& out) const {
    out.clear();
    for (int id = head_[static_cast<size_t>(f)]; id >= 0; id = next_[static_cast<size_t>(id)]) out.push_back(cuts_[static_cast<size_t>(id)]);
  }
  bool seen(int f) const { return seen_[static_cast<size_t>(f)] != 0; }
  void see(int f) {
    seen_[static_cast<size_t>(f)] = 1;
    touch(f);
  }

 private:
  void touch(int f) { touched_.push_back(f); }
  std::vector<int> head_, tail_, next_, touched_;
  std::vector<char> seen_;
  std::vector<Cut> cuts_;
};

// Face f's piece of the region, into `poly`: its triangle in chart ch, clipped by its cuts.
// `spare` holds the clip's other polygon: the fill asks this of every face it reaches, and
// the two buffers live as long as the fill.
template <Kernel K>
void region_piece(const Mesh<K>& mesh, int f, const Chart& ch, const std::vector<Cut>& cuts, std::vector<P2>& poly,
                  std::vector<P2>& spare) {
  poly.clear();
  for (int v : mesh.face(f)) poly.push_back(ch.map(mesh.point_xyz(v)));
  for (const Cut& c : cuts) {
    const P2 a = ch.map(c.a), b = ch.map(c.b);
    if (std::hypot(b.x - a.x, b.y - a.y) < kNullCut) continue;
    clip_left(poly, a, b, spare);
    poly.swap(spare);
    if (poly.empty()) break;
  }
}

// Does a stretch of halfedge h's edge longer than kEdgeStretch lie in the piece (the edge
// clipped by the face's cuts)?
template <Kernel K>
bool edge_opens(const Mesh<K>& mesh, int h, const Chart& ch, const std::vector<Cut>& cuts) {
  const P2 ea = ch.map(mesh.point_xyz(mesh.source(h))), eb = ch.map(mesh.point_xyz(mesh.target(h)));
  double lo = 0, hi = 1;
  for (const Cut& c : cuts) {
    const P2 p = ch.map(c.a), q = ch.map(c.b);
    const P2 d{q.x - p.x, q.y - p.y};
    const double sa = cross2(d, {ea.x - p.x, ea.y - p.y}), sb = cross2(d, {eb.x - p.x, eb.y - p.y});
    if (sa < 0 && sb < 0) hi = -1;
    else if (sa < 0) lo = std::max(lo, sa / (sa - sb));
    else if (sb < 0) hi = std::min(hi, sa / (sa - sb));
  }
  return hi - lo > kEdgeStretch;
}

}  // namespace

// Flood fill over faces from S's side: faces not touched by S or N count whole, faces they
// pass through are clipped by their segments (S keeps the side, N keeps its right, the side
// towards S). An edge is crossed by the fill only where a stretch of it longer than
// kEdgeStretch lies in the region.
template <Kernel K>
double area_between(const Mesh<K>& mesh, const Polyline<K>& S, const Polyline<K>& N, int side) {
  thread_local FillScratch scratch;
  scratch.start(mesh.num_faces());
  auto add = [&](const Polyline<K>& c, bool keep_left) {
    for (size_t i = 0; i + 1 < c.points.size(); ++i) {
      const auto a = c.points[i].xyz.to_double(), b = c.points[i + 1].xyz.to_double();
      for (int f : common_faces(mesh, c.points[i], c.points[i + 1])) scratch.add_cut(f, keep_left ? Cut{a, b} : Cut{b, a});
    }
  };
  add(S, side > 0);
  add(N, false);
  std::queue<int> todo;
  for (size_t i = 0; i + 1 < S.points.size(); ++i)
    for (int f : common_faces(mesh, S.points[i], S.points[i + 1]))
      if (!scratch.seen(f)) scratch.see(f), todo.push(f);
  double area = 0;
  std::vector<Cut> cuts;
  std::vector<P2> poly, spare;
  while (!todo.empty()) {
    const int f = todo.front();
    todo.pop();
    const Chart ch = chart_of(mesh, f);
    scratch.cuts_of(f, cuts);
    region_piece(mesh, f, ch, cuts, poly, spare);
    area += polygon_area(poly);
    if (poly.empty()) continue;
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * f + i;
      const int g = mesh.twin(h);
      if (g < 0 || scratch.seen(Mesh<K>::face_of(g))) continue;
      if (!edge_opens(mesh, h, ch, cuts)) continue;
      scratch.see(Mesh<K>::face_of(g));
      todo.push(Mesh<K>::face_of(g));
    }
  }
  return area;
}

namespace search {

template <Kernel K>
const Window<K>* terminal_window(const Mesh<K>& mesh, const WindowPropagation<K>& B,
                                 const std::vector<const SurfacePoint<K>*>& half) {
  if (half.size() < 2) return nullptr;
  std::vector<int> crossed;
  for (size_t i = 1; i + 1 < half.size(); ++i) {
    if (half[i]->kind != PointKind::edge) return nullptr;  // through a vertex: not one window's
    crossed.push_back(mesh.edge_key(half[i]->halfedge));
  }
  const SurfacePoint<K>& e = *half.back();
  if (e.kind != PointKind::edge || mesh.twin(e.halfedge) >= 0) return nullptr;
  for (int id : B.windows_in_face(Mesh<K>::face_of(e.halfedge))) {
    const Window<K>& w = B.windows()[static_cast<size_t>(id)];
    if (w.bends != 0 || w.pseudo_source >= 0) continue;
    std::vector<int> path;
    const Window<K>* y = &w;
    for (; y->origin == WindowOrigin::through_edge; y = &B.windows()[static_cast<size_t>(y->parent)])
      path.push_back(mesh.edge_key(y->halfedge));
    if (y->origin != WindowOrigin::point_sector) continue;
    std::reverse(path.begin(), path.end());
    if (path != crossed) continue;
    bool holds = false;
    try {
      holds = B.covers(w, e.xyz);
    } catch (const UndecidableSign&) {
    }
    if (holds) return &w;
  }
  return nullptr;
}

template <Kernel K>
double measure_area(const Mesh<K>& mesh, const Polyline<K>& S, int side, AreaCarry<K>* area_carry, const Candidate<K>& c,
                    size_t touch, bool verify, CandidateStats& stats) {
  if (!area_carry || touch >= c.curve.points.size()) {
    ++stats.areas_summed;
    return area_between(mesh, S, c.curve, side);
  }
  AreaCarry<K>& carry = *area_carry;
  std::vector<int> windows;
  std::vector<std::array<double, 3>> ends, apex_images, normals;
  for (const auto& [B, dir] : carry.halves) {
    if (!B) break;
    std::vector<const SurfacePoint<K>*> half;
    if (dir > 0) {
      for (size_t i = touch; i < c.curve.points.size(); ++i) half.push_back(&c.curve.points[i]);
    } else {
      for (size_t i = touch + 1; i-- > 0;) half.push_back(&c.curve.points[i]);
    }
    const Window<K>* w = terminal_window(mesh, *B, half);
    if (!w) break;
    windows.push_back(w->id);
    ends.push_back(half.back()->xyz.to_double());
    apex_images.push_back(w->source_point.to_double());
    auto n = mesh.normal(w->face).to_double();
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (double& x : n) x /= len;
    normals.push_back(n);
  }
  const bool in_windows = windows.size() == carry.halves.size();
  if (in_windows && carry.has_reference && windows == carry.reference_windows) {
    double area = carry.reference_area;
    for (size_t h = 0; h < windows.size(); ++h) {
      const auto& a = apex_images[h];
      const auto& e1 = carry.reference_ends[h];
      const auto& e2 = ends[h];
      const double u[3] = {e1[0] - a[0], e1[1] - a[1], e1[2] - a[2]}, v[3] = {e2[0] - a[0], e2[1] - a[1], e2[2] - a[2]};
      const double cr[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
      const double triangle = 0.5 * (cr[0] * normals[h][0] + cr[1] * normals[h][1] + cr[2] * normals[h][2]);
      area += carry.halves[h].second > 0 ? triangle : -triangle;
    }
    ++stats.areas_carried;
    if (verify) {
      const double summed = area_between(mesh, S, c.curve, side);
      stats.carried_area_error = std::max(stats.carried_area_error, std::abs(area - summed) / std::max(summed, kTinyArea));
    }
    return area;
  }
  ++stats.areas_summed;
  const double area = area_between(mesh, S, c.curve, side);
  if (in_windows) {
    carry.has_reference = true;
    ++carry.references;
    carry.reference_area = area;
    carry.reference_windows = windows;
    carry.reference_ends = ends;
  }
  return area;
}

#define STRAIGHTSTRIP_INSTANTIATE_AREA(K)                                                                           \
  template const Window<K>* terminal_window<K>(const Mesh<K>&, const WindowPropagation<K>&,                         \
                                               const std::vector<const SurfacePoint<K>*>&);                        \
  template double measure_area<K>(const Mesh<K>&, const Polyline<K>&, int, AreaCarry<K>*, const Candidate<K>&,      \
                                  size_t, bool, CandidateStats&);
STRAIGHTSTRIP_INSTANTIATE_AREA(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_AREA(ExactKernel)
#undef STRAIGHTSTRIP_INSTANTIATE_AREA

}  // namespace search

template double area_between<DoubleKernel>(const Mesh<DoubleKernel>&, const Polyline<DoubleKernel>&,
                                           const Polyline<DoubleKernel>&, int);
template double area_between<ExactKernel>(const Mesh<ExactKernel>&, const Polyline<ExactKernel>&,
                                          const Polyline<ExactKernel>&, int);

}  // namespace straightstrip
