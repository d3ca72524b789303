// The verifier's own view of the mesh: double positions, fans, corner and total
// angles (docs/algorithm.md §0), the boundary loop, areas. Built from Topology::faces and
// Topology::twin alone, so that the checks depend on nothing else of the construction path.
#include "check/check_internal.h"
#include "mesh/mesh_checksum.h"

#include <algorithm>
#include <limits>

namespace straightstrip::check_detail {
namespace {

std::uint64_t key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

}  // namespace

int CheckMesh::halfedge(int a, int b) const {
  const auto it = halfedge_of.find(key(a, b));
  return it == halfedge_of.end() ? -1 : it->second;
}

bool CheckMesh::is_boundary_edge(int a, int b) const {
  const int h = halfedge(a, b) >= 0 ? halfedge(a, b) : halfedge(b, a);
  return h >= 0 && twin[h] < 0;
}

int CheckMesh::corner(int f, int v) const {
  for (int i = 0; i < 3; ++i)
    if (F[f][i] == v) return i;
  return -1;
}

std::vector<int> CheckMesh::fan(int v) const {
  std::vector<int> out;
  const int start = out_halfedge[v];
  if (start < 0) return out;
  int h = start;
  do {
    out.push_back(h);
    h = twin[prev(h)];  // the next outgoing halfedge counter-clockwise
  } while (h >= 0 && h != start && out.size() <= F.size() * 3);
  return out;
}

CheckMesh make_check_mesh(const RawMesh& mesh, const Topology& topology) {
  CheckMesh m;
  m.checksum = mesh_checksum(mesh, topology);
  const int nv = static_cast<int>(mesh.points.size());
  m.P.resize(nv);
  V3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
        std::numeric_limits<double>::max()};
  V3 hi = -1.0 * lo;
  for (int v = 0; v < nv; ++v) {
    m.P[v] = {mesh.points[v][0].nearest, mesh.points[v][1].nearest, mesh.points[v][2].nearest};
    lo = {std::min(lo.x, m.P[v].x), std::min(lo.y, m.P[v].y), std::min(lo.z, m.P[v].z)};
    hi = {std::max(hi.x, m.P[v].x), std::max(hi.y, m.P[v].y), std::max(hi.z, m.P[v].z)};
  }
  m.diagonal = nv > 0 ? distance(lo, hi) : 0;
  m.eta = kPositionTolerance * m.diagonal;
  m.F = topology.faces;
  m.twin = topology.twin;
  const int nh = 3 * m.num_faces();
  m.halfedge_of.reserve(static_cast<size_t>(nh) * 2);
  for (int h = 0; h < nh; ++h) m.halfedge_of[key(m.source(h), m.target(h))] = h;

  m.out_halfedge.assign(nv, -1);
  m.boundary_vertex.assign(nv, 0);
  for (int h = 0; h < nh; ++h) {
    const int s = m.source(h);
    if (m.twin[h] < 0) {
      m.out_halfedge[s] = h;
      m.boundary_vertex[s] = 1;
    } else if (m.out_halfedge[s] < 0) {
      m.out_halfedge[s] = h;
    }
  }

  // Boundary loop: follow boundary halfedges head to tail (each boundary vertex of a disk
  // has exactly one outgoing boundary halfedge, the one stored in out_halfedge).
  m.loop_index.assign(nh, -1);
  for (int h = 0; h < nh; ++h) {
    if (m.twin[h] >= 0) continue;
    int g = h;
    while (g >= 0 && m.loop_index[g] < 0) {
      m.loop_index[g] = static_cast<int>(m.loop.size());
      m.loop.push_back(g);
      g = m.out_halfedge[m.target(g)];
      if (g >= 0 && m.twin[g] >= 0) g = -1;
    }
    break;  // a disk has one loop (topology.h has checked it)
  }

  m.corner_angle.assign(nh, 0);
  m.face_area.assign(m.num_faces(), 0);
  m.total_angle.assign(nv, 0);
  for (int f = 0; f < m.num_faces(); ++f) {
    const V3 a = m.P[m.F[f][0]], b = m.P[m.F[f][1]], c = m.P[m.F[f][2]];
    m.face_area[f] = 0.5 * norm(cross(b - a, c - a));
    m.area += m.face_area[f];
    for (int i = 0; i < 3; ++i) {
      const V3 o = m.P[m.F[f][i]], p = m.P[m.F[f][(i + 1) % 3]], q = m.P[m.F[f][(i + 2) % 3]];
      m.corner_angle[3 * f + i] = angle_between(p - o, q - o);
      m.total_angle[m.F[f][i]] += m.corner_angle[3 * f + i];
    }
  }
  return m;
}

Unfolded unfold_edge(const CheckMesh& mesh, int a, int b) {
  Unfolded u;
  const int hl = mesh.halfedge(a, b), hr = mesh.halfedge(b, a);
  if (hl < 0 || hr < 0) return u;
  const V3 A = mesh.P[a], B = mesh.P[b];
  const double len = distance(A, B);
  if (!(len > 0)) return u;
  const V3 ex = (1 / len) * (B - A);
  for (int side = 0; side < 2; ++side) {
    const int h = side == 0 ? hl : hr;
    const int f = CheckMesh::face_of(h);
    (side == 0 ? u.f_left : u.f_right) = f;
    for (int k = 0; k < 3; ++k) {
      const V3 q = mesh.P[mesh.F[f][k]] - A;
      const double x = dot(q, ex);
      const double y = norm(q - x * ex);
      u.corner[side][k] = {x, side == 0 ? y : -y};
    }
  }
  u.ok = true;
  return u;
}

P2 unfolded_point(const CheckMesh& mesh, const Unfolded& u, const TPoint& p, int f) {
  const int side = f == u.f_left ? 0 : 1;
  const Bary b = bary_in_face(mesh, p, f);
  P2 r{0, 0};
  for (int k = 0; k < 3; ++k) {
    r.x += b[k] * u.corner[side][k].x;
    r.y += b[k] * u.corner[side][k].y;
  }
  return r;
}

std::array<P2, 3> face_frame(const CheckMesh& mesh, int f) {
  const V3 a = mesh.P[mesh.F[f][0]], b = mesh.P[mesh.F[f][1]], c = mesh.P[mesh.F[f][2]];
  const double len = distance(a, b);
  const V3 ex = (1 / len) * (b - a);
  const double x = dot(c - a, ex);
  return {P2{0, 0}, P2{len, 0}, P2{x, norm((c - a) - x * ex)}};
}

std::vector<int> common_faces(const TPoint& p, const TPoint& q) {
  std::vector<int> out;
  for (int f : p.faces)
    if (std::find(q.faces.begin(), q.faces.end(), f) != q.faces.end()) out.push_back(f);
  return out;
}

Bary bary_in_face(const CheckMesh& mesh, const TPoint& p, int f) {
  Bary b{0, 0, 0};
  switch (p.kind) {
    case TPoint::Kind::vertex: {
      const int i = mesh.corner(f, p.v);
      if (i >= 0) b[i] = 1;
      break;
    }
    case TPoint::Kind::edge: {
      const int i = mesh.corner(f, p.a), j = mesh.corner(f, p.b);
      if (i >= 0 && j >= 0) {
        b[i] = 1 - p.t;
        b[j] = p.t;
      }
      break;
    }
    case TPoint::Kind::face: {
      const double s = p.bary[0] + p.bary[1] + p.bary[2];
      if (f == p.f && s != 0) b = {p.bary[0] / s, p.bary[1] / s, p.bary[2] / s};
      break;
    }
  }
  return b;
}

}  // namespace straightstrip::check_detail
