// The `straightstrip` command: a thin front over the library (STYLE.md: a paper artifact is a
// CLI over a library). Exit status: 0 success, 1 the computation failed for these inputs
// (e.g. the source geodesic crosses itself), 2 bad input (unreadable or invalid files,
// bad arguments), 3 an internal error (a bug: please report it).
#include "check/check.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/generators.h"
#include "mesh/mesh.h"
#include "output/tiling_json.h"
#include "upper_bound/upper_bound.h"
#include "walk/walk.h"
#include "windows/windows.h"
#include "output/width_profile_svg.h"
#include "output/window_svg.h"
#include "tiling/checkpoint.h"
#include "tiling/tiling.h"

#include <CLI/CLI.hpp>

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <set>
#include <string>

namespace ss = straightstrip;

namespace {

constexpr const char* kDefaultShape = "roof";
constexpr long kDefaultFaces = 20000;
// Domes of a tenth of a unit: as undulating as the roof gets before the tiling needs severing
// (thesis 3.5, Fig. 5.1; at the generator's 0.15 no neighbour exists on the fourth curve).
constexpr double kDefaultUndulation = 0.1;

std::array<ss::InputNumber, 3> parse_triple(const std::string& text, const std::string& option) {
  std::array<ss::InputNumber, 3> out;
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t comma = text.find(',', start);
    const bool last = i == 2;
    if ((comma == std::string::npos) != last) {
      throw ss::InputError(option + " '" + text + "' must be three comma-separated numbers x,y,z");
    }
    const std::string part = text.substr(start, last ? std::string::npos : comma - start);
    const auto value = ss::parse_decimal(part);
    if (!value) throw ss::InputError(option + " '" + text + "': '" + part + "' is not a finite decimal number");
    out[i] = *value;
    start = comma + 1;
  }
  return out;
}

std::string triple_text(const std::array<double, 3>& p) {
  return ss::round_trip_text(p[0]) + "," + ss::round_trip_text(p[1]) + "," + ss::round_trip_text(p[2]);
}

nlohmann::json triple_json(const std::array<ss::InputNumber, 3>& p) {
  return nlohmann::json::array({p[0].nearest, p[1].nearest, p[2].nearest});
}

struct WalkArgs {
  std::string mesh;  // empty: the built-in default roof
  std::string point, direction;
  std::string kernel = "double";
  std::string output = "walk.json";
  bool triangulate = false;
  long max_steps = 0;
};

// The built-in default: the synthetic roof, written beside the output so that a viewer can
// open the mesh with the curves.
ss::RawMesh default_mesh(const std::string& output, std::string& written_to) {
  ss::RawMesh raw = ss::generate(kDefaultShape, kDefaultFaces, 1, {{"undulation", kDefaultUndulation}});
  std::filesystem::path dir = std::filesystem::path(output).parent_path();
  written_to = (dir / "default_roof.off").string();
  ss::write_off_file(raw, written_to);
  raw.file = written_to;
  return raw;
}

std::array<ss::InputNumber, 3> bounding_box_centre(const ss::RawMesh& raw) {
  std::array<ss::InputNumber, 3> out;
  for (int k = 0; k < 3; ++k) {
    mpq_class lo = raw.points.at(0)[k].exact, hi = lo;
    for (const auto& p : raw.points) {
      if (p[k].exact < lo) lo = p[k].exact;
      if (p[k].exact > hi) hi = p[k].exact;
    }
    const mpq_class mid = (lo + hi) / 2;
    out[k].exact = mid;
    out[k].nearest = mid.get_d();
  }
  return out;
}

nlohmann::json degeneracy_json(const ss::DegeneracyLog& log, std::map<std::string, long>& by_kind) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : log.events()) {
    out.push_back({{"kind", std::string(ss::to_string(e.kind))},
                   {"vertices", e.vertices},
                   {"faces", e.faces},
                   {"decision", e.decision}});
    ++by_kind[std::string(ss::to_string(e.kind))];
  }
  return out;
}

// The counters every command reports: degenerate events, and how hard the exact kernel had
// to work (signs its double filter could not decide, settled by MPFR intervals, and of
// those the exact zeros proved by CORE).
template <ss::Kernel K>
void add_run_stats(nlohmann::json& stats, const ss::DegeneracyLog& log, const std::map<std::string, long>& by_kind) {
  stats["degenerate_events"] = log.size();
  stats["degenerate_events_by_kind"] = by_kind;
  stats["exact_refined_signs"] = K::is_exact ? ss::ExactReal::refined_signs() : 0;
  stats["exact_field_zeros"] = K::is_exact ? ss::ExactReal::field_zeros() : 0;
  stats["exact_core_signs"] = K::is_exact ? ss::ExactReal::core_signs() : 0;
}

