// Width check of the tiling verifier (docs/algorithm.md §14.1; thesis Fig. 3.1).
//
// "A geodesic circle of radius δ centred at any point on any curve should intersect another
// curve or the mesh boundary on either side." For every curve and each of its two sides the
// neighbour is taken from the file: a curve with side s ≠ 0 has its parent inward and its
// children (curves whose parent it is) outward; the source (side 0) has its children on −1
// and +1; a side without a neighbour curve has the mesh boundary. The part of the boundary
// that lies on that side of the curve (delimited by the curve's two ends on the boundary
// loop) counts on that side too, as in Fig. 3.1; for a severed curve, whose sides cannot be
// delimited that way, the whole boundary counts (and the report says how often).
//
// Joints of a severed curve (thesis 3.5) get no allowance: every point, the joints included,
// is held to δ on both sides (docs/algorithm.md §14). Every polyline is sampled at both its
// ends, so each joint is a sample. The thesis states the guarantee for severed tilings one way
// (Fig. 5.1: every point of a curve within δ of its source); that figure is reported beside
// the two-way one, never in its place.
//
// Distances are CGAL's (shortest_path_oracle.h), one source per tree: each curve is sampled
// at arclength spacing ≤ h, each sample is a source, and the neighbours (curves and boundary)
// are sampled at spacing ≤ h_N as targets. Every point is moved strictly inside a face first
// (by at most ν, measured). The tree for a sample x is built only on the faces that a path
// of length ≤ U from x to one of the candidate targets y can visit: such a path lies in the
// ellipsoid |p − x| + |p − y| ≤ U, so a face is kept when dist(x, T) + dist(y, T) ≤ U for
// some candidate y. U starts just above the Euclidean distance to the nearest target and
// grows (to the distance found, which is then attained) until the minimum is certified.
//
// Tolerance. With d(x) the true distance from x to its neighbour on a side and m(x) the
// computed one: d(x) − 2ν ≤ m(x) ≤ d(x) + h_N/2 + 2ν (the nearest neighbour sample is within
// arclength h_N/2 of the true nearest point; each nudge moves an end by ≤ ν). Every point of a
// curve is within arclength h/2 of a sample and d is 1-Lipschitz, so the reported worst W
// satisfies sup d − h/2 − 2ν ≤ W ≤ sup d + h_N/2 + 2ν: the stated tolerance is
// τ = (h + h_N)/2 + 4ν. A side fails when W > δ + h_N/2 + 2ν: a failure is then certain
// (sup d > δ), and a pass guarantees sup d ≤ δ + τ. CGAL's own rounding (relative ~1e-15)
// is not counted.
#include "check/check_internal.h"
#include "check/shortest_path_oracle.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <unordered_map>

