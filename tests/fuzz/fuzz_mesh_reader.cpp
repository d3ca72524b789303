// Fuzz target: the mesh readers with validation and a walk (docs/algorithm.md §0; thesis 3.1
// for the walk), as `straightstrip walk FILE` runs them under the double kernel.
//
// Every input is read by every reader in kReaders; what a reader accepts is validated
// (build_disk_topology, then the numerical sanity checks) and walked from its bounding-box
// centre, as the command's defaults do. Each step must end in a value or a clean refusal.
#include "fuzz_target.h"

#include "mesh/mesh.h"
#include "mesh/numerical_sanity.h"
#include "mesh/topology.h"

#include <array>
#include <sstream>

namespace ss = straightstrip;

namespace {

struct Reader {
  const char* name;
  ss::RawMesh (*read)(std::istream&, const std::string&);
};
// One line per format.
constexpr std::array kReaders{
    Reader{"off", ss::read_off},
    Reader{"obj", ss::read_obj},
    Reader{"ply", ss::read_ply},
};

std::array<ss::InputNumber, 3> bounding_box_centre(const ss::RawMesh& raw) {
  std::array<ss::InputNumber, 3> out;
  for (int k = 0; k < 3; ++k) {
    double lo = raw.points[0][k].nearest, hi = lo;
    for (const auto& p : raw.points) lo = std::min(lo, p[k].nearest), hi = std::max(hi, p[k].nearest);
    out[k] = ss::InputNumber::from_double(lo / 2 + hi / 2);  // halves first: no overflow
  }
  return out;
}

void read_validate_walk(const Reader& reader, const std::string& bytes) {
  std::istringstream in(bytes);
  ss::RawMesh raw = reader.read(in, std::string("fuzz.") + reader.name);
  ss::Topology topology = ss::build_disk_topology(raw);
  ss::GeometryLimits limits;
  limits.min_corner_angle = ss::min_corner_angle_for(false);
  ss::check_geometry_scale(raw, topology, limits);
  const auto point = bounding_box_centre(raw);
  const std::array<ss::InputNumber, 3> direction{ss::InputNumber::from_double(1), ss::InputNumber::from_double(0),
                                                 ss::InputNumber::from_double(0)};
  const ss::Mesh<ss::DoubleKernel> mesh(std::move(raw), std::move(topology));
  ss::DegeneracyLog log;
  ss::trace_source_geodesic(mesh, point, direction, log);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = ss::fuzz::as_text(data, size);
  for (const Reader& reader : kReaders)
    ss::fuzz::expect_clean_refusal(reader.name, [&] { read_validate_walk(reader, bytes); });
  return 0;
}
