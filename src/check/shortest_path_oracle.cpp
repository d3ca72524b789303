// CGAL's Surface_mesh_shortest_path (Epick) on a face subset, one source per tree
// (docs/algorithm.md §14: several sources in one tree overestimated distances, points exactly on
// edges or vertices were sometimes rooted wrongly, and whole-mesh trees are slow).
//
// The only file of the verifier that includes CGAL's shortest-path headers.
#include "check/shortest_path_oracle.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <stdexcept>

namespace straightstrip::check_detail {
namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Epick::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Epick, SurfaceMesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;

}  // namespace

struct RegionShortestPaths::Impl {
  const CheckMesh& mesh;
  SurfaceMesh submesh;
  std::unique_ptr<ShortestPath> tree;
  std::vector<int> local_vertex;            // per mesh vertex: submesh index, −1 if absent
  std::vector<int> local_face;              // per mesh face: submesh index, −1 if absent
  std::vector<std::array<int, 3>> weight_corner;  // per submesh face: CGAL weight j ↔ corner
  std::vector<int> region;                  // mesh faces of the current region
  std::vector<int> region_vertices;

  explicit Impl(const CheckMesh& m)
      : mesh(m), local_vertex(m.num_vertices(), -1), local_face(m.num_faces(), -1) {}

  // CGAL orders barycentric weights from source(halfedge(f)) (Face_location's documentation);
  // ours follow the face's corners as read.
  ShortestPath::Barycentric_coordinates to_cgal(int f, const Bary& b) const {
    const auto& w = weight_corner[local_face[f]];
    return {{b[w[0]], b[w[1]], b[w[2]]}};
  }

  void clear() {
    tree.reset();
    for (int f : region) local_face[f] = -1;
    for (int v : region_vertices) local_vertex[v] = -1;
    region.clear();
    region_vertices.clear();
    weight_corner.clear();
    submesh = SurfaceMesh();
  }

  // Adds every face around a vertex where the region's faces form more than one fan: the
  // submesh must be a manifold. Enlarging the region never shortens a distance.
  void close_pinches() {
    std::vector<char> in(mesh.num_faces(), 0);
    for (int f : region) in[f] = 1;
    std::vector<int> work;
    for (int f : region)
      for (int v : mesh.F[f]) work.push_back(v);
    while (!work.empty()) {
      const int v = work.back();
      work.pop_back();
      const std::vector<int> fan = mesh.fan(v);
      const int n = static_cast<int>(fan.size());
      const bool closed = !mesh.boundary_vertex[v];
      int runs = 0, in_count = 0;
      for (int i = 0; i < n; ++i) {
        const bool here = in[CheckMesh::face_of(fan[i])] != 0;
        in_count += here;
        const bool before = i > 0 ? in[CheckMesh::face_of(fan[i - 1])] != 0
                                  : (closed ? in[CheckMesh::face_of(fan[n - 1])] != 0 : false);
        if (here && !before) ++runs;
      }
      if (closed && in_count == n) runs = 1;
      if (runs > 1) {
        for (int h : fan) {
          const int f = CheckMesh::face_of(h);
          if (in[f]) continue;
          in[f] = 1;
          region.push_back(f);
          for (int w : mesh.F[f]) work.push_back(w);
        }
      }
    }
  }
};

RegionShortestPaths::RegionShortestPaths(const CheckMesh& mesh)
    : impl_(std::make_unique<Impl>(mesh)) {}
RegionShortestPaths::~RegionShortestPaths() = default;

bool RegionShortestPaths::contains(int f) const { return impl_->local_face[f] >= 0; }
long RegionShortestPaths::region_faces() const { return static_cast<long>(impl_->region.size()); }

void RegionShortestPaths::build(std::vector<int> faces, int source_face, const Bary& source) {
  Impl& m = *impl_;
  m.clear();
  m.region = std::move(faces);
  m.close_pinches();
  const CheckMesh& mesh = m.mesh;
  std::vector<SurfaceMesh::Vertex_index> handle;
  for (int f : m.region)
    for (int v : mesh.F[f])
      if (m.local_vertex[v] < 0) {
        m.local_vertex[v] = static_cast<int>(handle.size());
        m.region_vertices.push_back(v);
        const V3 p = mesh.P[v];
        handle.push_back(m.submesh.add_vertex(Epick::Point_3(p.x, p.y, p.z)));
      }
  // Faces that cannot be linked yet (Surface_mesh refuses a face that would momentarily make
  // a vertex non-manifold) are retried after the others.
  std::vector<int> pending = m.region, retry;
  while (!pending.empty()) {
    retry.clear();
    for (int f : pending) {
      const auto& c = mesh.F[f];
      const auto lf = m.submesh.add_face(handle[m.local_vertex[c[0]]], handle[m.local_vertex[c[1]]],
                                         handle[m.local_vertex[c[2]]]);
      if (lf == SurfaceMesh::null_face()) {
        retry.push_back(f);
        continue;
      }
      m.local_face[f] = static_cast<int>(lf);
    }
    if (retry.size() == pending.size())
      throw std::logic_error("straightstrip check: could not build a shortest-path submesh around face " +
                             std::to_string(source_face));
    pending.swap(retry);
  }
  m.weight_corner.assign(m.submesh.number_of_faces(), {0, 1, 2});
  for (int f : m.region) {
    const SurfaceMesh::Face_index lf(static_cast<SurfaceMesh::size_type>(m.local_face[f]));
    auto h = m.submesh.halfedge(lf);
    for (int j = 0; j < 3; ++j) {
      const int local = static_cast<int>(m.submesh.source(h));
      for (int k = 0; k < 3; ++k)
        if (m.local_vertex[mesh.F[f][k]] == local) m.weight_corner[m.local_face[f]][j] = k;
      h = m.submesh.next(h);
    }
  }
  m.tree = std::make_unique<ShortestPath>(m.submesh);
  m.tree->add_source_point(
      SurfaceMesh::Face_index(static_cast<SurfaceMesh::size_type>(m.local_face[source_face])),
      m.to_cgal(source_face, source));
  m.tree->build_sequence_tree();
}

double RegionShortestPaths::distance(int f, const Bary& b) {
  Impl& m = *impl_;
  if (!m.tree || m.local_face[f] < 0) return -1;
  const auto result = m.tree->shortest_distance_to_source_points(
      SurfaceMesh::Face_index(static_cast<SurfaceMesh::size_type>(m.local_face[f])), m.to_cgal(f, b));
  return result.first;
}

}  // namespace straightstrip::check_detail
