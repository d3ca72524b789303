// Crossing check of the tiling verifier (docs/algorithm.md §1, §4–5): no two curves
// cross, no curve crosses itself, and curves touch in the interior only with severing.
//
// Decided combinatorially where the file allows it, so that no construction's rounding can
// hide a crossing:
// - Points of the file that coincide (the same vertex, or the same edge with parameters
//   within the position tolerance η, or face points within η) form one *location*. Where
//   two polylines share a location, their directions there are ordered around it (the fan of
//   a vertex, the two faces of an edge unfolded, the face plane): one polyline's two
//   directions interleaving with the other's is a crossing, anything else a touch.
// - Inside a face, a piece of polyline running from boundary to boundary of the face is a
//   chord; two chords with four distinct end locations cross exactly when their ends
//   interleave along the face's boundary (compared by corner and edge parameter, i.e. by
//   the file's own numbers).
// - A piece running along an edge is counted at every location of another curve strictly
//   inside it, and a piece ending inside a face (the user's point, a severed end) is tested
//   geometrically in the face's plane, contacts within η becoming locations too.
// Curves meeting on the mesh boundary (where they end) are always allowed.
#include "check/check_internal.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numbers>

namespace straightstrip::check_detail {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

struct Ref {
  int c = -1, k = -1;
  long i = -1;
};

struct Location {
  TPoint::Kind kind = TPoint::Kind::vertex;
  int v = -1;          // vertex
  int lo = -1, hi = -1;  // edge, lo < hi
  int f = -1;          // face
  bool boundary = false;
  const TPoint* at = nullptr;  // a file point at this location (for messages)
};

struct Dir {
  const TPoint* q = nullptr;  // the other end of the piece
  int face = -1;              // a face holding the piece
  double length = 0;
};

struct Visit {
  int c = -1, k = -1;
  long lo = 0, hi = 0;        // point indices covered (a point: lo = hi; a piece: i, i + 1)
  const TPoint* at = nullptr; // where the visit is measured from
  std::vector<Dir> dirs;
};

struct PieceInfo {
  Ref ref;
  const TPoint* p = nullptr;
  const TPoint* q = nullptr;
  int loc_p = -1, loc_q = -1;
  bool along_edge = false;
  int face = -1;  // chords and face-point pieces: their face
};

std::string fmt(const char* format, auto... args) {
  char buf[640];
  std::snprintf(buf, sizeof buf, format, args...);
  return buf;
}

double orient(P2 a, P2 b, P2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

double segment_point_distance(P2 a, P2 b, P2 p) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double u = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  u = std::clamp(u, 0.0, 1.0);
  return std::hypot(p.x - (a.x + u * dx), p.y - (a.y + u * dy));
}

class CrossingChecker {
 public:
  CrossingChecker(const CheckMesh& mesh, const Tiling& tiling, CheckReport& report,
                  const CheckOptions& options)
      : mesh_(mesh), tiling_(tiling), report_(report), log_{report.crossings, options.max_failures_listed} {}

  void run() {
    locate();
    collect_pieces();
    real_visits();
    along_edge_visits();
    face_tests();
    classify_locations();
    const auto& fig = report_.crossing_figures;
    report_.crossings.summary =
        fmt("%ld crossings, %ld interior touchings (%s), %ld boundary contacts; %ld pieces examined; "
            "points within η = %.2g are one location",
            fig.crossings, fig.touchings, tiling_.severing ? "allowed: severing is on" : "not allowed: severing is off",
            fig.boundary_contacts, fig.pieces, mesh_.eta);
  }

 private:
  const TPoint& point(const Ref& r) const { return tiling_.curves[r.c].polylines[r.k].points[r.i]; }
  double edge_param(const TPoint& p, int lo) const { return p.a == lo ? p.t : 1 - p.t; }