// What every geometric command reads first: the mesh (or the built-in default roof, written
// beside the output), validated, and the user's point and direction.
struct Input {
  std::string mesh_file;
  ss::RawMesh raw;
  ss::Topology topology;
  std::array<ss::InputNumber, 3> point, direction;
};

Input read_input(const std::string& mesh, const std::string& output, bool triangulate, const std::string& point,
                 const std::string& direction) {
  Input in;
  in.mesh_file = mesh;
  in.raw = mesh.empty() ? default_mesh(output, in.mesh_file) : ss::read_mesh(mesh);
  ss::ValidationOptions validation;
  validation.triangulate_polygons = triangulate;
  std::vector<std::string> notes;
  in.topology = ss::build_disk_topology(in.raw, validation, &notes);
  for (const auto& n : notes) std::cerr << "straightstrip: note: " << n << "\n";
  in.point = point.empty() ? bounding_box_centre(in.raw) : parse_triple(point, "--point");
  in.direction = direction.empty() ? parse_triple("1,0,0", "--direction") : parse_triple(direction, "--direction");
  return in;
}

// The input as the geometric commands use it: the mesh under kernel K, with the file it came
// from and the user's point and direction.
template <ss::Kernel K>
struct Loaded {
  std::string mesh_file;
  std::array<ss::InputNumber, 3> point, direction;
  ss::Mesh<K> mesh;
};
template <ss::Kernel K>
Loaded<K> load(Input in) {
  return {in.mesh_file, in.point, in.direction, ss::Mesh<K>(std::move(in.raw), std::move(in.topology))};
}

