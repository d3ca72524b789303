// Which faces hold a point of the mesh (FORMAT.md's three shapes): the face itself, the one
// or two faces of an edge, or every face round a vertex. Curves of the pipeline are
// polylines whose consecutive points share a face; these say which.
#pragma once

#include "mesh/mesh.h"
#include "mesh/surface_point.h"

#include <algorithm>
#include <vector>

namespace straightstrip {

template <Kernel K>
std::vector<int> incident_faces(const Mesh<K>& mesh, const SurfacePoint<K>& p) {
  if (p.kind == PointKind::face) return {p.face};
  if (p.kind == PointKind::edge) {
    std::vector<int> r{Mesh<K>::face_of(p.halfedge)};
    if (mesh.twin(p.halfedge) >= 0) r.push_back(Mesh<K>::face_of(mesh.twin(p.halfedge)));
    return r;
  }
  std::vector<int> r;
  const int start = mesh.vertex_halfedge(p.vertex);
  for (int h = start;;) {
    r.push_back(Mesh<K>::face_of(h));
    h = mesh.topology().ccw_around_source(h);
    if (h < 0 || h == start) break;
  }
  return r;
}

// The faces holding both points (one, or two when the segment between them runs along an
// edge); empty when they share none.
template <Kernel K>
std::vector<int> common_faces(const Mesh<K>& mesh, const SurfacePoint<K>& p, const SurfacePoint<K>& q) {
  const std::vector<int> a = incident_faces(mesh, p), b = incident_faces(mesh, q);
  std::vector<int> common;
  for (int f : a)
    if (std::find(b.begin(), b.end(), f) != b.end()) common.push_back(f);
  return common;
}

}  // namespace straightstrip
