// The verifier's distance oracle (docs/algorithm.md §14): CGAL's Surface_mesh_shortest_path on
// a subset of the mesh's faces, one source per tree.
//
// Kept behind this plain interface so that CGAL's heavy headers are compiled in one file.
// Callers choose the face subset: distances computed on it are never shorter than on the
// whole mesh, and equal to them for every path that stays inside it.
#pragma once

#include "check/check_internal.h"

#include <memory>
#include <vector>

namespace straightstrip::check_detail {

class RegionShortestPaths {
 public:
  explicit RegionShortestPaths(const CheckMesh& mesh);
  ~RegionShortestPaths();
  RegionShortestPaths(const RegionShortestPaths&) = delete;
  RegionShortestPaths& operator=(const RegionShortestPaths&) = delete;

  // Builds the tree from the source point (f, b) (strictly inside f) on `faces`, a connected
  // set of mesh faces containing f. Faces are added around vertices where the set is pinched
  // (two fans meeting at one vertex), so that the submesh is a manifold; this only enlarges
  // the set.
  void build(std::vector<int> faces, int source_face, const Bary& source);
  // Geodesic distance from the source to (f, b); negative when f is not in the region.
  double distance(int f, const Bary& b);
  bool contains(int f) const;
  long region_faces() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace straightstrip::check_detail