template <ss::Kernel K>
int run_walk(const WalkArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const Loaded<K> in = load<K>(read_input(args.mesh, args.output, args.triangulate, args.point, args.direction));
  const auto& [mesh_file, point, direction, mesh] = in;

  ss::DegeneracyLog log;
  ss::WalkOptions options;
  options.max_steps = args.max_steps;
  const ss::SourceGeodesic<K> walk = ss::trace_source_geodesic(mesh, point, direction, log, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::map<std::string, long> by_kind;
  const nlohmann::json degeneracies = degeneracy_json(log, by_kind);
  const auto& user = walk.curve.points[walk.user_index];
  nlohmann::json doc = {
      {"format", ss::kTilingFormat},
      {"mesh", ss::mesh_json(mesh, mesh_file)},
      {"parameters",
       {{"width", nullptr},
        {"point", triple_json(point)},
        {"direction", triple_json(direction)},
        {"kernel", std::string(K::name)},
        {"severing", false},
        {"snapped_point", ss::point_json(mesh, user)},
        {"snap_distance", walk.snap_distance},
        {"tangent", walk.direction}}},
      {"curves", nlohmann::json::array({ss::curve_json(mesh, 0, nullptr, 0, walk.curve)})},
      {"strips", nlohmann::json::array()},
      {"material_usage", nullptr},
      {"stats",
       {{"seconds", seconds},
        {"steps", walk.stats.steps},
        {"edge_crossings", walk.stats.edge_crossings},
        {"vertices_crossed", walk.stats.vertices_crossed}}},
      {"degeneracies", degeneracies}};
  add_run_stats<K>(doc["stats"], log, by_kind);

  const std::string obj = ss::sibling_path(args.output, ".obj");
  ss::write_json_file(args.output, doc);
  try {
    ss::write_polylines_obj(obj, {ss::polyline_xyz(walk.curve)}, {"source_geodesic"});
  } catch (...) {
    std::filesystem::remove(args.output);  // no partial output
    throw;
  }
  std::cout << "mesh " << mesh_file << ": " << mesh.num_vertices() << " vertices, " << mesh.num_faces()
            << " faces\n"
            << "source geodesic (" << K::name << " kernel): " << walk.curve.points.size() << " points, length "
            << walk.curve.length() << ", from " << triple_text(user.xyz.to_double()) << " (snapped "
            << walk.snap_distance << ") along " << triple_text(walk.direction) << ", " << log.size()
            << " degenerate events, " << seconds << " s\n"
            << "wrote " << args.output << " and " << obj << "\n";
  return 0;
}


struct BoundArgs {
  std::string mesh;
  std::string point, direction;
  std::string width = "0.1";
  int side = 1;
  std::string kernel = "double";
  std::string output = "bound.json";
  int svg_face = -1;
  int svg_rings = 6;
  bool triangulate = false;
};

ss::InputNumber parse_width(const std::string& text) {
  const auto value = ss::parse_decimal(text);
  if (!value || value->exact <= 0) throw ss::InputError("--width '" + text + "' must be a positive decimal number");
  return *value;
}

template <ss::Kernel K>
int run_bound(const BoundArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const Loaded<K> in = load<K>(read_input(args.mesh, args.output, args.triangulate, args.point, args.direction));
  if (args.side != 1 && args.side != -1) throw ss::InputError("--side must be 1 or -1");
  const auto& [mesh_file, point, direction, mesh] = in;
  const ss::InputNumber width = parse_width(args.width);
  const typename K::FT delta = K::from_input(width);

  ss::DegeneracyLog log;
  const ss::SourceGeodesic<K> walk = ss::trace_source_geodesic(mesh, point, direction, log);
  const auto t1 = std::chrono::steady_clock::now();
  ss::WindowStats wstats;
  const ss::WindowPropagation<K> windows = ss::propagate_from_source(mesh, walk.curve, args.side, delta, log, wstats);
  const auto t2 = std::chrono::steady_clock::now();
  const ss::UpperBound<K> bound = ss::trace_upper_bound(mesh, windows, walk.curve, args.side, delta, log);
  const auto t3 = std::chrono::steady_clock::now();
  auto secs = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };

  nlohmann::json upper = nlohmann::json::array();
  std::vector<std::vector<std::array<double, 3>>> lines{ss::polyline_xyz(walk.curve)};
  std::vector<std::string> names{"source_geodesic"};
  for (size_t c = 0; c < bound.polylines.size(); ++c) {
    std::vector<std::array<double, 3>> line;
    for (const auto& p : bound.polylines[c]) {
      nlohmann::json j = ss::point_json(mesh, p.point);
      j["component"] = c;
      j["completion"] = p.completion;
      upper.push_back(std::move(j));
      line.push_back(p.point.xyz.to_double());
    }
    lines.push_back(std::move(line));
    names.push_back("upper_bound_" + std::to_string(c));
  }
  nlohmann::json corners = nlohmann::json::array();
  auto unit = [](const ss::Vec3<K>& v) {
    auto d = v.to_double();
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    return nlohmann::json::array({d[0] / n, d[1] / n, d[2] / n});
  };
  for (const auto& c : bound.convex_corners) {
    corners.push_back({{"point", ss::point_json(mesh, c.point)},
                       {"component", c.component},
                       {"index", c.index},
                       {"cone", nlohmann::json::array({unit(c.incoming), unit(c.outgoing)})},
                       {"cone_angle", c.cone_angle}});
  }
  std::map<std::string, long> by_kind;
  nlohmann::json degeneracies = degeneracy_json(log, by_kind);
  const bool found = bound.status == ss::UpperBoundStatus::found;
  nlohmann::json doc = {
      {"format", "straightstrip.bound.v1"},
      {"mesh", ss::mesh_json(mesh, mesh_file)},
      {"parameters",
       {{"width", width.nearest},
        {"point", triple_json(point)},
        {"direction", triple_json(direction)},
        {"side", args.side},
        {"kernel", std::string(K::name)}}},
      {"source", ss::curve_json(mesh, 0, nullptr, 0, walk.curve)},
      {"status", found ? "found" : "reaches_boundary_everywhere"},
      {"upper_bound", upper},
      {"convex_corners", corners},
      {"stats",
       {{"seconds", secs(t0, t3)},
        {"seconds_walk", secs(t0, t1)},
        {"seconds_windows", secs(t1, t2)},
        {"seconds_upper_bound", secs(t2, t3)},
        {"windows", wstats.windows_created},
        {"splits", wstats.splits},
        {"spherical_splits", wstats.spherical_splits},
        {"pseudo_sources", wstats.pseudo_sources},
        {"faces_visited", wstats.faces_visited},
        {"peak_windows", wstats.peak_windows},
        {"peak_window_bytes", wstats.peak_windows * sizeof(ss::Window<K>)},
        {"upper_bound_pieces", bound.stats.pieces},
        {"upper_bound_chords", bound.stats.chords},
        {"upper_bound_envelope_switches", bound.stats.envelope_switches},
        {"upper_bound_completion_points", bound.stats.completion_points},
        {"upper_bound_components", bound.components.size()},
        {"upper_bound_gaps", bound.stats.gaps},
        {"convex_corners", bound.convex_corners.size()}}},
      {"degeneracies", degeneracies}};
  add_run_stats<K>(doc["stats"], log, by_kind);

  const std::string obj = ss::sibling_path(args.output, ".obj");
  const std::string svg = ss::sibling_path(args.output, ".svg");
  ss::write_json_file(args.output, doc);
  try {
    ss::write_polylines_obj(obj, lines, names);
    ss::WindowSvgOptions svg_options;
    svg_options.centre_face = args.svg_face;
    svg_options.rings = args.svg_rings;
    ss::write_windows_svg(svg, mesh, windows, walk.curve, bound, svg_options);
  } catch (...) {
    std::filesystem::remove(args.output);  // no partial output
    std::filesystem::remove(obj);
    throw;
  }
  std::cout << "mesh " << mesh_file << ": " << mesh.num_vertices() << " vertices, " << mesh.num_faces() << " faces\n"
            << "upper bound (" << K::name << " kernel, width " << width.nearest << ", side " << args.side << "): ";
  if (found) {
    std::cout << bound.polylines.size() << " component(s), " << upper.size() << " points, "
              << bound.convex_corners.size() << " convex corners";
  } else {
    std::cout << "none: R reaches the mesh boundary everywhere on this side (the side is finished)";
  }
  std::cout << "; " << wstats.windows_created << " windows, " << wstats.pseudo_sources << " pseudo-sources, "
            << secs(t0, t3) << " s\n"
            << "wrote " << args.output << ", " << obj << " and " << svg << "\n";
  return 0;
}