namespace straightstrip::check_detail {
namespace {

// The first trial radius U is the Euclidean distance to the nearest target times (1 + this):
// on a developable patch the geodesic distance equals it, and on a smooth curved one it
// exceeds it by a factor 1 + O((κδ)²); larger excesses only cost a second tree.
constexpr double kFirstTrialSlack = 0.05;
// Targets are first gathered within this many δ of a sample (a tiling's neighbours are within
// δ); only when the nearest lies beyond it are they gathered to the full search radius.
constexpr double kFirstSearchRadius = 1.25;
// Thinning of candidate targets for the region test: every this-many-th sample of a run is
// used, and the test is widened by (this / 2) · h_N to stay a superset.
constexpr int kThinning = 8;
// A sample whose coarse figure lies in the band the neighbour spacing h_N leaves undecided is
// measured again with the neighbours resampled at spacing h_N / this, then once more at that
// spacing / this (docs/algorithm.md §14.1): the band shrinks to h_N / this² at that sample.
constexpr int kRefinement = 30;
constexpr int kRefinementLevels = 2;
// How far (in units of h_N, along the neighbour) the refined targets reach from the coarse
// target they were generated from: h_N at the first level, h_N / kRefinement more at the
// second; rounded up.
constexpr double kRefinedReach = 1.1;

double point_triangle_distance(V3 p, V3 a, V3 b, V3 c) {
  // Closest point on a triangle by Voronoi regions of its features.
  const V3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return distance(p, a);
  const V3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return distance(p, b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return distance(p, a + (d1 / (d1 - d3)) * ab);
  const V3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return distance(p, c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return distance(p, a + (d2 / (d2 - d6)) * ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return distance(p, b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b));
  const double denom = 1.0 / (va + vb + vc);
  return distance(p, a + (vb * denom) * ab + (vc * denom) * ac);
}

struct Sample {
  int face = -1;
  Bary bary{};
  V3 pos;            // nudged, as given to CGAL
  V3 original;       // on the curve or boundary
  int polyline = 0;  // boundary: 0
  long index = 0;    // position in its polyline (or loop) sampling
  double arclength = 0;
  double loop_pos = 0;  // boundary samples: position on the loop (halfedge index + fraction)
};

struct Group {  // the target samples of one curve, or of the boundary
  std::vector<Sample> samples;
  std::unordered_map<std::uint64_t, std::vector<int>> cells;
};

struct Slot {  // one side of a curve
  int label_side = 0;      // the file's side convention: −1 / +1
  std::string label;       // "side -1", "inward (side -1)", ...
  std::vector<int> curves; // neighbour curves (indices)
  bool whole_boundary = true;
  double arc_from = 0, arc_to = 0;  // boundary part: loop positions, forward from → to
  bool open = false;  // a partial file's side that no strip closes yet: not measured
};

struct Candidate {
  int group;
  int sample;
  double e;  // Euclidean distance from the source sample
};

class WidthChecker {
 public:
  WidthChecker(const CheckMesh& mesh, const Tiling& tiling, const CheckOptions& options,
               CheckReport& report)
      : mesh_(mesh), tiling_(tiling), options_(options), report_(report), oracle_(mesh),
        face_mark_(mesh.num_faces(), 0) {
    delta_ = tiling.width;
    h_ = options.sample_spacing * delta_;
    hn_ = options.neighbour_spacing * delta_;
    rho_ = options.search_radius * delta_;
    cell_ = delta_ / 2;
    loop_length_ = static_cast<double>(mesh.loop.size());
    loop_arclength_.push_back(0);
    for (const int h : mesh.loop)
      loop_arclength_.push_back(loop_arclength_.back() + distance(mesh.P[mesh.source(h)], mesh.P[mesh.target(h)]));
  }

  void run();

 private:
  // --- sampling -------------------------------------------------------------------------
  Sample nudged(int face, Bary b) {
    Sample s;
    s.face = face;
    s.original = mesh_.point(face, b);
    const double lo = std::min({b[0], b[1], b[2]});
    if (lo < kNudgeBarycentric) {
      const double lambda = (kNudgeBarycentric - lo) / (1.0 / 3.0 - lo);
      for (double& w : b) w = (1 - lambda) * w + lambda / 3.0;
    }
    s.bary = b;
    s.pos = mesh_.point(face, b);
    nudge_ = std::max(nudge_, distance(s.pos, s.original));
    return s;
  }

  // The point of a polyline at arclength s, nudged into a face; `piece` is a hint that only
  // moves forward. Nullopt where the two points of the piece share no face (the structure
  // check reports it).
  std::optional<Sample> at_arclength(const TPolyline& line, double s, size_t& piece) {
    const size_t n_points = line.points.size();
    while (piece + 2 < n_points && line.arclength[piece + 1] < s) ++piece;
    const TPoint& p = line.points[piece];
    const TPoint& q = line.points[piece + 1];
    const std::vector<int> faces = common_faces(p, q);
    if (faces.empty()) return std::nullopt;
    const double len = line.arclength[piece + 1] - line.arclength[piece];
    const double u = len > 0 ? std::clamp((s - line.arclength[piece]) / len, 0.0, 1.0) : 0.0;
    const int f = faces.front();
    const Bary bp = bary_in_face(mesh_, p, f), bq = bary_in_face(mesh_, q, f);
    Bary b;
    for (int k = 0; k < 3; ++k) b[k] = (1 - u) * bp[k] + u * bq[k];
    Sample sample = nudged(f, b);
    sample.arclength = s;
    return sample;
  }

  // Samples one polyline at arclength spacing ≤ spacing, ends included; with `at_vertices`
  // also every point of it at a mesh vertex (where a curve bends in the development, so where
  // its distance to a neighbour can peak between the spaced samples: docs/algorithm.md §11.12).
  void sample_polyline(const TPolyline& line, int polyline, double spacing, std::vector<Sample>& out,
                       bool at_vertices = false) {
    const size_t n_points = line.points.size();
    if (n_points < 2 || !(line.length > 0)) return;
    const long n = std::max<long>(1, static_cast<long>(std::ceil(line.length / spacing)));
    size_t piece = 0, next_vertex = 1;
    auto add = [&](double s, long index) {
      if (std::optional<Sample> sample = at_arclength(line, s, piece)) {
        sample->polyline = polyline;
        sample->index = index;
        out.push_back(*sample);
      }
    };
    for (long j = 0; j <= n; ++j) {
      const double s = line.length * static_cast<double>(j) / static_cast<double>(n);
      for (; at_vertices && next_vertex + 1 < n_points && line.arclength[next_vertex] < s; ++next_vertex)
        if (line.points[next_vertex].kind == TPoint::Kind::vertex) add(line.arclength[next_vertex], j);
      add(s, j);
    }
  }

  std::uint64_t cell_key(long ix, long iy, long iz) const {
    const auto u = [](long v) { return static_cast<std::uint64_t>(v + (1L << 20)) & 0x1FFFFF; };
    return (u(ix) << 42) | (u(iy) << 21) | u(iz);
  }
  long cell_of(double c) const { return static_cast<long>(std::floor(c / cell_)); }

  void index_group(Group& g) {
    for (size_t i = 0; i < g.samples.size(); ++i) {
      const V3 p = g.samples[i].pos;
      g.cells[cell_key(cell_of(p.x), cell_of(p.y), cell_of(p.z))].push_back(static_cast<int>(i));
    }
  }

  void build_groups() {
    const int nc = static_cast<int>(tiling_.curves.size());
    groups_.resize(nc + 1);
    for (int c = 0; c < nc; ++c) {
      const TCurve& curve = tiling_.curves[c];
      for (size_t k = 0; k < curve.polylines.size(); ++k)
        sample_polyline(curve.polylines[k], static_cast<int>(k), hn_, groups_[c].samples);
      index_group(groups_[c]);
    }
    Group& boundary = groups_[nc];
    long index = 0;
    for (size_t k = 0; k < mesh_.loop.size(); ++k) {
      const int h = mesh_.loop[k];
      const int f = CheckMesh::face_of(h), i = h % 3;
      const double len = distance(mesh_.P[mesh_.source(h)], mesh_.P[mesh_.target(h)]);
      const long n = std::max<long>(1, static_cast<long>(std::ceil(len / hn_)));
      for (long j = 0; j < n; ++j) {
        const double u = static_cast<double>(j) / static_cast<double>(n);
        Bary b{0, 0, 0};
        b[i] = 1 - u;
        b[(i + 1) % 3] = u;
        Sample s = nudged(f, b);
        s.index = index++;
        s.loop_pos = static_cast<double>(k) + u;
        boundary.samples.push_back(s);
      }
    }
    // The curves' ends on the boundary delimit the boundary parts of their sides: sample them
    // too, so that every point of such a part is within h_N / 2 of a sample of the part.
    long extra = -2;  // indices that are never adjacent to another sample's
    for (const TCurve& curve : tiling_.curves)
      for (const TPolyline& line : curve.polylines) {
        if (line.points.empty()) continue;
        for (const TPoint* e : {&line.points.front(), &line.points.back()}) {
          const auto q = loop_position(*e);
          if (!q) continue;
          const long k = std::min(static_cast<long>(*q), static_cast<long>(mesh_.loop.size()) - 1);
          const double u = std::clamp(*q - static_cast<double>(k), 0.0, 1.0);
          const int h = mesh_.loop[k];
          Bary b{0, 0, 0};
          b[h % 3] = 1 - u;
          b[(h + 1) % 3] = u;
          Sample smp = nudged(CheckMesh::face_of(h), b);
          smp.index = extra;
          extra -= 2;
          smp.loop_pos = *q;
          boundary.samples.push_back(smp);
        }
      }
    index_group(boundary);
  }

  // --- sides ----------------------------------------------------------------------------
  // Position of a boundary point on the loop (halfedge index + fraction), if it is on it.
  std::optional<double> loop_position(const TPoint& p) const {
    if (!p.on_boundary) return std::nullopt;
    if (p.kind == TPoint::Kind::vertex) {
      const int h = mesh_.out_halfedge[p.v];
      if (h < 0 || mesh_.loop_index[h] < 0) return std::nullopt;
      return static_cast<double>(mesh_.loop_index[h]);
    }
    if (p.kind == TPoint::Kind::edge) {
      int h = mesh_.halfedge(p.a, p.b);
      double u = p.t;
      if (h < 0 || mesh_.twin[h] >= 0) {
        h = mesh_.halfedge(p.b, p.a);
        u = 1 - p.t;
      }
      if (h < 0 || mesh_.loop_index[h] < 0) return std::nullopt;
      return mesh_.loop_index[h] + u;
    }
    return std::nullopt;
  }
  double forward(double from, double to) const {
    double d = std::fmod(to - from, loop_length_);
    if (d < 0) d += loop_length_;
    return d;
  }
  bool in_arc(double q, double from, double to) const { return forward(from, q) <= forward(from, to); }

  // Angular position of q around a boundary point E, counter-clockwise from the boundary
  // running forward out of E (the loop direction), for q on a face shared with E.
  std::optional<double> boundary_angle(const TPoint& e, const TPoint& q) const {
    const std::vector<int> faces = common_faces(e, q);
    if (faces.empty()) return std::nullopt;
    if (e.kind == TPoint::Kind::vertex) return fan_angle(mesh_, e.v, faces.front(), q.pos);
    if (e.kind != TPoint::Kind::edge) return std::nullopt;
    int h = mesh_.halfedge(e.a, e.b);
    if (h < 0 || mesh_.twin[h] >= 0) h = mesh_.halfedge(e.b, e.a);
    if (h < 0) return std::nullopt;
    return angle_between(mesh_.P[mesh_.target(h)] - e.pos, q.pos - e.pos);
  }

  // +1 if curve n lies on the left of curve c (whose single polyline runs from loop position
  // p0 to p1; its left is the loop arc from p1 forward to p0), −1 on the right, 0 if n's ends
  // do not tell. An end of n on the boundary away from c's ends votes by its loop position;
  // an end shared with c's (curves fanning out of one boundary point) by the order of the
  // two curves' directions around that point.
  int which_arc(int c, double p0, double p1, int n) const {
    const auto& cp = tiling_.curves[c].polylines[0].points;
    auto vote = [&](const TPoint& e, const TPoint& e_next) {
      for (int c_end = 0; c_end < 2; ++c_end) {
        const TPoint& ce = c_end == 0 ? cp.front() : cp.back();
        if (distance(e.pos, ce.pos) > mesh_.eta) continue;
        const TPoint& ce_next = c_end == 0 ? cp[1] : cp[cp.size() - 2];
        const auto phi_c = boundary_angle(ce, ce_next), phi_n = boundary_angle(ce, e_next);
        if (!phi_c || !phi_n || std::fabs(*phi_c - *phi_n) <= kAngleTolerance) return 0;
        // Leaving the start of c, the forward boundary is on c's right; arriving at its end,
        // on its left.
        const bool before = *phi_n < *phi_c;
        return before == (c_end == 0) ? -1 : 1;
      }
      if (const auto q = loop_position(e)) return in_arc(*q, p1, p0) ? 1 : -1;
      return 0;
    };
    int votes = 0;
    for (const TPolyline& line : tiling_.curves[n].polylines) {
      const size_t m = line.points.size();
      if (m < 2) continue;
      votes += vote(line.points.front(), line.points[1]);
      votes += vote(line.points.back(), line.points[m - 2]);
    }
    return votes > 0 ? 1 : votes < 0 ? -1 : 0;
  }

  std::array<Slot, 2> slots_of(int c) {
    const TCurve& curve = tiling_.curves[c];
    std::array<Slot, 2> slots;
    std::vector<int> children;
    for (size_t k = 0; k < tiling_.curves.size(); ++k)
      if (tiling_.curves[k].parent == c) children.push_back(static_cast<int>(k));
    if (curve.parent < 0) {
      slots[0].label_side = -1;
      slots[1].label_side = +1;
      slots[0].label = "side -1";
      slots[1].label = "side +1";
      for (int k : children) slots[tiling_.curves[k].side > 0 ? 1 : 0].curves.push_back(k);
    } else {
      const int s = curve.side == 0 ? 1 : curve.side;
      slots[0].label_side = -s;
      slots[1].label_side = s;
      slots[0].label = std::string("inward (side ") + (s > 0 ? "-1" : "+1") + ")";
      slots[1].label = std::string("outward (side ") + (s > 0 ? "+1" : "-1") + ")";
      slots[0].curves.push_back(curve.parent);
      slots[1].curves = children;
    }
    if (tiling_.partial) {
      for (Slot& slot : slots) {
        const bool inward = curve.parent >= 0 && &slot == &slots[0];
        slot.open = !inward && std::none_of(tiling_.strips.begin(), tiling_.strips.end(), [&](const TStrip& st) {
          const int side = st.outer >= 0 ? tiling_.curves[st.outer].side : st.side;
          return st.inner == c && (curve.parent >= 0 || side == slot.label_side);
        });
      }
    }
    // Delimit the boundary part of each side by the curve's two ends on the loop.
    std::optional<double> p0, p1;
    if (curve.polylines.size() == 1 && curve.polylines[0].points.size() >= 2) {
      p0 = loop_position(curve.polylines[0].points.front());
      p1 = loop_position(curve.polylines[0].points.back());
    }
    if (p0 && p1 &&
        distance(curve.polylines[0].points.front().pos, curve.polylines[0].points.back().pos) > mesh_.eta) {
      int arc[2] = {0, 0};  // +1 left, −1 right, 0 unknown
      bool known = true;
      for (int k = 0; k < 2; ++k) {
        int votes = 0;
        for (int n : slots[k].curves) votes += which_arc(c, *p0, *p1, n);
        arc[k] = votes > 0 ? 1 : votes < 0 ? -1 : 0;
        if (!slots[k].curves.empty() && arc[k] == 0) known = false;  // its ends do not tell
      }
      if (arc[0] == 0 && arc[1] == 0) arc[0] = 1;  // both sides bounded by the boundary
      if (arc[0] == 0) arc[0] = -arc[1];
      if (arc[1] == 0) arc[1] = -arc[0];
      if (known && arc[0] != arc[1]) {
        for (int k = 0; k < 2; ++k) {
          slots[k].whole_boundary = false;
          slots[k].arc_from = arc[k] > 0 ? *p1 : *p0;
          slots[k].arc_to = arc[k] > 0 ? *p0 : *p1;
        }
        return slots;
      }
    }
    report_.width_figures.sides_with_whole_boundary += 2;
    return slots;
  }

  // --- distances ------------------------------------------------------------------------
  void collect(const Slot& slot, V3 x, double radius, std::vector<Candidate>& out) const {
    out.clear();
    const long r = static_cast<long>(std::ceil(radius / cell_));
    const long cx = cell_of(x.x), cy = cell_of(x.y), cz = cell_of(x.z);
    const int boundary = static_cast<int>(groups_.size()) - 1;
    auto scan = [&](int g) {
      const Group& group = groups_[g];
      for (long ix = cx - r; ix <= cx + r; ++ix)
        for (long iy = cy - r; iy <= cy + r; ++iy)
          for (long iz = cz - r; iz <= cz + r; ++iz) {
            const auto it = group.cells.find(cell_key(ix, iy, iz));
            if (it == group.cells.end()) continue;
            for (int i : it->second) {
              const Sample& y = group.samples[i];
              if (g == boundary && !slot.whole_boundary && !in_arc(y.loop_pos, slot.arc_from, slot.arc_to))
                continue;
              const double e = distance(x, y.pos);
              if (e <= radius) out.push_back({g, i, e});
            }
          }
    };
    for (int c : slot.curves) scan(c);
    scan(boundary);
  }

  struct SideState {
    std::vector<Candidate> candidates;
    double radius = 0;   // candidates are complete up to this Euclidean distance
    double U = 0;
    bool resolved = false;
    bool beyond = false;
    double d = std::numeric_limits<double>::infinity();
    int group = -1;
    std::vector<V3> thinned;  // candidate positions for the region test
  };

  void thin(SideState& st) const {
    st.thinned.clear();
    std::vector<const Candidate*> inside;
    for (const Candidate& c : st.candidates)
      if (c.e <= st.U) inside.push_back(&c);
    std::sort(inside.begin(), inside.end(), [&](const Candidate* a, const Candidate* b) {
      const Sample& sa = groups_[a->group].samples[a->sample];
      const Sample& sb = groups_[b->group].samples[b->sample];
      return std::tie(a->group, sa.polyline, sa.index) < std::tie(b->group, sb.polyline, sb.index);
    });
    for (size_t i = 0; i < inside.size(); ++i) {
      const Sample& s = groups_[inside[i]->group].samples[inside[i]->sample];
      auto adjacent = [&](size_t j) {
        const Sample& o = groups_[inside[j]->group].samples[inside[j]->sample];
        return inside[j]->group == inside[i]->group && o.polyline == s.polyline &&
               std::labs(o.index - s.index) == 1;
      };
      const bool run_start = i == 0 || !adjacent(i - 1);
      const bool run_end = i + 1 == inside.size() || !adjacent(i + 1);
      if (run_start || run_end || s.index % kThinning == 0) st.thinned.push_back(s.pos);
    }
  }

  // The faces a path of length ≤ U_s from x to a candidate of an unresolved side can visit.
  void region_of(const Sample& x, std::array<SideState, 2>& sides, std::vector<int>& region) {
    ++stamp_;
    region.clear();
    const double slack = 0.5 * kThinning * hn_;
    const auto mode = options_.tree_region;
    auto keep = [&](int f) {
      if (mode == CheckOptions::TreeRegion::whole_mesh) return true;
      const V3 a = mesh_.P[mesh_.F[f][0]], b = mesh_.P[mesh_.F[f][1]], c = mesh_.P[mesh_.F[f][2]];
      const double dx = point_triangle_distance(x.pos, a, b, c);
      for (const SideState& st : sides) {
        if (st.resolved || dx > st.U + slack) continue;
        if (mode == CheckOptions::TreeRegion::balls) return true;  // the ball of radius U
        for (const V3& y : st.thinned)
          if (dx + point_triangle_distance(y, a, b, c) <= st.U + slack) return true;
      }
      return false;
    };
    std::vector<int> queue{x.face};
    face_mark_[x.face] = stamp_;
    while (!queue.empty()) {
      const int f = queue.back();
      queue.pop_back();
      region.push_back(f);
      for (int i = 0; i < 3; ++i) {
        const int t = mesh_.twin[3 * f + i];
        if (t < 0) continue;
        const int g = CheckMesh::face_of(t);
        if (face_mark_[g] == stamp_) continue;
        face_mark_[g] = stamp_;
        if (keep(g)) queue.push_back(g);
      }
    }
  }

  void measure(const Sample& x, const std::array<Slot, 2>& slots, std::array<SideState, 2>& sides) {
    const double first_radius = std::min(rho_, kFirstSearchRadius * delta_);
    for (int k = 0; k < 2; ++k) {
      SideState& st = sides[k];
      st = SideState{};
      st.radius = first_radius;
      collect(slots[k], x.pos, st.radius, st.candidates);
      double e_min = std::numeric_limits<double>::infinity();
      for (const Candidate& c : st.candidates) e_min = std::min(e_min, c.e);
      if (!(e_min * (1 + kFirstTrialSlack) <= st.radius) && st.radius < rho_) {
        st.radius = rho_;
        collect(slots[k], x.pos, st.radius, st.candidates);
        for (const Candidate& c : st.candidates) e_min = std::min(e_min, c.e);
      }
      if (st.candidates.empty()) {
        st.resolved = st.beyond = true;
        st.d = rho_;
        continue;
      }
      st.U = std::min(rho_, e_min * (1 + kFirstTrialSlack));
    }
    std::vector<int> region;
    while (!(sides[0].resolved && sides[1].resolved)) {
      for (SideState& st : sides)
        if (!st.resolved) thin(st);
      region_of(x, sides, region);
      oracle_.build(region, x.face, x.bary);
      ++report_.width_figures.trees;
      for (SideState& st : sides) {
        if (st.resolved) continue;
        double best = std::numeric_limits<double>::infinity();
        int best_group = -1;
        for (const Candidate& c : st.candidates) {
          if (c.e > st.U) continue;
          const Sample& y = groups_[c.group].samples[c.sample];
          if (!oracle_.contains(y.face)) continue;
          const double d = oracle_.distance(y.face, y.bary);
          ++report_.width_figures.queries;
          if (d >= 0 && d < best) {
            best = d;
            best_group = c.group;
          }
        }
        if (best <= st.U) {
          st.resolved = true;
          st.d = best;
          st.group = best_group;
        } else if (st.U >= rho_) {
          st.resolved = st.beyond = true;
          st.d = rho_;
          st.group = best_group;
        } else {
          st.U = std::min(rho_, std::isfinite(best) ? best : 2 * st.U);
          if (st.U > st.radius) {
            st.radius = rho_;
            collect(slots[&st - &sides[0]], x.pos, st.radius, st.candidates);
          }
        }
      }
    }
  }

  // --- refinement -----------------------------------------------------------------------
  // A point of a neighbour group by arclength: along polyline `polyline` of a curve, or, for
  // the boundary, along its loop from the loop's start (wrapping round).
  struct Target {
    int group, polyline;
    double s;
  };
  std::optional<Sample> target_at(const Target& t) {
    if (t.group < static_cast<int>(tiling_.curves.size())) {
      const TPolyline& line = tiling_.curves[t.group].polylines[t.polyline];
      if (line.points.size() < 2) return std::nullopt;
      const double s = std::clamp(t.s, 0.0, line.length);
      const auto it = std::upper_bound(line.arclength.begin(), line.arclength.end(), s);
      size_t piece = static_cast<size_t>(std::max<long>(0, (it - line.arclength.begin()) - 2));
      return at_arclength(line, s, piece);
    }
    const double total = loop_arclength_.back();
    double s = std::fmod(t.s, total);
    if (s < 0) s += total;
    const auto it = std::upper_bound(loop_arclength_.begin(), loop_arclength_.end(), s);
    const long k = std::clamp<long>((it - loop_arclength_.begin()) - 1, 0, static_cast<long>(mesh_.loop.size()) - 1);
    const double len = loop_arclength_[k + 1] - loop_arclength_[k];
    const double u = len > 0 ? std::clamp((s - loop_arclength_[k]) / len, 0.0, 1.0) : 0.0;
    const int h = mesh_.loop[k];
    Bary b{0, 0, 0};
    b[h % 3] = 1 - u;
    b[(h + 1) % 3] = u;
    return nudged(CheckMesh::face_of(h), b);
  }
  Target target_of(const Candidate& c) const {
    const Sample& y = groups_[c.group].samples[c.sample];
    if (c.group < static_cast<int>(tiling_.curves.size())) return {c.group, y.polyline, y.arclength};
    const long k = std::min(static_cast<long>(y.loop_pos), static_cast<long>(mesh_.loop.size()) - 1);
    return {c.group, 0, loop_arclength_[k] + (y.loop_pos - k) * (loop_arclength_[k + 1] - loop_arclength_[k])};
  }

  // Side `slot` of x measured again where its coarse figure m lies in the undecided band,
  // against the neighbours resampled at spacing h' = h / kRefinement within h of every target
  // t with d(x, t) ≤ m + h/2 (the nearest point lies within h/2 of one of those), then again
  // with h' in place of h. Each level's figure m' satisfies d ≤ m' ≤ d + h'/2 (up to the
  // nudges). Returns the figure and its group.
  //
  // The tree holds true distances for every refined target u closer than m, so that a failure
  // stays certain: it covers the faces of every path of length ≤ m from x to such a u. Each
  // point p of such a path has |p − x| + |p − u| ≤ m, and u lies within arclength
  // kRefinedReach · h (so within that Euclidean distance, plus the nudges) of a coarse target
  // t, so the faces kept by the ellipsoid test with t, radius m and that reach contain the
  // path (docs/algorithm.md §14.1). Targets at least m away cannot lower the figure.
  std::pair<double, int> refined(const Sample& x, const Slot& slot, double m, int group) {
    std::vector<Candidate> coarse;
    collect(slot, x.pos, m + hn_, coarse);
    std::array<SideState, 2> reach;
    reach[0].candidates = coarse;
    reach[0].U = m + kRefinedReach * hn_ + 4 * nudge_;
    thin(reach[0]);
    reach[1].resolved = true;
    std::vector<int> region;
    region_of(x, reach, region);
    oracle_.build(region, x.face, x.bary);
    ++report_.width_figures.trees;
    std::vector<std::pair<Target, double>> near;  // targets and their distances
    for (const Candidate& c : coarse) {
      const Sample& y = groups_[c.group].samples[c.sample];
      const double d = oracle_.distance(y.face, y.bary);
      ++report_.width_figures.queries;
      if (d >= 0) near.push_back({target_of(c), d});
    }
    double best = m, spacing = hn_;
    for (const auto& [t, d] : near)
      if (d < best) best = d, group = t.group;
    for (int level = 0; level < kRefinementLevels; ++level) {
      const double fine = spacing / kRefinement;
      std::vector<std::pair<Target, double>> next;
      for (const auto& [t, d] : near) {
        if (d > best + spacing / 2) continue;
        for (int j = -kRefinement; j <= kRefinement; ++j) {
          const Target u{t.group, t.polyline, t.s + j * fine};
          const std::optional<Sample> y = target_at(u);
          if (!y) continue;
          const double e = oracle_.distance(y->face, y->bary);
          ++report_.width_figures.queries;
          if (e >= 0) next.push_back({u, e});
        }
      }
      for (const auto& [t, d] : next)
        if (d < best) best = d, group = t.group;
      near = std::move(next);
      spacing = fine;
    }
    return {best, group};
  }

  std::string neighbour_name(int group) const {
    if (group < 0) return "nothing";
    if (group == static_cast<int>(groups_.size()) - 1) return "the boundary";
    return "curve " + std::to_string(tiling_.curves[group].id);
  }

  const CheckMesh& mesh_;
  const Tiling& tiling_;
  const CheckOptions& options_;
  CheckReport& report_;
  RegionShortestPaths oracle_;
  std::vector<Group> groups_;
  std::vector<int> face_mark_;
  std::vector<double> loop_arclength_;   // along the boundary loop, per halfedge start (+ total)
  int stamp_ = 0;
  double delta_ = 0, h_ = 0, hn_ = 0, rho_ = 0, cell_ = 0, loop_length_ = 0;
  double nudge_ = 0;
};

// The summary's note on severed curves: their joints, each a sample held to δ, and the
// thesis' one-way figure beside the two-way one.
std::string joints_text(const CheckReport::WidthFigures& fig) {
  if (fig.samples_at_joints == 0) return "";
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "; %ld joints of severed curves, each a sample held to δ (worst d/δ there %.6f); one way "
                "(each curve to its source, thesis Fig. 5.1): worst d/δ = %.6f",
                fig.samples_at_joints, fig.worst_joint_ratio, fig.one_way_worst_ratio);
  return buf;
}

void WidthChecker::run() {
  CheckReport::WidthFigures& fig = report_.width_figures;
  FailureLog log{report_.width, options_.max_failures_listed};
  build_groups();

  struct Result {
    double d;
    bool beyond;
    int group;
  };
  struct Run {
    int curve, polyline, slot;
    std::vector<std::pair<Sample, Result>> samples;
  };
  std::vector<Run> failing;
  double worst = -1;

  // Sample every curve first, so that the nudge bound ν is final before any decision.
  const int nc = static_cast<int>(tiling_.curves.size());
  std::vector<std::array<Slot, 2>> slots(nc);
  std::vector<std::vector<std::vector<Sample>>> sources(nc);
  for (int c = 0; c < nc; ++c) {
    slots[c] = slots_of(c);
    const TCurve& curve = tiling_.curves[c];
    sources[c].resize(curve.polylines.size());
    for (size_t k = 0; k < curve.polylines.size(); ++k)
      sample_polyline(curve.polylines[k], static_cast<int>(k), h_, sources[c][k], true);
  }
  // Thresholds: see the file comment (a failure is certain, never an artefact). A figure
  // above `refine_above` and at most `coarse` is measured again (refined); a sample fails
  // when its final figure exceeds `refine_above`, the threshold of the finest spacing.
  const double coarse = delta_ + 0.5 * hn_ + 2 * nudge_;
  const double finest = hn_ / std::pow(static_cast<double>(kRefinement), kRefinementLevels);
  const double refine_above = delta_ + 0.5 * finest + 2 * nudge_;
  std::array<SideState, 2> sides;
  for (int c = 0; c < nc; ++c) {
    const TCurve& curve = tiling_.curves[c];
    for (size_t k = 0; k < curve.polylines.size(); ++k) {
      Run open[2] = {{c, static_cast<int>(k), 0, {}}, {c, static_cast<int>(k), 1, {}}};
      for (const Sample& x : sources[c][k]) {
        ++fig.samples;
        const bool ends_at_joint = k + 1 < curve.polylines.size() && &x == &sources[c][k].back();
        const bool starts_at_joint = k > 0 && &x == &sources[c][k].front();
        if (ends_at_joint) ++fig.samples_at_joints;
        measure(x, slots[c], sides);
        for (int s = 0; s < 2; ++s)
          if (!slots[c][s].open && !sides[s].beyond && sides[s].d > refine_above && sides[s].d <= coarse) {
            std::tie(sides[s].d, sides[s].group) = refined(x, slots[c][s], sides[s].d, sides[s].group);
            ++fig.samples_refined;
          }
        if (ends_at_joint || starts_at_joint)
          for (const SideState& side : sides)
            if (!side.beyond) fig.worst_joint_ratio = std::max(fig.worst_joint_ratio, side.d / delta_);
        // slots[0] of a curve with a parent is its inward side, towards its source (slots_of).
        if (curve.parent >= 0 && !sides[0].beyond)
          fig.one_way_worst_ratio = std::max(fig.one_way_worst_ratio, sides[0].d / delta_);
        for (int s = 0; s < 2; ++s) {
          if (slots[c][s].open) continue;
          const Result r{sides[s].d, sides[s].beyond, sides[s].group};
          if (r.d > worst) {
            worst = r.d;
            fig.worst_ratio = worst / delta_;
            fig.worst_beyond_search = r.beyond;
            fig.worst_where = {curve.id, static_cast<int>(k), -1, x.arclength, to_array(x.original)};
            fig.worst_side = slots[c][s].label_side;
            fig.worst_neighbour = slots[c][s].label + ": " + neighbour_name(r.group);
          }
          if (r.beyond || r.d > refine_above) {
            open[s].samples.push_back({x, r});
          } else if (!open[s].samples.empty()) {
            failing.push_back(open[s]);
            open[s].samples.clear();
          }
        }
      }
      for (Run& r : open)
        if (!r.samples.empty()) failing.push_back(r);
    }
  }

  fig.width = delta_;
  fig.sample_spacing = h_;
  fig.neighbour_spacing = hn_;
  fig.nudge = nudge_;
  fig.tolerance = 0.5 * (h_ + finest) + 4 * nudge_;
  fig.refined_spacing = finest;

  for (const Run& run : failing) {
    const TCurve& curve = tiling_.curves[run.curve];
    const Slot& slot = slots[run.curve][run.slot];
    const auto worst_it = std::max_element(run.samples.begin(), run.samples.end(), [](auto& a, auto& b) {
      return a.second.d < b.second.d;
    });
    const Sample& w = worst_it->first;
    const Result& r = worst_it->second;
    char buf[512];
    if (r.beyond)
      std::snprintf(buf, sizeof buf,
                    "width: curve %ld %s: no neighbour within %.4g δ (searched to %.6g) for arclength "
                    "%.6g..%.6g of segments[%d], e.g. at s = %.6g, xyz %s",
                    curve.id, slot.label.c_str(), options_.search_radius, rho_,
                    run.samples.front().first.arclength, run.samples.back().first.arclength,
                    run.polyline, w.arclength, xyz_text(w.original).c_str());
    else
      std::snprintf(buf, sizeof buf,
                    "width: curve %ld %s: d/δ up to %.6f (d = %.6g to %s) for arclength %.6g..%.6g "
                    "of segments[%d]; worst at s = %.6g, xyz %s",
                    curve.id, slot.label.c_str(), r.d / delta_, r.d,
                    neighbour_name(r.group).c_str(), run.samples.front().first.arclength,
                    run.samples.back().first.arclength, run.polyline, w.arclength,
                    xyz_text(w.original).c_str());
    log.add(buf);
  }
  // The report counts each failing run once; the figure line says how many samples failed.
  char summary[640];
  std::snprintf(summary, sizeof summary,
                "worst d/δ = %s%.6f at curve %ld segments[%d] s = %.6g xyz %s (%s); δ = %.6g; "
                "tolerance ±%.3g (h = %.3g, h_N = %.3g, refined to %.3g at %ld samples, nudge %.2g); %ld samples, "
                "%ld trees%s",
                fig.worst_beyond_search ? ">" : "", fig.worst_ratio, fig.worst_where.curve,
                fig.worst_where.polyline, fig.worst_where.arclength,
                xyz_text({fig.worst_where.xyz[0], fig.worst_where.xyz[1], fig.worst_where.xyz[2]}).c_str(),
                fig.worst_neighbour.c_str(), delta_, fig.tolerance, h_, hn_, fig.refined_spacing,
                fig.samples_refined, nudge_, fig.samples,
                fig.trees, joints_text(fig).c_str());
  report_.width.summary = summary;
}

}  // namespace

void check_width(const CheckMesh& mesh, const Tiling& tiling, CheckReport& report,
                 const CheckOptions& options) {
  if (tiling.curves.empty() || mesh.num_faces() == 0) {
    report.width.summary = "no curves";
    return;
  }
  WidthChecker(mesh, tiling, options, report).run();
}

}  // namespace straightstrip::check_detail