  int vertex_location(int v) {
    const auto it = vertex_loc_.find(v);
    if (it != vertex_loc_.end()) return it->second;
    Location l;
    l.kind = TPoint::Kind::vertex;
    l.v = v;
    l.boundary = mesh_.boundary_vertex[v] != 0;
    locations_.push_back(l);
    return vertex_loc_[v] = static_cast<int>(locations_.size()) - 1;
  }

  // Assigns every point of the file to a location.
  void locate() {
    std::map<std::pair<int, int>, std::vector<std::pair<double, Ref>>> on_edge;
    std::map<int, std::vector<Ref>> in_face;
    loc_.resize(tiling_.curves.size());
    for (size_t c = 0; c < tiling_.curves.size(); ++c) {
      loc_[c].resize(tiling_.curves[c].polylines.size());
      for (size_t k = 0; k < tiling_.curves[c].polylines.size(); ++k) {
        const auto& pts = tiling_.curves[c].polylines[k].points;
        loc_[c][k].assign(pts.size(), -1);
        for (size_t i = 0; i < pts.size(); ++i) {
          const TPoint& p = pts[i];
          const Ref r{static_cast<int>(c), static_cast<int>(k), static_cast<long>(i)};
          if (p.kind == TPoint::Kind::vertex) {
            loc_[c][k][i] = vertex_location(p.v);
            locations_[loc_[c][k][i]].at = &p;
          } else if (p.kind == TPoint::Kind::edge) {
            const int lo = std::min(p.a, p.b), hi = std::max(p.a, p.b);
            const double s = edge_param(p, lo);
            const double len = distance(mesh_.P[lo], mesh_.P[hi]);
            if (s * len <= mesh_.eta) {
              loc_[c][k][i] = vertex_location(lo);
            } else if ((1 - s) * len <= mesh_.eta) {
              loc_[c][k][i] = vertex_location(hi);
            } else {
              on_edge[{lo, hi}].push_back({s, r});
            }
            if (loc_[c][k][i] >= 0 && !locations_[loc_[c][k][i]].at) locations_[loc_[c][k][i]].at = &p;
          } else {
            in_face[p.f].push_back(r);
          }
        }
      }
    }
    for (auto& [edge, list] : on_edge) {
      std::sort(list.begin(), list.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      const double len = distance(mesh_.P[edge.first], mesh_.P[edge.second]);
      double last = -1;
      int id = -1;
      for (const auto& [s, r] : list) {
        if (id < 0 || (s - last) * len > mesh_.eta) {
          Location l;
          l.kind = TPoint::Kind::edge;
          l.lo = edge.first;
          l.hi = edge.second;
          l.boundary = mesh_.is_boundary_edge(edge.first, edge.second);
          l.at = &point(r);
          locations_.push_back(l);
          id = static_cast<int>(locations_.size()) - 1;
          edge_locs_[edge].push_back({s, id});
        }
        last = s;
        loc_[r.c][r.k][r.i] = id;
      }
    }
    for (auto& [f, list] : in_face) {
      std::vector<int> ids;
      for (const Ref& r : list) {
        int id = -1;
        for (int j : ids)
          if (distance(locations_[j].at->pos, point(r).pos) <= mesh_.eta) id = j;
        if (id < 0) {
          Location l;
          l.kind = TPoint::Kind::face;
          l.f = f;
          l.at = &point(r);
          locations_.push_back(l);
          id = static_cast<int>(locations_.size()) - 1;
          ids.push_back(id);
        }
        loc_[r.c][r.k][r.i] = id;
      }
    }
    visits_.resize(locations_.size());
  }

  // The edge both points lie on, if any (lo < hi).
  std::optional<std::pair<int, int>> shared_edge(const TPoint& p, const TPoint& q) const {
    auto ends = [](const TPoint& x) -> std::vector<int> {
      if (x.kind == TPoint::Kind::vertex) return {x.v};
      if (x.kind == TPoint::Kind::edge) return {x.a, x.b};
      return {};
    };
    const std::vector<int> a = ends(p), b = ends(q);
    if (a.empty() || b.empty()) return std::nullopt;
    std::vector<int> all = a;
    all.insert(all.end(), b.begin(), b.end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    if (all.size() != 2 || !mesh_.is_edge(all[0], all[1])) return std::nullopt;
    return std::make_pair(all[0], all[1]);
  }

  void collect_pieces() {
    by_face_.resize(mesh_.num_faces());
    for (size_t c = 0; c < tiling_.curves.size(); ++c)
      for (size_t k = 0; k < tiling_.curves[c].polylines.size(); ++k) {
        const auto& pts = tiling_.curves[c].polylines[k].points;
        for (size_t i = 0; i + 1 < pts.size(); ++i) {
          const std::vector<int> faces = common_faces(pts[i], pts[i + 1]);
          if (faces.empty()) continue;  // a structure failure
          if (distance(pts[i].pos, pts[i + 1].pos) <= mesh_.eta) continue;  // repeated point
          PieceInfo piece;
          piece.ref = {static_cast<int>(c), static_cast<int>(k), static_cast<long>(i)};
          piece.p = &pts[i];
          piece.q = &pts[i + 1];
          piece.loc_p = loc_[c][k][i];
          piece.loc_q = loc_[c][k][i + 1];
          const auto edge = shared_edge(pts[i], pts[i + 1]);
          piece.along_edge = edge.has_value();
          piece.face = faces.front();
          const int id = static_cast<int>(pieces_.size());
          pieces_.push_back(piece);
          if (edge) along_[*edge].push_back(id);
          for (int f : faces) by_face_[f].push_back(id);
          ++report_.crossing_figures.pieces;
        }
      }
  }

  Dir dir_to(const TPoint& from, const TPoint& to) const {
    const std::vector<int> faces = common_faces(from, to);
    return {&to, faces.empty() ? -1 : faces.front(), distance(from.pos, to.pos)};
  }

  void real_visits() {
    for (size_t c = 0; c < tiling_.curves.size(); ++c)
      for (size_t k = 0; k < tiling_.curves[c].polylines.size(); ++k) {
        const auto& pts = tiling_.curves[c].polylines[k].points;
        for (size_t i = 0; i < pts.size(); ++i) {
          Visit v{static_cast<int>(c), static_cast<int>(k), static_cast<long>(i), static_cast<long>(i), &pts[i], {}};
          for (size_t j : {i - 1, i + 1}) {
            if (j >= pts.size()) continue;  // (i − 1 wraps for i = 0)
            const Dir d = dir_to(pts[i], pts[j]);
            if (d.face >= 0 && d.length > mesh_.eta) v.dirs.push_back(d);
          }
          visits_[loc_[c][k][i]].push_back(v);
        }
      }
  }

  // A piece along an edge passes through every location strictly inside it.
  void along_edge_visits() {
    for (const auto& [edge, ids] : along_) {
      const auto it = edge_locs_.find(edge);
      if (it == edge_locs_.end()) continue;
      const double len = distance(mesh_.P[edge.first], mesh_.P[edge.second]);
      const int from = edge.first;  // a lambda may not capture a structured binding before C++20 in clang 14
      for (int id : ids) {
        const PieceInfo& piece = pieces_[id];
        auto param = [&](const TPoint& x) {
          if (x.kind == TPoint::Kind::vertex) return x.v == from ? 0.0 : 1.0;
          return edge_param(x, from);
        };
        double s0 = param(*piece.p), s1 = param(*piece.q);
        if (s0 > s1) std::swap(s0, s1);
        for (const auto& [s, loc] : it->second) {
          if (loc == piece.loc_p || loc == piece.loc_q) continue;
          if ((s - s0) * len <= mesh_.eta || (s1 - s) * len <= mesh_.eta) continue;
          add_piece_visit(piece, loc, locations_[loc].at);
        }
      }
    }
  }

  void add_piece_visit(const PieceInfo& piece, int loc, const TPoint* at) {
    Visit v{piece.ref.c, piece.ref.k, piece.ref.i, piece.ref.i + 1, at, {}};
    v.dirs.push_back({piece.p, piece.face, distance(at->pos, piece.p->pos)});
    v.dirs.push_back({piece.q, piece.face, distance(at->pos, piece.q->pos)});
    visits_[loc].push_back(v);
  }

  // Position on the face's boundary circle: corner k is k, a point on the edge from corner k
  // to corner k + 1 at fraction s is k + s.
  double circle_position(int f, const TPoint& x, int loc) const {
    const Location& l = locations_[loc];
    if (l.kind == TPoint::Kind::vertex) return mesh_.corner(f, l.v);
    const int lo = std::min(x.a, x.b), hi = std::max(x.a, x.b);
    const int i = mesh_.corner(f, lo), j = mesh_.corner(f, hi);
    const double s = edge_param(x, lo);
    return j == (i + 1) % 3 ? i + s : j + (1 - s);
  }

  void record(const PieceInfo& x, const PieceInfo& y, const std::string& where, bool crossing,
              bool boundary) {
    record_refs(x.ref, y.ref, where, crossing, boundary);
  }

  void record_refs(const Ref& x, const Ref& y, const std::string& where, bool crossing, bool boundary) {
    const long a = tiling_.curves[x.c].id, b = tiling_.curves[y.c].id;
    const std::string who = x.c == y.c ? fmt("curve %ld", a) : fmt("curves %ld and %ld", a, b);
    auto& fig = report_.crossing_figures;
    if (boundary) {
      ++fig.boundary_contacts;
      return;
    }
    if (crossing) {
      ++fig.crossings;
      log_.add(fmt("crossings: %s %s %s", who.c_str(), x.c == y.c ? "crosses itself" : "cross",
                   where.c_str()));
      return;
    }
    ++fig.touchings;
    if (!tiling_.severing)
      log_.add(fmt("crossings: %s %s %s; touching is allowed only with severing", who.c_str(),
                   x.c == y.c ? "touches itself" : "touch", where.c_str()));
  }

  // Chords interleaving on a face's boundary; pieces ending inside the face, geometrically.
  void face_tests() {
    for (int f = 0; f < mesh_.num_faces(); ++f) {
      const std::vector<int>& ids = by_face_[f];
      if (ids.size() < 2) continue;
      const std::array<P2, 3> frame = face_frame(mesh_, f);
      auto plane = [&](const TPoint& x) {
        const Bary b = bary_in_face(mesh_, x, f);
        return P2{b[0] * frame[0].x + b[1] * frame[1].x + b[2] * frame[2].x,
                  b[0] * frame[0].y + b[1] * frame[1].y + b[2] * frame[2].y};
      };
      for (size_t m = 0; m < ids.size(); ++m)
        for (size_t n = m + 1; n < ids.size(); ++n) {
          const PieceInfo& x = pieces_[ids[m]];
          const PieceInfo& y = pieces_[ids[n]];
          if (x.loc_p == y.loc_p || x.loc_p == y.loc_q || x.loc_q == y.loc_p || x.loc_q == y.loc_q)
            continue;  // a shared location: decided there
          const bool x_inner = x.p->kind == TPoint::Kind::face || x.q->kind == TPoint::Kind::face;
          const bool y_inner = y.p->kind == TPoint::Kind::face || y.q->kind == TPoint::Kind::face;
          if (!x_inner && !y_inner) {
            if (x.along_edge || y.along_edge) continue;  // along-edge pieces: by location
            double pa = circle_position(f, *x.p, x.loc_p), pb = circle_position(f, *x.q, x.loc_q);
            if (pa > pb) std::swap(pa, pb);
            const double pc = circle_position(f, *y.p, y.loc_p), pd = circle_position(f, *y.q, y.loc_q);
            const bool c_in = pa < pc && pc < pb, d_in = pa < pd && pd < pb;
            if (c_in != d_in) record(x, y, where_inside(f, x, y, plane), true, false);
            continue;
          }
          const P2 A = plane(*x.p), B = plane(*x.q), C = plane(*y.p), D = plane(*y.q);
          const double lab = std::hypot(B.x - A.x, B.y - A.y), lcd = std::hypot(D.x - C.x, D.y - C.y);
          const double o1 = orient(A, B, C) / lab, o2 = orient(A, B, D) / lab;
          const double o3 = orient(C, D, A) / lcd, o4 = orient(C, D, B) / lcd;
          const double eta = mesh_.eta;
          if (o1 * o2 < 0 && o3 * o4 < 0 && std::fabs(o1) > eta && std::fabs(o2) > eta &&
              std::fabs(o3) > eta && std::fabs(o4) > eta) {
            record(x, y, where_inside(f, x, y, plane), true, false);
            continue;
          }
          // Contacts of a face point with the other piece become visits at its location.
          auto contact = [&](const TPoint& e, int loc, const PieceInfo& other, P2 e2, P2 o_a, P2 o_b) {
            if (e.kind != TPoint::Kind::face) return;
            if (segment_point_distance(o_a, o_b, e2) > eta) return;
            add_piece_visit(other, loc, &e);
          };
          contact(*x.p, x.loc_p, y, A, C, D);
          contact(*x.q, x.loc_q, y, B, C, D);
          contact(*y.p, y.loc_p, x, C, A, B);
          contact(*y.q, y.loc_q, x, D, A, B);
        }
    }
  }

  template <class Plane>
  std::string where_inside(int f, const PieceInfo& x, const PieceInfo& y, Plane plane) const {
    // The intersection point of the two pieces' lines, in 3D.
    const P2 A = plane(*x.p), B = plane(*x.q), C = plane(*y.p), D = plane(*y.q);
    const double den = orient(C, D, A) - orient(C, D, B);
    const double u = den != 0 ? orient(C, D, A) / den : 0.5;
    const V3 p = (1 - u) * x.p->pos + u * x.q->pos;
    return fmt("inside face %d, xyz %s (%s and %s)", f, xyz_text(p).c_str(),
               point_path(x.ref.c, x.ref.k, x.ref.i).c_str(),
               point_path(y.ref.c, y.ref.k, y.ref.i).c_str());
  }

  std::string where_location(const Location& l) const {
    const V3 p = l.at ? l.at->pos : V3{};
    switch (l.kind) {
      case TPoint::Kind::vertex: return fmt("at vertex %d, xyz %s", l.v, xyz_text(p).c_str());
      case TPoint::Kind::edge: return fmt("at edge (%d, %d), xyz %s", l.lo, l.hi, xyz_text(p).c_str());
      case TPoint::Kind::face: return fmt("at a point inside face %d, xyz %s", l.f, xyz_text(p).c_str());
    }
    return "";
  }

  // The angular position of a direction around a location, and the full turn there.
  double angle(const Location& l, const Visit& v, const Dir& d, double& period) const {
    switch (l.kind) {
      case TPoint::Kind::vertex:
        period = mesh_.total_angle[l.v];
        return fan_angle(mesh_, l.v, d.face, d.q->pos);
      case TPoint::Kind::edge: {
        period = kTwoPi;
        const Unfolded u = unfold_edge(mesh_, l.lo, l.hi);
        if (!u.ok) return 0;
        const int own_face = d.face == u.f_left || d.face == u.f_right ? d.face : u.f_left;
        const P2 o = unfolded_point(mesh_, u, *v.at, own_face);
        const P2 q = unfolded_point(mesh_, u, *d.q, own_face);
        const double a = std::atan2(q.y - o.y, q.x - o.x);
        return a < 0 ? a + kTwoPi : a;
      }
      case TPoint::Kind::face: {
        period = kTwoPi;
        const std::array<P2, 3> frame = face_frame(mesh_, l.f);
        auto plane = [&](const TPoint& x) {
          const Bary b = bary_in_face(mesh_, x, l.f);
          return P2{b[0] * frame[0].x + b[1] * frame[1].x + b[2] * frame[2].x,
                    b[0] * frame[0].y + b[1] * frame[1].y + b[2] * frame[2].y};
        };
        const P2 o = plane(*v.at), q = plane(*d.q);
        const double a = std::atan2(q.y - o.y, q.x - o.x);
        return a < 0 ? a + kTwoPi : a;
      }
    }
    return 0;
  }

  // Crossing (true) or touching (false) of two visits at one location.
  bool crosses(const Location& l, const Visit& x, const Visit& y) const {
    if (x.dirs.size() != 2 || y.dirs.size() != 2) return false;  // an end touches
    double period = kTwoPi;
    double ax[2], ay[2];
    for (int i = 0; i < 2; ++i) {
      ax[i] = angle(l, x, x.dirs[i], period);
      ay[i] = angle(l, y, y.dirs[i], period);
    }
    auto fwd = [&](double from, double to) {
      double d = std::fmod(to - from, period);
      return d < 0 ? d + period : d;
    };
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const double tol = kAngleTolerance + 2 * mesh_.eta * (1 / x.dirs[i].length + 1 / y.dirs[j].length);
        const double gap = fwd(ax[i], ay[j]);
        if (std::min(gap, period - gap) <= tol) return false;  // they run together: a touch
      }
    const double span = fwd(ax[0], ax[1]);
    const bool in0 = fwd(ax[0], ay[0]) < span, in1 = fwd(ax[0], ay[1]) < span;
    return in0 != in1;
  }

  void classify_locations() {
    for (size_t id = 0; id < locations_.size(); ++id) {
      const std::vector<Visit>& vs = visits_[id];
      if (vs.size() < 2) continue;
      const Location& l = locations_[id];
      // One verdict per pair of polylines here: a crossing if any pair of visits crosses.
      std::map<std::pair<std::pair<int, int>, std::pair<int, int>>, std::pair<bool, std::pair<Ref, Ref>>> pairs;
      for (size_t m = 0; m < vs.size(); ++m)
        for (size_t n = m + 1; n < vs.size(); ++n) {
          const Visit& x = vs[m];
          const Visit& y = vs[n];
          if (x.c == y.c && x.k == y.k && std::max(x.lo, y.lo) - std::min(x.hi, y.hi) <= 1) continue;
          const std::pair<int, int> a{x.c, x.k}, b{y.c, y.k};
          const bool crossing = !l.boundary && crosses(l, x, y);
          auto [it, fresh] = pairs.insert(
              {{std::min(a, b), std::max(a, b)}, {crossing, {{x.c, x.k, x.lo}, {y.c, y.k, y.lo}}}});
          if (!fresh) it->second.first = it->second.first || crossing;
        }
      for (const auto& [key, verdict] : pairs)
        record_refs(verdict.second.first, verdict.second.second, where_location(l), verdict.first, l.boundary);
    }
  }

  const CheckMesh& mesh_;
  const Tiling& tiling_;
  CheckReport& report_;
  FailureLog log_;
  std::vector<Location> locations_;
  std::map<int, int> vertex_loc_;
  std::map<std::pair<int, int>, std::vector<std::pair<double, int>>> edge_locs_;
  std::vector<std::vector<std::vector<int>>> loc_;
  std::vector<PieceInfo> pieces_;
  std::vector<std::vector<int>> by_face_;
  std::map<std::pair<int, int>, std::vector<int>> along_;
  std::vector<std::vector<Visit>> visits_;
};

}  // namespace

void check_crossings(const CheckMesh& mesh, const Tiling& tiling, CheckReport& report,
                     const CheckOptions& options) {
  CrossingChecker(mesh, tiling, report, options).run();
}

}  // namespace straightstrip::check_detail