struct TileArgs {
  std::string mesh;
  std::string point, direction;
  std::string width = "0.1";
  std::string kernel = "double";
  std::string output = "tiling.json";
  int directions = 16;
  int max_bends = 1;
  bool triangulate = false;
  bool no_severing = false;
  std::string checkpoint;  // a folder: each side's state after each strip, resumed from when there
  int jobs = 1;            // 2: the two sides in two processes
};

// What a checkpoint belongs to: the mesh file's bytes, every option that changes the tiling,
// and this program's own bytes (a checkpoint of another build would mix two programs' choices).
std::string tile_fingerprint(const TileArgs& args, const std::string& mesh_file, const char* kernel) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bits
  auto mix = [&h](const std::string& bytes) {
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xff) * 1099511628211ull;  // a separator, so that fields cannot run into each other
  };
  auto file = [&](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ss::InputError("cannot read '" + path + "' to fingerprint a checkpoint");
    mix(std::string(std::istreambuf_iterator<char>(in), {}));
  };
  file(mesh_file);
  file("/proc/self/exe");
  for (const std::string& field : {args.point, args.direction, args.width, std::string(kernel),
                                   std::to_string(args.directions), std::to_string(args.max_bends),
                                   std::string(args.triangulate ? "t" : "f"), std::string(args.no_severing ? "t" : "f")})
    mix(field);
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// A failure's message on stderr and its exit status (the top of this file).
int report_failure(const std::exception_ptr& failure) {
  auto error = [](const std::exception& e, int status, const char* advice = "") {
    std::cerr << "straightstrip: error: " << e.what() << advice << "\n";
    return status;
  };
  try {
    std::rethrow_exception(failure);
  } catch (const ss::InputError& e) {
    return error(e, 2);
  } catch (const ss::CheckpointError& e) {
    return error(e, 2);
  } catch (const ss::UndecidableSign& e) {
    return error(e, 1,
                 "; the configuration is exactly degenerate (a symmetry of the mesh?): --kernel double decides it "
                 "within its stated tolerance");
  } catch (const ss::TilingError& e) {
    return error(e, 1);
  } catch (const ss::WalkError& e) {
    return error(e, 1);
  } catch (const ss::UnsupportedVertex& e) {
    return error(e, 1);
  } catch (const std::bad_alloc&) {
    std::cerr << "straightstrip: error: out of memory; no file written (memory per process: README, \"Long runs\")\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "straightstrip: internal error: " << e.what() << "\n";
    return 3;
  }
}

