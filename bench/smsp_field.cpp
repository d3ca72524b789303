// One exact-predicate geodesic field, as the yardstick of a tiling's time (bench/versus_smsp.sh):
// CGAL's Surface_mesh_shortest_path from the face nearest the mesh's bounding-box centre (at its
// centroid), with the distance of every vertex queried. Prints the seconds of the field (the
// tree and the queries; reading the mesh is left out) and the vertex count.
//   smsp_field MESH.off
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <chrono>
#include <iostream>
#include <limits>

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Epick::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Epick, SurfaceMesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;

// The face whose centroid lies nearest the bounding box's centre.
SurfaceMesh::Face_index central_face(const SurfaceMesh& mesh) {
  const auto box = CGAL::bbox_3(mesh.points().begin(), mesh.points().end());
  const Epick::Point_3 centre((box.xmin() + box.xmax()) / 2, (box.ymin() + box.ymax()) / 2,
                              (box.zmin() + box.zmax()) / 2);
  SurfaceMesh::Face_index best;
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto f : mesh.faces()) {
    double x = 0, y = 0, z = 0;
    for (const auto v : mesh.vertices_around_face(mesh.halfedge(f))) {
      x += mesh.point(v).x() / 3;
      y += mesh.point(v).y() / 3;
      z += mesh.point(v).z() / 3;
    }
    const double d = CGAL::to_double(CGAL::squared_distance(centre, Epick::Point_3(x, y, z)));
    if (d < nearest) nearest = d, best = f;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: smsp_field MESH.off\n";
    return 2;
  }
  SurfaceMesh mesh;
  if (!CGAL::IO::read_polygon_mesh(argv[1], mesh) || mesh.is_empty() || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "smsp_field: cannot read a triangle mesh from " << argv[1] << "\n";
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  ShortestPath field(mesh);
  field.add_source_point(central_face(mesh), {{1.0 / 3, 1.0 / 3, 1.0 / 3}});
  field.build_sequence_tree();
  double farthest = 0;
  for (const auto v : mesh.vertices()) farthest = std::max(farthest, field.shortest_distance_to_source_points(v).first);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << seconds << "\t" << mesh.number_of_vertices() << "\t" << farthest << "\n";
  return 0;
}
