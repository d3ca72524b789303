// Validation of the input as a disk-like triangle mesh and its halfedge connectivity
// (docs/algorithm.md §0; thesis 5.4 for why closed surfaces and holes are refused).
//
// Each check runs over the whole mesh before the next starts, so the error reported is the
// first failing check in the order topology.h lists, and within it the lowest element ids.
// Every check is exact (coordinates compared and crossed as rationals) and the whole
// validation is O(n log n): sorting finds duplicates and edge partners, no pair is tested
// against every other.
#include "mesh/topology.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

namespace straightstrip {

namespace {

// Notes beyond this many triangulated polygons are summarised in one line, so that a quad
// mesh does not bury the other remarks.
constexpr int max_polygon_notes = 10;

class Validator {
 public:
  Validator(const RawMesh& raw, const ValidationOptions& options, std::vector<std::string>* notes)
      : raw_(raw), options_(options), notes_(notes) {}

  Topology run() {
    check_faces();
    triangulate();
    check_duplicate_vertices();
    check_unreferenced_vertices();
    check_zero_area();
    match_edges();
    check_vertex_fans();
    check_connected();
    trace_boundary();
    return std::move(topology_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(raw_.file.empty() ? what : raw_.file + ": " + what);
  }

  std::string vertex(int v) const { return raw_.vertex_name(v); }
  std::string face(int t) const {  // t: a triangle of the topology
    const int f = origin_[t];
    if (raw_.faces[f].size() == 3) return raw_.face_name(f);
    return "triangle " + std::to_string(t - first_triangle_[f]) + " of " + raw_.face_name(f);
  }

  int num_vertices() const { return static_cast<int>(raw_.points.size()); }

  void check_faces() {
    if (raw_.faces.empty()) fail("the mesh has no faces");
    for (size_t f = 0; f < raw_.faces.size(); ++f) {
      const std::vector<int>& ids = raw_.faces[f];
      if (ids.size() < 3)
        fail(raw_.face_name(static_cast<int>(f)) + " has " + std::to_string(ids.size()) +
             (ids.size() == 1 ? " vertex" : " vertices") + "; a face needs at least three");
      std::vector<int> sorted = ids;
      std::sort(sorted.begin(), sorted.end());
      const auto repeated = std::adjacent_find(sorted.begin(), sorted.end());
      if (repeated != sorted.end())
        fail(raw_.face_name(static_cast<int>(f)) + " lists vertex " + std::to_string(*repeated) +
             " more than once");
    }
    for (size_t f = 0; f < raw_.faces.size(); ++f)
      for (int v : raw_.faces[f])
        if (v < 0 || v >= num_vertices())
          fail(raw_.face_name(static_cast<int>(f)) + " refers to vertex " + std::to_string(v) +
               ", but the mesh has " + std::to_string(num_vertices()) + " vertices");
  }

  void triangulate() {
    first_triangle_.resize(raw_.faces.size());
    int polygons = 0;
    long added = 0;
    for (size_t f = 0; f < raw_.faces.size(); ++f) {
      const std::vector<int>& ids = raw_.faces[f];
      const int fi = static_cast<int>(f);
      first_triangle_[f] = static_cast<int>(topology_.faces.size());
      if (ids.size() > 3) {
        if (!options_.triangulate_polygons)
          fail(raw_.face_name(fi) + " is a " + std::to_string(ids.size()) +
               "-gon; only triangles are accepted (use --triangulate to split polygons into "
               "fans)");
        ++polygons;
        added += static_cast<long>(ids.size()) - 3;
        if (notes_ && polygons <= max_polygon_notes)
          notes_->push_back(raw_.face_name(fi) + ": " + std::to_string(ids.size()) +
                            "-gon split into " + std::to_string(ids.size() - 2) + " triangles");
      }
      // A fan from the first corner: the polygon is taken as written, and a non-convex one
      // shows up below as a zero-area or inconsistently oriented triangle.
      for (size_t k = 1; k + 1 < ids.size(); ++k) {
        topology_.faces.push_back({ids[0], ids[k], ids[k + 1]});
        origin_.push_back(fi);
      }
    }
    if (notes_ && polygons > max_polygon_notes)
      notes_->push_back("... " + std::to_string(polygons - max_polygon_notes) +
                        " more polygons split; " + std::to_string(polygons) + " polygons became " +
                        std::to_string(polygons + added) + " triangles in all");
  }

  void check_duplicate_vertices() {
    std::vector<int> order(num_vertices());
    std::iota(order.begin(), order.end(), 0);
    const auto& p = raw_.points;
    const auto compare = [&](int a, int b) {
      for (int k = 0; k < 3; ++k)
        if (const int c = cmp(p[a][k].exact, p[b][k].exact); c != 0) return c < 0;
      return a < b;
    };
    std::sort(order.begin(), order.end(), compare);
    // Report the first vertex, in file order, that repeats an earlier one.
    int duplicate = -1, original = -1;
    size_t group = 0;
    for (size_t i = 1; i <= order.size(); ++i) {
      const bool same = i < order.size() && p[order[i]][0].exact == p[order[group]][0].exact &&
                        p[order[i]][1].exact == p[order[group]][1].exact &&
                        p[order[i]][2].exact == p[order[group]][2].exact;
      if (same) {
        if (duplicate < 0 || order[i] < duplicate) {
          duplicate = order[i];
          original = order[group];
        }
      } else {
        group = i;
      }
    }
    if (duplicate >= 0) {
      const auto& q = p[duplicate];
      fail(vertex(duplicate) + " has the same coordinates as " + vertex(original) + " (" +
           exact_text(q[0].exact) + ", " + exact_text(q[1].exact) + ", " + exact_text(q[2].exact) +
           "); merge them so that their faces share the vertex");
    }
  }

  void check_unreferenced_vertices() {
    std::vector<char> used(num_vertices(), 0);
    for (const auto& t : topology_.faces)
      for (int v : t) used[v] = 1;
    const long unused = std::count(used.begin(), used.end(), 0);
    if (unused == 0) return;
    const int v = static_cast<int>(std::find(used.begin(), used.end(), 0) - used.begin());
    fail(vertex(v) + " is not a corner of any face" +
         (unused > 1 ? " (" + std::to_string(unused) + " vertices are unreferenced)" : ""));
  }

  void check_zero_area() {
    const auto& p = raw_.points;
    mpq_class u[3], w[3];
    for (size_t t = 0; t < topology_.faces.size(); ++t) {
      const auto [a, b, c] = topology_.faces[t];
      for (int k = 0; k < 3; ++k) {
        u[k] = p[b][k].exact - p[a][k].exact;
        w[k] = p[c][k].exact - p[a][k].exact;
      }
      // The corners are collinear exactly when every component of u × w vanishes.
      if (u[1] * w[2] == u[2] * w[1] && u[2] * w[0] == u[0] * w[2] && u[0] * w[1] == u[1] * w[0])
        fail(face(static_cast<int>(t)) + " has zero area: its corners vertex " +
             std::to_string(a) + ", vertex " + std::to_string(b) + " and vertex " +
             std::to_string(c) + " are collinear");
    }
  }

  void match_edges() {
    struct Side {
      int lo, hi, h;
    };
    const int nh = 3 * static_cast<int>(topology_.faces.size());
    std::vector<Side> sides;
    sides.reserve(nh);
    for (int h = 0; h < nh; ++h) {
      const int s = topology_.source(h), t = topology_.target(h);
      sides.push_back({std::min(s, t), std::max(s, t), h});
    }
    std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
      return std::tie(x.lo, x.hi, x.h) < std::tie(y.lo, y.hi, y.h);
    });
    const auto group_end = [&](size_t i) {
      size_t j = i + 1;
      while (j < sides.size() && sides[j].lo == sides[i].lo && sides[j].hi == sides[i].hi) ++j;
      return j;
    };
    const auto edge_name = [](const Side& s) {
      return "edge (" + std::to_string(s.lo) + ", " + std::to_string(s.hi) + ")";
    };
    // All non-manifold edges are reported before any orientation problem, as listed.
    for (size_t i = 0; i < sides.size();) {
      const size_t j = group_end(i);
      if (j - i > 2) {
        std::string faces;
        for (size_t k = i; k < j; ++k)
          faces += (k > i ? ", " : "") + face(Topology::face_of(sides[k].h));
        fail(edge_name(sides[i]) + " is shared by " + std::to_string(j - i) + " faces (" + faces +
             "): the mesh is not a 2-manifold");
      }
      i = j;
    }
    topology_.twin.assign(nh, -1);
    for (size_t i = 0; i < sides.size();) {
      const size_t j = group_end(i);
      if (j - i == 2) {
        const int h = sides[i].h, g = sides[i + 1].h;
        if (topology_.source(h) == topology_.source(g))
          fail(edge_name(sides[i]) + " runs from vertex " + std::to_string(topology_.source(h)) +
               " to vertex " + std::to_string(topology_.target(h)) + " in both " +
               face(Topology::face_of(h)) + " and " + face(Topology::face_of(g)) +
               ": the faces are not consistently oriented");
        topology_.twin[h] = g;
        topology_.twin[g] = h;
      }
      i = j;
    }
  }