template <ss::Kernel K>
int run_tile(const TileArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  const Loaded<K> in = load<K>(read_input(args.mesh, args.output, args.triangulate, args.point, args.direction));
  const auto& [mesh_file, point, direction, mesh] = in;
  const ss::InputNumber width = parse_width(args.width);
  const typename K::FT delta = K::from_input(width);

  ss::DegeneracyLog log;
  const ss::SourceGeodesic<K> walk = ss::trace_source_geodesic(mesh, point, direction, log);
  ss::TilingOptions options;
  options.candidates.directions_per_corner = args.directions;
  options.candidates.max_bends = args.max_bends;
  options.severing = !args.no_severing;
  bool progress_shown = false;
  // Two processes share the terminal: each writes whole lines, naming its side.
  const bool progress_tty = isatty(2) != 0 && args.jobs == 1;
  double last_logged = -1;
  std::array<int, 2> done_by_side{0, 0};
  auto progress_for = [&](int side) {
    return [&, side](int done, int estimate) {
      done_by_side[side > 0 ? 0 : 1] = done;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (elapsed < 1.0) return;  // a progress line only for runs over a second
      // On a terminal one line rewritten in place; in a log, the first line and then one every
      // ten seconds, so a log holds a handful of lines, not one per strip.
      if (!progress_tty) {
        if (last_logged >= 0 && elapsed - last_logged < 10.0) return;
        last_logged = elapsed;
      }
      const int total = args.jobs == 1 ? done_by_side[0] + done_by_side[1] : done;
      std::cerr << (progress_tty ? "\r" : "") << "straightstrip: "
                << (args.jobs == 1 ? std::string() : "side " + std::to_string(side) + ": ") << "strip " << total
                << " of about " << std::max(total, estimate) << ", " << static_cast<long>(elapsed) << " s elapsed"
                << (progress_tty ? "" : "\n") << std::flush;
      progress_shown = progress_tty;
    };
  };

  // Each side from its checkpoint (when there is one), then on to its end: here, or with
  // --jobs 2 in two child processes that hand their sides back through checkpoint files.
  std::array<ss::TilingSide<K>, 2> sides;
  sides[0].side = +1;
  sides[1].side = -1;
  const std::string fingerprint =
      args.checkpoint.empty() && args.jobs == 1 ? std::string() : tile_fingerprint(args, mesh_file, K::name.data());
  std::filesystem::path folder = args.checkpoint;
  bool temporary_folder = false;
  if (folder.empty() && args.jobs > 1) {
    std::string name = (std::filesystem::temp_directory_path() / "straightstrip-sides-XXXXXX").string();
    if (!mkdtemp(name.data())) throw std::runtime_error("cannot make a temporary folder for the two sides");
    folder = name;
    temporary_folder = true;
  }
  struct RemoveTemporary {
    const std::filesystem::path& folder;
    bool on;
    ~RemoveTemporary() {
      std::error_code ec;
      if (on) std::filesystem::remove_all(folder, ec);
    }
  } remove_temporary{folder, temporary_folder};
  if (!folder.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw ss::InputError("cannot make the checkpoint folder '" + folder.string() + "': " + ec.message());
  }
  auto checkpoint_file = [&](int side) { return (folder / (side > 0 ? "side+1.ckpt" : "side-1.ckpt")).string(); };
  if (!args.checkpoint.empty()) {
    for (auto& s : sides) {
      if (auto stored = ss::read_checkpoint<K>(checkpoint_file(s.side), fingerprint)) {
        s = std::move(*stored);
        std::cerr << "straightstrip: side " << s.side << " resumed from " << checkpoint_file(s.side) << ": "
                  << s.strips.size() << " strips" << (s.finished ? " (finished)" : "") << "\n";
      }
    }
  }
  // The exact kernel's counters are this process's: each side adds what its run added to
  // what its checkpoint held, so that the sides' counts survive processes and resumed runs.
  auto sign_counts = [] {
    return K::is_exact ? std::array<long, 3>{ss::ExactReal::refined_signs(), ss::ExactReal::field_zeros(),
                                             ss::ExactReal::core_signs()}
                       : std::array<long, 3>{0, 0, 0};
  };
  std::array<long, 3> counted_here{0, 0, 0};  // by the sides run in this process
  auto add_signs = [](ss::TilingStats& t, const std::array<long, 3>& from, const std::array<long, 3>& to) {
    t.exact_refined_signs += to[0] - from[0];
    t.exact_field_zeros += to[1] - from[1];
    t.exact_core_signs += to[2] - from[2];
  };
  auto run_side = [&](ss::TilingSide<K>& s) {
    ss::TilingOptions side_options = options;
    side_options.progress = progress_for(s.side);
    std::array<long, 3> since = sign_counts();
    auto count = [&] {  // into s's stats (tile_side leaves those three alone) and this process's
      const std::array<long, 3> now = sign_counts();
      add_signs(s.stats, since, now);
      for (int i = 0; i < 3; ++i) counted_here[i] += now[i] - since[i];
      since = now;
    };
    std::function<void(const ss::TilingSide<K>&)> save;
    if (!folder.empty())
      save = [&](const ss::TilingSide<K>& done) {
        count();  // `done` is `s`
        ss::write_checkpoint(checkpoint_file(s.side), fingerprint, done);
      };
    tile_side(mesh, walk, delta, s, side_options, save);
    count();
  };
  ss::Tiling<K> tiling;
  try {
    if (args.jobs == 1) {
      for (auto& s : sides) run_side(s);
    } else {
      std::cout << std::flush;
      std::cerr << std::flush;
      std::vector<std::pair<pid_t, int>> children;
      for (auto& s : sides) {
        if (s.finished) continue;
        const pid_t pid = fork();
        if (pid < 0) throw std::runtime_error("cannot start a process for side " + std::to_string(s.side));
        if (pid == 0) {
          prctl(PR_SET_PDEATHSIG, SIGTERM);  // a side outlives no stopped run
          int status = 0;
          try {
            run_side(s);
          } catch (...) {
            status = report_failure(std::current_exception());
          }
          std::cerr << std::flush;
          _exit(status);  // no destructors, no atexit: the parent owns the outputs
        }
        children.push_back({pid, s.side});
      }
      // The first side to fail decides the exit status (its message is on stderr already), and
      // the other side is stopped: there will be no tiling (its checkpoint keeps what it did).
      int failed = 0;
      for (size_t running = children.size(); running > 0; --running) {
        int status = 0;
        const pid_t pid = wait(&status);
        if (pid < 0) break;
        const auto child = std::find_if(children.begin(), children.end(), [pid](const auto& c) { return c.first == pid; });
        const int side = child == children.end() ? 0 : child->second;
        if (child != children.end()) child->first = -1;
        int code = 0;
        if (!WIFEXITED(status)) {
          if (failed) continue;  // stopped by us
          std::cerr << "straightstrip: error: the process for side " << side << " did not finish (killed?)\n";
          code = 3;
        } else {
          code = WEXITSTATUS(status);
        }
        if (code != 0 && !failed) {
          failed = code;
          for (const auto& c : children)
            if (c.first > 0) kill(c.first, SIGTERM);
        }
      }
      if (failed) return failed;
      for (auto& s : sides) {
        auto stored = ss::read_checkpoint<K>(checkpoint_file(s.side), fingerprint);
        if (!stored || !stored->finished)
          throw std::runtime_error("side " + std::to_string(s.side) + "'s process left no finished checkpoint");
        s = std::move(*stored);
      }
    }
    tiling = ss::join_sides(mesh, walk, delta, sides[0], sides[1], log);
  } catch (...) {
    if (progress_shown) std::cerr << "\n";
    throw;
  }
  if (progress_shown) std::cerr << "\n";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<std::vector<std::array<double, 3>>> lines;
  std::vector<std::string> names;
  for (const auto& c : tiling.curves) {
    lines.push_back(ss::polyline_xyz(c.curve));
    names.push_back("curve_" + std::to_string(c.id));
  }
  std::vector<ss::StripProfile> profiles;
  for (const auto& s : tiling.strips) profiles.push_back({s.inner, s.outer, s.inner_length, s.usage, s.width_profile});
  std::map<std::string, long> by_kind;
  const nlohmann::json degeneracies = degeneracy_json(log, by_kind);
  nlohmann::json doc = {{"format", ss::kTilingFormat},
                        {"mesh", ss::mesh_json(mesh, mesh_file)},
                        {"parameters",
                         {{"width", width.nearest},
                          {"point", triple_json(point)},
                          {"direction", triple_json(direction)},
                          {"kernel", std::string(K::name)},
                          {"severing", options.severing},
                          {"snapped_point", ss::point_json(mesh, walk.curve.points[walk.user_index])},
                          {"snap_distance", walk.snap_distance}}},
                        {"curves", ss::tiling_curves_json(mesh, tiling)},
                        {"strips", ss::tiling_strips_json(tiling.strips)},
                        {"material_usage", tiling.material_usage},
                        {"stats",
                         {{"seconds", seconds},
                          {"strips", tiling.strips.size()},
                          {"windows", tiling.stats.windows},
                          {"pseudo_sources", tiling.stats.pseudo_sources},
                          {"convex_corners", tiling.stats.convex_corners},
                          {"candidates_traced", tiling.stats.candidates_traced},
                          {"candidates_valid", tiling.stats.candidates_valid},
                          {"butterfly_windows", tiling.stats.butterfly_windows},
                          {"areas_summed", tiling.stats.areas_summed},
                          {"areas_carried", tiling.stats.areas_carried},
                          {"severed_curves", tiling.stats.severed_curves},
                          {"seconds_tiling_sides", tiling.stats.seconds}}},
                        {"degeneracies", degeneracies}};
  add_run_stats<K>(doc["stats"], log, by_kind);
  // This process's counts without its own sides' (they are in the sides' stats, with what
  // other processes and earlier runs counted for them).
  const std::array<long, 3> sides_counted{tiling.stats.exact_refined_signs, tiling.stats.exact_field_zeros,
                                           tiling.stats.exact_core_signs};
  int k = 0;
  for (const char* key : {"exact_refined_signs", "exact_field_zeros", "exact_core_signs"}) {
    doc["stats"][key] = doc["stats"][key].get<long>() - counted_here[k] + sides_counted[k];
    ++k;
  }

  const std::string obj = ss::sibling_path(args.output, ".obj");
  const std::string svg = ss::sibling_path(args.output, ".svg");
  ss::write_json_file(args.output, doc);
  try {
    ss::write_polylines_obj(obj, lines, names);
    ss::write_width_profiles_svg(svg, profiles, width.nearest,
                                 "Strip widths over their material (thesis Fig. 1.1b): " + mesh_file + ", width " +
                                     ss::round_trip_text(width.nearest) + ", " + std::string(K::name) + " kernel");
  } catch (...) {
    std::filesystem::remove(args.output);  // no partial output
    std::filesystem::remove(obj);
    throw;
  }
  std::cout << "mesh " << mesh_file << ": " << mesh.num_vertices() << " vertices, " << mesh.num_faces() << " faces\n"
            << "tiling (" << K::name << " kernel, width " << width.nearest << "): " << tiling.strips.size()
            << " strips, " << tiling.curves.size() << " curves, material usage " << tiling.material_usage << ", "
            << seconds << " s\n"
            << "wrote " << args.output << ", " << obj << " and " << svg << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"straightstrip: straight strip tiling of open surface meshes by width-bounded geodesics\n"
               "(Kahlert, Olson, Zhang; thesis 2009). Exit status: 0 ok, 1 the computation failed for\n"
               "these inputs, 2 bad input, 3 internal error."};
  app.require_subcommand(1);

  // gen
  auto* gen = app.add_subcommand("gen", "Generate a test mesh (OFF) of a named shape at a target face count");
  std::string shape, gen_output;
  long faces = 1000;
  std::uint64_t seed = 1;
  bool list_shapes = false;
  std::map<std::string, double> shape_values;
  std::map<std::string, CLI::Option*> shape_options;
  std::string shape_help = "Shape:";
  for (const auto& info : ss::shape_catalogue()) shape_help += " " + info.name;
  gen->add_option("shape", shape, shape_help);
  gen->add_option("--faces", faces, "Target face count (the grid gets as close as it can)")->capture_default_str();
  gen->add_option("--seed", seed, "Seed for shapes with random parts (jittered_grid)")->capture_default_str();
  gen->add_option("-o,--output", gen_output, "Output OFF file (default: SHAPE.off)");
  gen->add_flag("--list", list_shapes, "List the shapes and their parameters");
  {
    std::set<std::string> seen;
    for (const auto& info : ss::shape_catalogue()) {
      for (const auto& p : info.parameters) {
        if (!seen.insert(p.name).second) continue;
        shape_options[p.name] =
            gen->add_option("--" + p.name, shape_values[p.name], "Shape parameter (see --list)");
      }
    }
  }

  // walk
  auto* walk = app.add_subcommand("walk", "Trace the straightest source geodesic through a point (thesis 3.1)");
  WalkArgs wa;
  walk->add_option("mesh", wa.mesh, "Mesh file (OFF, OBJ, PLY); default: the built-in synthetic roof");
  walk->add_option("--point", wa.point, "Point x,y,z (snapped to the mesh); default: the bounding box centre");
  walk->add_option("--direction", wa.direction, "Direction x,y,z (projected to the surface); default: 1,0,0");
  walk->add_option("--kernel", wa.kernel, "Arithmetic: double or exact")
      ->check(CLI::IsMember({"double", "exact"}))
      ->capture_default_str();
  walk->add_option("-o,--output", wa.output, "Output tiling JSON (an OBJ polyline is written beside it)")
      ->capture_default_str();
  walk->add_flag("--triangulate", wa.triangulate, "Split polygons into triangle fans instead of refusing them");
  walk->add_option("--max-steps", wa.max_steps, "Step bound for the walk (default 16*faces+64)");

  // tile
  auto* tile = app.add_subcommand("tile", "The straight strip tiling (thesis 3.2-3.4): curves, strips, usage");
  TileArgs ta;
  tile->add_option("mesh", ta.mesh, "Mesh file (OFF, OBJ, PLY); default: the built-in synthetic roof");
  tile->add_option("--point", ta.point, "Point x,y,z (snapped to the mesh); default: the bounding box centre");
  tile->add_option("--direction", ta.direction, "Direction x,y,z; default: 1,0,0");
  tile->add_option("--width", ta.width, "Material width delta (read exactly)")->capture_default_str();
  tile->add_option("--kernel", ta.kernel, "Arithmetic: double or exact")
      ->check(CLI::IsMember({"double", "exact"}))
      ->capture_default_str();
  tile->add_option("-o,--output", ta.output, "Output tiling JSON (OBJ and SVG written beside it)")->capture_default_str();
  tile->add_option("--directions", ta.directions, "Directions tried per convex corner, between the cone's edges")
      ->capture_default_str();
  tile->add_flag("--triangulate", ta.triangulate, "Split polygons into triangle fans instead of refusing them");
  tile->add_option("--max-bends", ta.max_bends,
                   "Vertices a butterfly's quasi-geodesics may bend at on the way to another apex (the "
                   "windows multiply at each: 2 takes ten times as long as 1 on the 1K hull)")
      ->check(CLI::Range(0, 3))
      ->capture_default_str();
  tile->add_option("--checkpoint", ta.checkpoint,
                   "Folder for each side's state after every strip; a run given a folder with a checkpoint of the "
                   "same computation goes on from it");
  tile->add_option("--jobs", ta.jobs, "Processes: 2 computes the two sides at once")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  tile->add_flag("--no-severing", ta.no_severing,
                 "Fail where no neighbour spans the mesh instead of severing (thesis 3.5)");

  // bound
  auto* bound = app.add_subcommand("bound", "Windows from the source geodesic and its upper bound U on one side "
                                            "(thesis 3.2, ch. 4)");
  BoundArgs ba;
  bound->add_option("mesh", ba.mesh, "Mesh file (OFF, OBJ, PLY); default: the built-in synthetic roof");
  bound->add_option("--point", ba.point, "Point x,y,z (snapped to the mesh); default: the bounding box centre");
  bound->add_option("--direction", ba.direction, "Direction x,y,z; default: 1,0,0");
  bound->add_option("--width", ba.width, "Material width delta (read exactly)")->capture_default_str();
  bound->add_option("--side", ba.side, "Side: 1 (left of the direction) or -1")->capture_default_str();
  bound->add_option("--kernel", ba.kernel, "Arithmetic: double or exact")
      ->check(CLI::IsMember({"double", "exact"}))
      ->capture_default_str();
  bound->add_option("-o,--output", ba.output, "Output JSON (OBJ and SVG written beside it)")->capture_default_str();
  bound->add_option("--svg-face", ba.svg_face, "Centre face of the SVG of unfolded windows (default: first convex corner)");
  bound->add_option("--svg-rings", ba.svg_rings, "Faces unfolded around it, in edge steps")->capture_default_str();
  bound->add_flag("--triangulate", ba.triangulate, "Split polygons into triangle fans instead of refusing them");

  // check
  auto* check = app.add_subcommand(
      "check", "Verify any tiling file independently (CGAL shortest paths; no shared geometry code)");
  std::string check_mesh, check_tiling, check_report;
  check->add_option("mesh", check_mesh, "Mesh file (OFF, OBJ, PLY)")->required();
  check->add_option("tiling", check_tiling, "Tiling JSON (FORMAT.md)")->required();
  check->add_option("--json", check_report, "Also write the report as JSON here");
  ss::CheckOptions check_options;
  check->add_flag("--triangulate", check_options.triangulate_polygons,
                  "Split polygons into triangle fans, as `walk --triangulate` did");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*gen) {
      if (list_shapes) {
        for (const auto& info : ss::shape_catalogue()) {
          std::cout << info.name << ": " << info.description << "\n";
          for (const auto& p : info.parameters)
            std::cout << "    --" << p.name << " (default " << p.default_value << "): " << p.meaning << "\n";
        }
        return 0;
      }
      if (shape.empty()) throw ss::InputError("gen needs a shape (see `straightstrip gen --list`)");
      std::map<std::string, double> given;
      for (const auto& [name, option] : shape_options)
        if (option->count() > 0) given[name] = shape_values[name];
      const ss::RawMesh raw = ss::generate(shape, faces, seed, given);
      const std::string out = gen_output.empty() ? shape + ".off" : gen_output;
      ss::write_off_file(raw, out);
      std::cout << "wrote " << out << ": " << raw.points.size() << " vertices, " << raw.faces.size() << " faces\n";
      return 0;
    }
    if (*check)
      return ss::run_check_command(check_mesh, check_tiling, check_report, std::cout, std::cerr, check_options);
    if (*tile) {
      return ta.kernel == "exact" ? run_tile<ss::ExactKernel>(ta) : run_tile<ss::DoubleKernel>(ta);
    }
    if (*bound) {
      return ba.kernel == "exact" ? run_bound<ss::ExactKernel>(ba) : run_bound<ss::DoubleKernel>(ba);
    }
    if (*walk) {
      return wa.kernel == "exact" ? run_walk<ss::ExactKernel>(wa) : run_walk<ss::DoubleKernel>(wa);
    }
  } catch (...) {
    return report_failure(std::current_exception());
  }
  return 0;
}
