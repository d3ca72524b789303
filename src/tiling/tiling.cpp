#include "tiling/tiling.h"

#include "candidates/cross_pieces.h"
#include "mesh/incidence.h"
#include "tiling/last_strip.h"
#include "windows/windows_instantiations.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>

namespace straightstrip {
namespace {
// Relative: how far the strips' face-by-face areas may add up away from the mesh's area.
constexpr double kStripAreaTolerance = 1e-6;

std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}
}  // namespace

namespace {

std::array<double, 3> sub(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
std::array<double, 3> cross3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The arclength along p at each of its points, in double (for reports only).
template <Kernel K>
std::vector<double> arclengths(const Polyline<K>& p) {
  std::vector<double> cum{0};
  for (size_t i = 1; i < p.points.size(); ++i) {
    const auto d = sub(p.points[i].xyz.to_double(), p.points[i - 1].xyz.to_double());
    cum.push_back(cum.back() + std::sqrt(dot3(d, d)));
  }
  return cum;
}

// The other way across the strip (docs/algorithm.md §15): at each joint and each vertex the
// inner curve passes, w = d(x, outer), by the outer candidate's own windows towards the inner
// curve (its right: it runs along U with R on its right), propagated to 2δ so that a point
// farther than δ is measured too. These are where the inner curve bends, so where its distance
// to the outer curve can peak between the outer curve's own samples. Within δ of the inner
// curve's ends, along it, the boundary closes the strip, and no such sample is taken (it would
// measure to the outer curve what the boundary bounds). An output only: decides nothing.
template <Kernel K>
std::vector<std::array<double, 2>> inner_width_samples(const Mesh<K>& mesh, const Polyline<K>& inner,
                                                       std::span<const size_t> joints, const Polyline<K>& outer,
                                                       const Polyline<K>& outer_chain, const typename K::FT& delta) {
  DegeneracyLog quiet;  // these windows decide nothing the tiling records
  WindowStats ws;
  const WindowPropagation<K> back(mesh, outer, -1, delta + delta, quiet, ws);
  std::vector<std::array<double, 2>> out;
  const std::vector<double> cum = arclengths(inner);
  const double reach = K::to_double(delta);
  for (size_t i = 0; i < inner.points.size(); ++i) {
    const double s = cum[i];
    const bool joint = std::binary_search(joints.begin(), joints.end(), i);
    if (!joint && inner.points[i].kind != PointKind::vertex) continue;
    if (s <= reach || cum.back() - s <= reach) continue;
    // A point the outer chain shares (a severed outer curve runs on along the inner one) is
    // not N's to measure (N's windows may not reach it): the strip's width there is zero.
    // Compared in double (the chain holds copies of the inner curve's points; an output only).
    const auto x = inner.points[i].xyz.to_double();
    const auto shared = std::any_of(outer_chain.points.begin(), outer_chain.points.end(), [&](const SurfacePoint<K>& y) {
      const auto q = y.xyz.to_double();
      return q[0] == x[0] && q[1] == x[1] && q[2] == x[2];
    });
    if (shared) {
      out.push_back({s, 0.0});
      continue;
    }
    try {
      if (const auto w = back.distance(inner.points[i])) out.push_back({s, K::to_double(*w)});
    } catch (const UndecidableSign&) {
      // A point exactly on a window's ray that the exact kernel cannot afford to prove so: the
      // sample is left out (a report, not a decision; `check` measures the width).
    }
  }
  return out;
}

// A linear window's unit axis (towards the side) and a vector along its source line in the
// direction of the source, in double, in the plane of its face.
template <Kernel K>
std::array<std::array<double, 3>, 2> strip_frame(const Mesh<K>& mesh, const Window<K>& w, int side) {
  const auto n = mesh.normal(w.face).to_double();
  const auto axis = w.axis.to_double();
  const double inv = K::to_double(w.inv_norm);
  const std::array<double, 3> unit{axis[0] * inv, axis[1] * inv, axis[2] * inv};
  return {unit, side > 0 ? cross3(unit, n) : cross3(n, unit)};
}

// (s, w) samples across the strip from `inner` to `outer`: w = d(y, inner) at each point y of
// the outer curve, from the inner curve's windows; s = the arclength of y's foot on the inner
// curve (linear windows only: a vertex window's foot is its pseudo-source's, not tracked).
template <Kernel K>
std::vector<std::array<double, 2>> width_profile(const Mesh<K>& mesh, const WindowPropagation<K>& W,
                                                 const Polyline<K>& inner, const Polyline<K>& outer, int side) {
  const std::vector<double> cum = arclengths(inner);
  // Where each segment's strip puts its source point along the segment (a point of the line,
  // Window::source_point: its start, or beside a joint under the exact kernel its other end),
  // as arclength from the segment's start; the unfolding of later windows keeps it.
  std::vector<double> offset(inner.points.size(), 0.0);
  for (const Window<K>& w : W.windows()) {
    if (w.origin != WindowOrigin::source_segment || w.kind != WindowKind::linear || w.segment < 0) continue;
    const auto along = strip_frame(mesh, w, side)[1];
    const auto start = inner.points[static_cast<size_t>(w.segment)].xyz.to_double();
    offset[static_cast<size_t>(w.segment)] = dot3(sub(w.source_point.to_double(), start), along) / std::sqrt(dot3(along, along));
  }
  std::vector<std::array<double, 2>> out;
  for (const SurfacePoint<K>& y : outer.points) {
    const auto yd = y.xyz.to_double();
    double best = 1e300, s = -1;
    for (int f : incident_faces(mesh, y)) {
      for (int id : W.windows_in_face(f)) {
        const Window<K>& w = W.windows()[static_cast<size_t>(id)];
        if (w.dominated) continue;
        bool holds = true;  // a point exactly on a window's ray, which the exact kernel cannot
        try {               // prove: on its closed boundary, where its distance still holds
          holds = W.covers(w, y.xyz);
        } catch (const UndecidableSign&) {
        }
        if (!holds) continue;
        const double d = K::to_double(W.window_distance(w, y.xyz));
        if (d >= best) continue;
        best = d;
        s = -1;
        if (w.kind != WindowKind::linear || w.segment < 0) continue;
        const auto [unit, along] = strip_frame(mesh, w, side);
        const std::array<double, 3> foot{yd[0] - d * unit[0], yd[1] - d * unit[1], yd[2] - d * unit[2]};
        const double l = std::sqrt(dot3(along, along));
        s = cum[static_cast<size_t>(w.segment)] + offset[static_cast<size_t>(w.segment)] +
            dot3(sub(foot, w.source_point.to_double()), along) / l;
      }
    }
    if (best < 1e300 && s >= 0) out.push_back({std::min(s, cum.back()), best});
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The next source after a severed neighbour N (oriented along S, its ends on S's segments
// cut[0] and cut[1], −1 for an end on the boundary): S up to N's first end, N, then S on
// from N's last end. N's ends become joints, and S's own joints on the parts kept stay.
template <Kernel K>
SeveredChain<K> severed_chain(const Polyline<K>& S, std::span<const std::size_t> S_joints, const Polyline<K>& N,
                              const std::array<long, 2>& cut) {
  SeveredChain<K> chain;
  if (cut[0] >= 0) {
    chain.points.assign(S.points.begin(), S.points.begin() + cut[0] + 1);
    for (size_t j : S_joints)
      if (j <= static_cast<size_t>(cut[0])) chain.joints.push_back(j);
    chain.joints.push_back(chain.points.size());
  }
  chain.points.insert(chain.points.end(), N.points.begin(), N.points.end());
  if (cut[1] >= 0) {
    chain.joints.push_back(chain.points.size() - 1);
    const size_t base = chain.points.size(), from = static_cast<size_t>(cut[1]) + 1;
    chain.points.insert(chain.points.end(), S.points.begin() + static_cast<long>(from), S.points.end());
    for (size_t j : S_joints)
      if (j >= from) chain.joints.push_back(base + (j - from));
  }
  return chain;
}

// The points of a severed chain that are points of U (N passes through a corner of U, or ends
// at an end of it) on level lines of windows of S's segments the chain keeps, or of segments
// on one straight run with a kept one: the chain's own strips have those level lines again
// (SeveredChain::level_points, upper_bound.cpp). The points are U's own (candidates.cpp puts them
// into N), so they are found by identity. `kept[i]`: the segment of S that the chain's segment
// i lies on (all of it or, at a cut, part of it), −1 for N's segments.
template <Kernel K>
std::vector<LevelPoint> level_points(const Mesh<K>& mesh, const WindowPropagation<K>& W, const UpperBound<K>& U,
                                     const Polyline<K>& S, const Polyline<K>& chain, const std::vector<long>& kept) {
  // The face of each segment of S, where the window engine puts its strip (−1: along an edge,
  // where that face depends on the side; such segments are left out).
  std::vector<int> face(S.points.size() > 0 ? S.points.size() - 1 : 0, -1);
  for (size_t m = 0; m < face.size(); ++m) {
    const auto common = common_faces(mesh, S.points[m], S.points[m + 1]);
    if (common.size() == 1) face[m] = common[0];
  }
  // The halfedges S's strips cross from segment a's face to segment b's along S, when S runs
  // straight between them across edges only; nullopt otherwise.
  auto along_run = [&](size_t a, size_t b) -> std::optional<std::vector<int>> {
    std::vector<int> out;
    const int step = b > a ? 1 : -1;
    for (size_t m = a; m != b; m = static_cast<size_t>(static_cast<long>(m) + step)) {
      const size_t next = static_cast<size_t>(static_cast<long>(m) + step);
      const size_t at = step > 0 ? next : m;  // the point between segments m and next
      const SurfacePoint<K>& X = S.points[at];
      if (X.kind != PointKind::edge || source_bends_at(mesh, S, W.joints(), at) || face[m] < 0 || face[next] < 0)
        return std::nullopt;
      const int h = Mesh<K>::face_of(X.halfedge) == face[next] ? X.halfedge : mesh.twin(X.halfedge);
      if (h < 0 || Mesh<K>::face_of(h) != face[next]) return std::nullopt;
      out.push_back(h);
    }
    return out;
  };
  std::vector<LevelPoint> out;
  for (size_t j = 0; j < chain.points.size(); ++j) {
    for (const auto& polyline : U.polylines) {
      for (const UpperBoundPoint<K>& u : polyline) {
        if (!same_point(u.point.xyz, chain.points[j].xyz)) continue;
        for (const int id : u.level_windows) {
          if (id < 0) continue;
          // The window's development from its strip of S: segment k's face, then its crossings.
          std::vector<int> crossings;
          int at = id;
          while (W.windows()[static_cast<size_t>(at)].parent >= 0) {
            crossings.push_back(W.windows()[static_cast<size_t>(at)].halfedge);
            at = W.windows()[static_cast<size_t>(at)].parent;
          }
          const Window<K>& root = W.windows()[static_cast<size_t>(at)];
          if (root.kind != WindowKind::linear || root.origin != WindowOrigin::source_segment) continue;
          std::reverse(crossings.begin(), crossings.end());
          const size_t k = static_cast<size_t>(root.segment);
          for (size_t i = 0; i < kept.size(); ++i) {
            if (kept[i] < 0 || face[static_cast<size_t>(kept[i])] < 0) continue;
            auto run = along_run(static_cast<size_t>(kept[i]), k);
            if (!run) continue;
            run->insert(run->end(), crossings.begin(), crossings.end());
            LevelPoint lp{j, i, face[static_cast<size_t>(kept[i])], std::move(*run)};
            if (std::none_of(out.begin(), out.end(), [&](const LevelPoint& o) {
                  return o.index == lp.index && o.segment == lp.segment && o.crossings == lp.crossings;
                }))
              out.push_back(std::move(lp));
          }
        }
      }
    }
  }
  return out;
}

// Where U's completion runs farther than δ from the boundary (the bowl, docs/algorithm.md
// §4.1), the candidates tangent to U follow it out of R: the failure names that first.
template <Kernel K>
std::string completion_off_frame(const Mesh<K>& mesh, const UpperBound<K>& U, const typename K::FT& delta) {
  const double reach = completion_reach(mesh, U), d = K::to_double(delta);
  if (reach <= d) return std::string();
  return "its completion along the boundary runs up to " + short_number(reach / d) +
         " δ from the boundary in space, so it does not frame R there (docs/algorithm.md §4.1); ";
}

// Which class a failed search is (docs/algorithm.md §4.1): U closed off the boundary, every
// candidate of the plain search refused for where its ends lie, or some other refusal.
template <Kernel K>
const char* failure_class(const Mesh<K>& mesh, const UpperBound<K>& U, const CandidateStats& plain) {
  auto on_boundary = [&](const SurfacePoint<K>& p) {
    return (p.kind == PointKind::edge && mesh.twin(p.halfedge) < 0) ||
           (p.kind == PointKind::vertex && mesh.is_boundary_vertex(p.vertex));
  };
  const auto closed = std::any_of(U.polylines.begin(), U.polylines.end(), [&](const auto& line) {
    return line.empty() || !on_boundary(line.front().point) || !on_boundary(line.back().point);
  });
  if (closed) return FailureClass::bound_closed;
  return plain.not_spanning == plain.traced ? FailureClass::ends_beyond_bound : FailureClass::no_valid_candidate;
}

}  // namespace

std::string side_curve_name(int side, int curve) {
  return (curve == 0 ? std::string("S") : "curve " + std::to_string(curve) + " out from S") + " on side " +
         std::to_string(side);
}

double estimated_strips(double area, double delta, double source_length) {
  return std::max(2.0, std::ceil(area / (delta * std::max(source_length, 1e-300))) + 2);
}

template <Kernel K>
void tile_side(const Mesh<K>& mesh, const SourceGeodesic<K>& source, const typename K::FT& delta,
               TilingSide<K>& state, const TilingOptions& options,
               const std::function<void(const TilingSide<K>&)>& after_strip) {
  const int side = state.side;
  const double delta_d = K::to_double(delta);
  const double source_length = source.curve.length();
  const int estimate = static_cast<int>(
      std::min<double>(estimated_strips(mesh.area(), delta_d, source_length), std::numeric_limits<int>::max()));
  DegeneracyLog& log = state.log;
  while (!state.finished) {
    const auto t0 = std::chrono::steady_clock::now();
    const int cur = static_cast<int>(state.curves.size());  // the inner curve: the last one, or S
    const std::string cur_name = side_curve_name(side, cur);
    // What a partial tiling file says of a stop (docs/format.md §2): set just before throwing.
    const UpperBound<K>* traced = nullptr;  // this curve's U, once traced
    auto stop = [&](const char* failure_class, const std::string& message) {
      SideFailure<K> f{failure_class, message, cur, {}};
      if (traced) f.upper_bound = traced->polylines;
      state.failure = std::move(f);
    };
    if (static_cast<int>(state.strips.size()) >= options.max_strips_per_side) {
      stop(FailureClass::not_converging, "more than " + std::to_string(options.max_strips_per_side) + " strips");
      throw TilingError("more than " + std::to_string(options.max_strips_per_side) + " strips on side " +
                        std::to_string(side) + ": the tiling does not converge");
    }
    // S is a geodesic; a later curve may be a severed chain, whose joints the windows and whose
    // level points the upper bound are given.
    const SeveredChain<K>* chain = cur == 0 ? nullptr : &state.curves.back().curve;
    const Polyline<K>& inner = chain ? *chain : source.curve;
    const std::span<const std::size_t> inner_joints = chain ? std::span<const std::size_t>(chain->joints)
                                                            : std::span<const std::size_t>();
    const std::span<const LevelPoint> inner_levels = chain ? std::span<const LevelPoint>(chain->level_points)
                                                           : std::span<const LevelPoint>();
    const double inner_length = cur == 0 ? source_length : state.curves.back().length;
    // An exact tie the exact kernel refuses is reported with the stage, side and curve.
    auto at_stage = [&](const char* stage, auto&& run) {
      auto where = [&](const std::exception& e) {
        return std::string(e.what()) + " (" + stage + " of " + cur_name + ")";
      };
      try {
        return run();
      } catch (const UndecidableSign& e) {
        stop(FailureClass::exact_degenerate, where(e));
        throw UndecidableSign(where(e));
      } catch (const WalkError& e) {  // U's completion walk, which cannot be skipped as a candidate can
        stop(FailureClass::walk_failed, where(e));
        throw WalkError(where(e));
      } catch (const UnsupportedVertex& e) {
        stop(FailureClass::unsupported_vertex, where(e));
        throw UnsupportedVertex(where(e));
      }
    };
    TilingStats& stats = state.stats;
    WindowStats ws;
    const WindowPropagation<K> W =
        at_stage("windows", [&] { return propagate_from_source(mesh, inner, side, delta, log, ws, inner_joints); });
    stats.windows += ws.windows_created;
    stats.pseudo_sources += ws.pseudo_sources;
    const UpperBound<K> U =
        at_stage("upper bound", [&] { return trace_upper_bound(mesh, W, inner, side, delta, log, inner_levels); });
    traced = &U;
    TilingStrip strip;
    strip.inner = cur;
    strip.side = side;
    strip.inner_length = inner_length;
    auto strip_done = [&] {
      stats.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (after_strip) after_strip(state);
      if (options.progress) options.progress(static_cast<int>(state.strips.size()), estimate);
    };
    // U reaches the boundary everywhere: every point beyond the curve is within δ of it, and the
    // last strip closes the side if the curve's corners are within δ of the boundary too
    // (docs/algorithm.md §4.2); a corner that is not needs a further curve.
    std::optional<size_t> far_corner;
    if (U.status == UpperBoundStatus::reaches_boundary_everywhere)
      far_corner = at_stage("last strip", [&] { return corner_beyond_boundary_reach(mesh, inner, inner_joints, W, delta,
                                                                                options.severing && options.fallback); });
    if (U.status == UpperBoundStatus::reaches_boundary_everywhere && !far_corner) {
      strip.area = area_between(mesh, inner, Polyline<K>{}, side);
      strip.usage = strip.area / (delta_d * strip.inner_length);
      state.strips.push_back(std::move(strip));
      state.finished = true;
      strip_done();
      break;
    }
    stats.convex_corners += static_cast<long>(U.convex_corners.size());
    auto tally = [&](const CandidateStats& c) {
      stats.candidates_traced += c.traced;
      stats.candidates_valid += c.valid;
      stats.areas_summed += c.areas_summed;
      stats.areas_carried += c.areas_carried;
      stats.butterfly_windows += c.butterfly_windows;
    };
    CandidateStats cs;
    ButterflyCache<K> butterflies;  // for the severed search, if it comes to that
    ButterflyCache<K>* keep = options.severing ? &butterflies : nullptr;
    auto best = at_stage("candidate search", [&] {
      return best_candidate(mesh, inner, W, delta, U, side, log, cs, options.candidates, keep);
    });
    tally(cs);
    CandidateStats severed;  // the second search, with severing
    if (!best && options.severing) {
      CandidateOptions severing = options.candidates;
      severing.sever = true;
      best = at_stage("severed candidate search",
                      [&] { return best_candidate(mesh, inner, W, delta, U, side, log, severed, severing, keep); });
      tally(severed);
    }
    CandidateStats crossed;  // the fallback: pieces through points inside R (docs/algorithm.md §4.3)
    if (!best && options.severing && options.fallback) {
      best = at_stage("fallback candidate search",
                      [&] { return best_cross_piece(mesh, inner, W, delta, U, side, log, crossed, options.candidates); });
      tally(crossed);
    }
    if (!best) {
      // Why each candidate was refused, so that a failure says what to look at.
      auto refusals = [](const CandidateStats& c) {
        return std::to_string(c.not_spanning) + " end beyond U's ends, " + std::to_string(c.outside_region) +
               " leave R" +
               (c.least_excess >= 0 ? " (the nearest by " + short_number(c.least_excess) + " δ)" : std::string()) +
               ", " + std::to_string(c.crossing_source) + " cross S, " + std::to_string(c.crossing_bound) +
               " cross U, " + std::to_string(c.crossing_self) + " cross themselves, " +
               std::to_string(c.rejected_walk) + " could not be traced" +
               (c.area_escaped > 0 ? ", " + std::to_string(c.area_escaped) +
                                         " valid but their face-by-face area escaped the region between the curves"
                                   : std::string()) +
               (c.missed_joint > 0 ? ", " + std::to_string(c.missed_joint) + " pass farther than δ from a joint of S"
                                   : std::string());
      };
      const std::string message = "no valid candidate neighbour beyond " + cur_name +
                        (far_corner ? " (the last strip would leave its point " + std::to_string(*far_corner) +
                                          ", a corner, farther than δ from the boundary)"
                                    : std::string()) +
                        " (its upper bound has " + std::to_string(U.convex_corners.size()) + " convex corners; " +
                        completion_off_frame(mesh, U, delta) +
                        std::to_string(cs.traced) + " candidates traced: " + refusals(cs) + ")" +
                        (options.severing
                             ? ", nor with severing (thesis 3.5): of the " + std::to_string(severed.traced) +
                                   " traced again, " + std::to_string(severed.cut_at_source) +
                                   " crossed S and were cut there, none into a valid piece (" + refusals(severed) +
                                   ")" +
                                   (options.fallback ? ", nor through points inside R: of " +
                                                           std::to_string(crossed.traced) + ", none into a valid piece (" +
                                                           refusals(crossed) + ")"
                                                     : std::string())
                             : std::string(": severing (thesis 3.5) would be needed and is off"));
      stop(failure_class(mesh, U, cs), message);
      throw TilingError(message);
    }
    TilingCurve<K> next;
    next.id = cur + 1;
    next.parent = cur;
    next.side = side;
    static_cast<Polyline<K>&>(next.curve) = best->curve;
    std::array<long, 2> cut = best->on_source;  // segments of `inner` holding N's ends, along U
    if (side < 0) {  // along S
      std::reverse(next.curve.points.begin(), next.curve.points.end());
      std::swap(cut[0], cut[1]);
    }
    next.origin = best->origin;
    if (cut[0] >= 0 || cut[1] >= 0) {
      next.curve = severed_chain(inner, inner_joints, next.curve, cut);
      next.origin += ", severed on curve " + std::to_string(cur);  // join_sides renumbers it
      ++stats.severed_curves;
      // Which segment of `inner` each segment of the chain lies on (severed_chain's layout).
      std::vector<long> kept(next.curve.points.size() - 1, -1);
      if (cut[0] >= 0)
        for (long m = 0; m <= cut[0]; ++m) kept[static_cast<size_t>(m)] = m;
      if (cut[1] >= 0) {
        const long tail = static_cast<long>(inner.points.size()) - 1 - cut[1];  // segments cut[1] ... end
        for (long m = 0; m < tail; ++m) kept[kept.size() - static_cast<size_t>(tail) + static_cast<size_t>(m)] = cut[1] + m;
      }
      next.curve.level_points = level_points(mesh, W, U, inner, next.curve, kept);
    }
    next.length = next.curve.length();
    strip.outer = next.id;
    strip.area = best->area;
    strip.usage = strip.area / (delta_d * strip.inner_length);
    strip.width_profile = at_stage("width profile", [&] {
      auto profile = width_profile(mesh, W, inner, best->curve, side);
      for (const auto& p : inner_width_samples(mesh, inner, inner_joints, best->curve, next.curve, delta))
        profile.push_back(p);
      std::sort(profile.begin(), profile.end());
      return profile;
    });
    for (const auto& p : strip.width_profile) strip.max_width = std::max(strip.max_width, p[1]);
    state.strips.push_back(std::move(strip));
    state.curves.push_back(std::move(next));
    strip_done();
  }
}

namespace {

// The sides' curves and strips, numbered as the tiling numbers them (S first, then side +1's
// curves, then side −1's), with their stats summed; finished or not.
template <Kernel K>
Tiling<K> assemble_sides(const SourceGeodesic<K>& source, const TilingSide<K>& left, const TilingSide<K>& right,
                         DegeneracyLog* log) {
  Tiling<K> T;
  TilingCurve<K> S;
  S.id = 0;
  S.parent = -1;
  S.side = 0;
  static_cast<Polyline<K>&>(S.curve) = source.curve;
  S.length = source.curve.length();
  S.origin = "source geodesic";
  T.curves.push_back(std::move(S));
  for (const TilingSide<K>* s : {&left, &right}) {
    // Side-local numbers (0 = S, i = the i-th curve out) to the tiling's: S stays 0, the
    // side's curves follow those already there.
    const int base = static_cast<int>(T.curves.size()) - 1;
    auto global = [base](int local) { return local <= 0 ? local : local + base; };
    for (TilingCurve<K> c : s->curves) {
      c.id = global(c.id);
      c.parent = global(c.parent);
      if (c.parent > 0) {  // the origin names the parent by its tiling number
        const std::string said = ", severed on curve " + std::to_string(c.parent - base);
        if (c.origin.ends_with(said))
          c.origin.replace(c.origin.size() - said.size(), said.size(), ", severed on curve " + std::to_string(c.parent));
      }
      T.curves.push_back(std::move(c));
    }
    for (TilingStrip strip : s->strips) {
      strip.inner = global(strip.inner);
      strip.outer = strip.outer < 0 ? -1 : global(strip.outer);
      T.strips.push_back(std::move(strip));
    }
    T.stats += s->stats;
    if (log)
      for (const DegeneracyEvent& e : s->log.events()) log->record(e);
  }
  return T;
}

}  // namespace

template <Kernel K>
Tiling<K> partial_tiling(const SourceGeodesic<K>& source, const TilingSide<K>& left, const TilingSide<K>& right) {
  return assemble_sides(source, left, right, nullptr);
}

template <Kernel K>
Tiling<K> join_sides(const Mesh<K>& mesh, const SourceGeodesic<K>& source, const typename K::FT& delta,
                     const TilingSide<K>& left, const TilingSide<K>& right, DegeneracyLog& log) {
  for (const TilingSide<K>* s : {&left, &right})
    if (!s->finished) throw std::logic_error("join_sides: side " + std::to_string(s->side) + " is not finished");
  Tiling<K> T = assemble_sides(source, left, right, &log);
  // The strips partition the mesh: their areas, each summed face by face in double, must add
  // up to its area (to the sums' rounding, 1e-15 relative per face over some thousands of
  // faces, far below this). A strip whose region was measured wrongly would have steered the
  // greedy choice: the tiling is refused rather than written.
  double area_total = 0;
  for (const TilingStrip& s : T.strips) area_total += s.area;
  if (std::abs(area_total - mesh.area()) > kStripAreaTolerance * mesh.area())
    throw TilingError("the strips' areas sum to " + std::to_string(area_total) + ", not the mesh's area " +
                      std::to_string(mesh.area()) + ": a strip's region was measured wrongly (a tracing fault)");
  double inner_total = 0;
  for (const TilingStrip& s : T.strips) inner_total += s.inner_length;
  T.material_usage = mesh.area() / (K::to_double(delta) * inner_total);
  return T;
}

template <Kernel K>
Tiling<K> tile(const Mesh<K>& mesh, const SourceGeodesic<K>& source, const typename K::FT& delta, DegeneracyLog& log,
               const TilingOptions& options) {
  std::array<TilingSide<K>, 2> sides;
  sides[0].side = +1;
  sides[1].side = -1;
  TilingOptions per_side = options;
  for (TilingSide<K>& s : sides) {
    const int before = s.side > 0 ? 0 : static_cast<int>(sides[0].strips.size());
    if (options.progress)
      per_side.progress = [&options, before](int done, int estimate) { options.progress(before + done, estimate); };
    tile_side(mesh, source, delta, s, per_side);
  }
  return join_sides(mesh, source, delta, sides[0], sides[1], log);
}

#define STRAIGHTSTRIP_INSTANTIATE_TILING(K)                                                                       \
  template void tile_side<K>(const Mesh<K>&, const SourceGeodesic<K>&, const K::FT&, TilingSide<K>&,                 \
                             const TilingOptions&, const std::function<void(const TilingSide<K>&)>&);                \
  template Tiling<K> join_sides<K>(const Mesh<K>&, const SourceGeodesic<K>&, const K::FT&, const TilingSide<K>&,    \
                                   const TilingSide<K>&, DegeneracyLog&);                                          \
  template Tiling<K> partial_tiling<K>(const SourceGeodesic<K>&, const TilingSide<K>&, const TilingSide<K>&);
STRAIGHTSTRIP_INSTANTIATE_TILING(DoubleKernel)
STRAIGHTSTRIP_INSTANTIATE_TILING(ExactKernel)

template Tiling<DoubleKernel> tile<DoubleKernel>(const Mesh<DoubleKernel>&, const SourceGeodesic<DoubleKernel>&,
                                                 const DoubleKernel::FT&, DegeneracyLog&, const TilingOptions&);
template Tiling<ExactKernel> tile<ExactKernel>(const Mesh<ExactKernel>&, const SourceGeodesic<ExactKernel>&,
                                               const ExactKernel::FT&, DegeneracyLog&, const TilingOptions&);

}  // namespace straightstrip
