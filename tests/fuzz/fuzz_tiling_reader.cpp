// Fuzz target: `check`'s tiling-file reader and the checks it feeds (docs/format.md §2-3;
// src/check/tiling_reader.cpp), against the mesh the seed files were made on.
//
// The mesh is tests/fuzz/tiling_reader_mesh.off (a 50-face grid, `gen grid --faces 50`);
// a JSON that does not parse is refused as `check` refuses it, anything else goes through
// check_tiling, which must report or refuse with an InputError.
#include "fuzz_target.h"

#include "check/check.h"
#include "mesh/topology.h"

#include <nlohmann/json.hpp>

namespace ss = straightstrip;

namespace {

struct CheckedMesh {
  ss::RawMesh raw;
  ss::Topology topology;
};

const CheckedMesh& the_mesh() {
  static const CheckedMesh mesh = [] {
    CheckedMesh m;
    m.raw = ss::read_mesh(STRAIGHTSTRIP_FUZZ_DIR "/tiling_reader_mesh.off");
    m.topology = ss::build_disk_topology(m.raw);
    return m;
  }();
  return mesh;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const CheckedMesh& mesh = the_mesh();
  nlohmann::json tiling;
  try {
    tiling = nlohmann::json::parse(data, data + size);
  } catch (const nlohmann::json::exception&) {
    return 0;  // `check`: "not a JSON document", exit 2
  }
  ss::fuzz::expect_clean_refusal("check", [&] { ss::check_tiling(mesh.raw, mesh.topology, tiling); });
  return 0;
}