  // Faces around v, split into edge-connected fans; each fan as its first outgoing halfedge.
  // Only used to explain a failure, so it may scan the whole mesh.
  std::vector<int> fans_of(int v) const {
    std::vector<int> outgoing;
    for (int h = 0; h < 3 * topology_.num_faces(); ++h)
      if (topology_.source(h) == v) outgoing.push_back(h);
    // Open fans start where the clockwise side is boundary; closed fans anywhere.
    std::stable_partition(outgoing.begin(), outgoing.end(),
                          [&](int h) { return topology_.twin[h] < 0; });
    std::vector<int> fans;
    std::vector<int> seen;
    for (int start : outgoing) {
      if (std::find(seen.begin(), seen.end(), start) != seen.end()) continue;
      fans.push_back(start);
      for (int h = start; h >= 0;) {
        seen.push_back(h);
        h = topology_.ccw_around_source(h);
        if (h == start) break;
      }
    }
    return fans;
  }

  void check_vertex_fans() {
    const int nv = num_vertices();
    const int nh = 3 * topology_.num_faces();
    std::vector<int> degree(nv, 0);
    topology_.vertex_halfedge.assign(nv, -1);
    std::vector<int> boundary_out(nv, -1);
    for (int h = 0; h < nh; ++h) {
      const int v = topology_.source(h);
      ++degree[v];
      if (topology_.vertex_halfedge[v] < 0) topology_.vertex_halfedge[v] = h;
      if (topology_.twin[h] < 0 && boundary_out[v] < 0) boundary_out[v] = h;
    }
    for (int v = 0; v < nv; ++v) {
      if (boundary_out[v] >= 0) topology_.vertex_halfedge[v] = boundary_out[v];
      // Turning counter-clockwise from the start must reach every face at v. From a
      // boundary halfedge the turn stops at the boundary; otherwise it comes back round.
      const int start = topology_.vertex_halfedge[v];
      int visited = 0;
      for (int h = start; h >= 0;) {
        ++visited;
        h = topology_.ccw_around_source(h);
        if (h == start) break;
      }
      if (visited != degree[v]) {
        const std::vector<int> fans = fans_of(v);
        fail(vertex(v) + " is not a manifold vertex: its " + std::to_string(degree[v]) +
             " faces form " + std::to_string(fans.size()) +
             " fans that meet only at the vertex (" + face(Topology::face_of(fans[0])) + " and " +
             face(Topology::face_of(fans[1])) + " are in different fans)");
      }
    }
  }

