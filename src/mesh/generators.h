// Mesh generators: size ladders and analogues of the thesis' test meshes (thesis Table 5.1,
// Fig. 5.1 for the synthetic roof; docs/algorithm.md §14.2 for the analytic shapes).
//
// Each shape is an open disk-like triangle mesh made from a structured grid, sized so that
// its face count is as close as the grid allows to the requested target, deterministic for a
// given (shape, faces, seed, parameters) on every platform (own PRNG and formulas; no
// std::*_distribution), and valid for build_disk_topology.
#pragma once

#include "mesh/raw_mesh.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace straightstrip {

struct ShapeParameter {
  std::string name;
  double default_value;
  std::string meaning;
};

struct ShapeInfo {
  std::string name;
  std::string description;
  std::vector<ShapeParameter> parameters;
};

// Every shape that generate() knows, in the order `straightstrip gen --help` lists them.
const std::vector<ShapeInfo>& shape_catalogue();

// Generates `shape` with about `target_faces` faces. `parameters` overrides the shape's
// defaults by name; an unknown shape or parameter, or a value out of range, throws
// InputError naming it.
RawMesh generate(const std::string& shape, long target_faces, std::uint64_t seed = 1,
                 const std::map<std::string, double>& parameters = {});

}  // namespace straightstrip