  void check_connected() {
    const int nf = topology_.num_faces();
    std::vector<int> component(nf, -1);
    int components = 0, second = -1;
    std::vector<int> stack;
    for (int f = 0; f < nf; ++f) {
      if (component[f] >= 0) continue;
      if (components == 1) second = f;
      component[f] = components;
      stack.push_back(f);
      while (!stack.empty()) {
        const int g = stack.back();
        stack.pop_back();
        for (int i = 0; i < 3; ++i) {
          const int t = topology_.twin[3 * g + i];
          if (t >= 0 && component[Topology::face_of(t)] < 0) {
            component[Topology::face_of(t)] = components;
            stack.push_back(Topology::face_of(t));
          }
        }
      }
      ++components;
    }
    if (components > 1)
      fail("the mesh has " + std::to_string(components) + " connected components; " + face(second) +
           " is not connected to " + face(0) + " (a single disk is required)");
  }

  void trace_boundary() {
    const int nh = 3 * topology_.num_faces();
    std::vector<int> boundary;
    for (int h = 0; h < nh; ++h)
      if (topology_.twin[h] < 0) boundary.push_back(h);
    if (boundary.empty())
      fail("the mesh has no boundary: it is a closed surface, and the tiling needs a disk (closed "
           "surfaces are not supported, thesis 5.4)");
    std::vector<char> on_loop(nh, 0);
    // Each boundary vertex has exactly one outgoing boundary halfedge (its fan is single), so
    // the loop continues with the one leaving the current target.
    const auto trace = [&](int start, std::vector<int>* loop) {
      for (int h = start; !on_loop[h]; h = topology_.vertex_halfedge[topology_.target(h)]) {
        on_loop[h] = 1;
        if (loop) loop->push_back(h);
      }
    };
    trace(boundary[0], &topology_.boundary_loop);
    if (topology_.boundary_loop.size() == boundary.size()) {
      check_disk(static_cast<long>(boundary.size()));
      return;
    }
    int loops = 1, second = -1;
    for (int h : boundary)
      if (!on_loop[h]) {
        if (second < 0) second = h;
        trace(h, nullptr);
        ++loops;
      }
    fail("the mesh has " + std::to_string(loops) + " boundary loops; " +
         vertex(topology_.source(second)) +
         " lies on the second one: holes are not supported, thesis 5.4");
  }

  // A connected orientable surface with one boundary loop is a disk unless it has handles:
  // V − E + F = 1 − 2·genus.
  void check_disk(long boundary_edges) {
    const long v = num_vertices();
    const long f = topology_.num_faces();
    const long e = (3 * f + boundary_edges) / 2;
    const long euler = v - e + f;
    if (euler != 1)
      fail("the mesh is not a topological disk: it has one boundary loop but Euler "
           "characteristic " + std::to_string(euler) + " (genus " + std::to_string((1 - euler) / 2) +
           "); handles are not supported, thesis 5.4");
  }

  const RawMesh& raw_;
  const ValidationOptions& options_;
  std::vector<std::string>* notes_;
  Topology topology_;
  std::vector<int> origin_;          // per triangle: the RawMesh face it comes from
  std::vector<int> first_triangle_;  // per RawMesh face: its first triangle
};

}  // namespace

Topology build_disk_topology(const RawMesh& mesh, const ValidationOptions& options,
                             std::vector<std::string>* notes) {
  return Validator(mesh, options, notes).run();
}

}  // namespace straightstrip
