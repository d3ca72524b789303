// The `straightstrip` command: a thin front over the library (a paper artifact is a command
// line over a library, its figures made by scripts). It parses options, calls the library,
// prints, and maps failures to exit statuses: 0 success, 1 the computation failed for these
// inputs (e.g. the source geodesic crosses itself), 2 bad input (unreadable or invalid files,
// bad arguments), 3 an internal error (a bug: please report it).
#include "check/check.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/generators.h"
#include "mesh/mesh.h"
#include "mesh/numerical_sanity.h"
#include "mesh/repair.h"
#include "output/atomic_file.h"
#include "output/sheets/workshop.h"
#include "output/tiling_document.h"
#include "output/tiling_json.h"
#include "output/width_profile_svg.h"
#include "output/window_svg.h"
#include "tiling/checkpoint.h"
#include "tiling/memory_budget.h"
#include "tiling/side_runner.h"
#include "tiling/tiling.h"
#include "upper_bound/upper_bound.h"
#include "view/serve.h"
#include "view/view_page.h"
#include "walk/direction_search.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <new>
#include <set>
#include <tuple>
#include <string>
#include <thread>
#include <vector>

namespace ss = straightstrip;

namespace {

constexpr const char* kDefaultShape = "roof";
constexpr long kDefaultFaces = 20000;
// Domes of a tenth of a unit: as undulating as the roof gets before the tiling needs severing
// (thesis 3.5, Fig. 5.1; at the generator's 0.15 no neighbour exists on the fourth curve).
constexpr double kDefaultUndulation = 0.1;

using Clock = std::chrono::steady_clock;
double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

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

// The sanity limits every geometric command checks before its work starts (README, "Limits"):
// each refusal names the element or the numbers and the flag that lifts it.
struct Limits {
  bool allow_extreme_geometry = false;
  std::string max_snap = "0.25";  // a fraction of the mesh's bounding-box diagonal, or "inf"
  long max_strips = 10000;        // tile only; 0: no limit
};

struct WalkArgs {
  std::string mesh;  // empty: the built-in default roof
  std::string point, direction;
  std::string kernel = "double";
  std::string output = "walk.json";
  bool triangulate = false;
  bool repair = false;  // --repair: CGAL's polygon-soup repair first (repair.h)
  long max_steps = 0;
  Limits limits;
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

// What every geometric command reads first: the mesh (or the built-in default roof, written
// beside the output), validated, and the user's point and direction.
struct Input {
  ss::RunInput run;
  ss::RawMesh raw;
  ss::Topology topology;
};

Input read_input(const std::string& mesh, const std::string& output, bool triangulate, const std::string& point,
                 const std::string& direction, const Limits& limits, bool exact_kernel, bool repair) {
  Input in;
  in.run.mesh_file = mesh;
  in.raw = mesh.empty() ? default_mesh(output, in.run.mesh_file) : ss::read_mesh(mesh);
  if (repair) in.raw = ss::repair_mesh_reporting(in.raw, std::cerr);
  ss::ValidationOptions validation;
  validation.triangulate_polygons = triangulate;
  std::vector<std::string> notes;
  in.topology = ss::build_disk_topology_suggesting_repair(in.raw, validation, &notes);
  for (const auto& n : notes) std::cerr << "straightstrip: note: " << n << "\n";
  if (!limits.allow_extreme_geometry) {
    ss::GeometryLimits geometry;
    geometry.min_corner_angle = ss::min_corner_angle_for(exact_kernel);
    ss::check_geometry_scale(in.raw, in.topology, geometry);
  }
  in.run.point = point.empty() ? bounding_box_centre(in.raw) : parse_triple(point, "--point");
  in.run.direction = direction.empty() || direction == "auto" ? parse_triple("1,0,0", "--direction")
                                                               : parse_triple(direction, "--direction");
  return in;
}

// The input as the geometric commands use it: the mesh under kernel K, with the file it came
// from and the user's point and direction.
template <ss::Kernel K>
struct Loaded {
  ss::RunInput input;
  ss::Mesh<K> mesh;
};
template <ss::Kernel K>
Loaded<K> load(Input in) {
  return {std::move(in.run), ss::Mesh<K>(std::move(in.raw), std::move(in.topology))};
}
template <ss::Kernel K, class Args>
Loaded<K> load(const Args& args) {
  return load<K>(read_input(args.mesh, args.output, args.triangulate, args.point, args.direction, args.limits,
                            K::is_exact, args.repair));
}

// --max-snap: the user's point may lie off the mesh by at most this fraction of its bounding-box
// diagonal (the default point, the box's centre, is ours and exempt).
void check_snap(const Limits& limits, bool point_given, double snap_distance, double diagonal) {
  if (!point_given || limits.max_snap == "inf") return;
  const auto fraction = ss::parse_decimal(limits.max_snap);
  if (!fraction || fraction->nearest < 0)
    throw ss::InputError("--max-snap '" + limits.max_snap + "' must be a non-negative decimal number or 'inf'");
  if (snap_distance > fraction->nearest * diagonal)
    throw ss::InputError("--point is " + ss::round_trip_text(snap_distance) + " from the mesh, more than --max-snap " +
                         limits.max_snap + " of its size (bounding-box diagonal " + ss::round_trip_text(diagonal) +
                         "): a point in another unit or frame? (--max-snap inf snaps any point)");
}

// Every file a command will write, tried before the work starts: an unwritable path is bad
// input (exit 2), found before hours of computation rather than after.
void check_outputs_writable(const std::string& output, const std::vector<std::string>& siblings) {
  ss::check_writable(output);
  for (const std::string& extension : siblings) ss::check_writable(ss::sibling_path(output, extension));
}

// `--direction auto`: among the directions every 5° in the tangent plane at the point, the
// one whose S does not cross itself and is longest (direction_search.h); said on stdout.
template <ss::Kernel K>
void choose_direction(Loaded<K>& in) {
  const auto trials = ss::scan_directions(in.mesh, in.input.point, parse_triple("1,0,0", "--direction"));
  const auto best = ss::longest_good_direction(trials);
  if (!best) throw ss::WalkError("--direction auto: " + ss::good_directions_text(trials));
  const long good = std::count_if(trials.begin(), trials.end(), [](const ss::DirectionTrial& t) { return !t.crosses; });
  for (int k = 0; k < 3; ++k) in.input.direction[k] = ss::InputNumber::from_double(best->direction[k]);
  std::cout << "direction auto: " << triple_text(best->direction) << ", " << best->degrees
            << " degrees from x in the tangent plane at the point: the longest S (length " << best->length
            << ") of the " << good << " of " << trials.size() << " directions whose S does not cross itself\n";
}

// The document, then the files drawn beside it; when one of those fails, `doc`'s file and the
// files in `remove_on_failure` are removed: a failed run leaves no partial output.
void write_outputs(const std::string& path, const nlohmann::json& doc, const std::vector<std::string>& remove_on_failure,
                   const std::function<void()>& write_beside) {
  ss::write_json_file(path, doc);
  try {
    write_beside();
  } catch (...) {
    std::filesystem::remove(path);
    for (const std::string& p : remove_on_failure) std::filesystem::remove(p);
    throw;
  }
}

template <ss::Kernel K>
std::ostream& print_mesh(const Loaded<K>& in) {
  return std::cout << "mesh " << in.input.mesh_file << ": " << in.mesh.num_vertices() << " vertices, "
                   << in.mesh.num_faces() << " faces\n";
}

template <ss::Kernel K>
int run_walk(const WalkArgs& args) {
  const auto t0 = Clock::now();
  check_outputs_writable(args.output, {".obj"});
  Loaded<K> in = load<K>(args);
  if (args.direction == "auto") choose_direction(in);
  ss::DegeneracyLog log;
  ss::WalkOptions options;
  options.max_steps = args.max_steps;
  const ss::SourceGeodesic<K> walk =
      ss::trace_source_geodesic_or_suggest(in.mesh, in.input.point, in.input.direction, log, options);
  check_snap(args.limits, !args.point.empty(), walk.snap_distance, in.mesh.diagonal());
  const double seconds = seconds_between(t0, Clock::now());

  const nlohmann::json doc = ss::walk_document(in.mesh, in.input, walk, log, seconds);
  const std::string obj = ss::sibling_path(args.output, ".obj");
  write_outputs(args.output, doc, {},
                [&] { ss::write_polylines_obj(obj, {ss::polyline_xyz(walk.curve)}, {"source_geodesic"}); });
  const auto& user = walk.curve.points[walk.user_index];
  print_mesh(in) << "source geodesic (" << K::name << " kernel): " << walk.curve.points.size() << " points, length "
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
  bool repair = false;  // --repair: CGAL's polygon-soup repair first (repair.h)
  Limits limits;
};

ss::InputNumber parse_width(const std::string& text) {
  const auto value = ss::parse_decimal(text);
  if (!value || value->exact <= 0) throw ss::InputError("--width '" + text + "' must be a positive decimal number");
  // The double kernel's δ, and every double estimate: a width that rounds to zero is none.
  if (!(value->nearest > 0)) throw ss::InputError("--width '" + text + "' is too small for a double (it rounds to 0)");
  return *value;
}

template <ss::Kernel K>
int run_bound(const BoundArgs& args) {
  const auto t0 = Clock::now();
  if (args.side != 1 && args.side != -1) throw ss::InputError("--side must be 1 or -1");
  const ss::InputNumber width = parse_width(args.width);
  check_outputs_writable(args.output, {".obj", ".svg"});
  const Loaded<K> in = load<K>(args);
  const ss::Mesh<K>& mesh = in.mesh;
  const typename K::FT delta = K::from_input(width);

  ss::DegeneracyLog log;
  const ss::SourceGeodesic<K> walk = ss::trace_source_geodesic_or_suggest(mesh, in.input.point, in.input.direction, log);
  check_snap(args.limits, !args.point.empty(), walk.snap_distance, mesh.diagonal());
  const auto t1 = Clock::now();
  ss::WindowStats wstats;
  const ss::WindowPropagation<K> windows = ss::propagate_from_source(mesh, walk.curve, args.side, delta, log, wstats);
  const auto t2 = Clock::now();
  const ss::UpperBound<K> bound = ss::trace_upper_bound(mesh, windows, walk.curve, args.side, delta, log);
  const auto t3 = Clock::now();

  const ss::NamedPolylines lines = ss::bound_polylines(walk, bound);
  const ss::BoundRun<K> run{args.side,
                            width,
                            walk,
                            wstats,
                            bound,
                            seconds_between(t0, t3),
                            seconds_between(t0, t1),
                            seconds_between(t1, t2),
                            seconds_between(t2, t3)};
  const nlohmann::json doc = ss::bound_document(mesh, in.input, run, log);
  const std::string obj = ss::sibling_path(args.output, ".obj");
  const std::string svg = ss::sibling_path(args.output, ".svg");
  write_outputs(args.output, doc, {obj}, [&] {
    ss::write_polylines_obj(obj, lines.lines, lines.names);
    ss::WindowSvgOptions svg_options;
    svg_options.centre_face = args.svg_face;
    svg_options.rings = args.svg_rings;
    ss::write_windows_svg(svg, mesh, windows, walk.curve, bound, svg_options);
  });
  print_mesh(in) << "upper bound (" << K::name << " kernel, width " << width.nearest << ", side " << args.side
                 << "): ";
  if (bound.status == ss::UpperBoundStatus::found) {
    std::cout << bound.polylines.size() << " component(s), " << doc.at("upper_bound").size() << " points, "
              << bound.convex_corners.size() << " convex corners";
  } else {
    std::cout << "none: R reaches the mesh boundary everywhere on this side (the side is finished)";
  }
  std::cout << "; " << wstats.windows_created << " windows, " << wstats.pseudo_sources << " pseudo-sources, "
            << run.seconds << " s\n"
            << "wrote " << args.output << ", " << obj << " and " << svg << "\n";
  return 0;
}

// The workshop options `sheets` and `tile --sheets` share (README, "Workshop").
struct SheetsArgs {
  std::string mesh, tiling, output;
  std::string units = "m";
  double scale = 1, mark_every = 0, kerf = 0;
  std::string sheet, stock;
  bool triangulate = false;
};

void add_sheets_options(CLI::App* command, SheetsArgs& a) {
  command->add_option("--units", a.units, "Unit of every length written and given: mm, m or in")
      ->check(CLI::IsMember({"mm", "m", "in"}))
      ->capture_default_str();
  command->add_option("--scale", a.scale, "Units per mesh unit (1 mesh unit = S units)")->capture_default_str();
  command->add_option("--mark-every", a.mark_every, "Alignment mark spacing along each curve, in units (default 5 widths)");
  command->add_option("--sheet", a.sheet, "Sheet size WxH in units: pack the pieces on sheets (default: one piece per file)");
  command->add_option("--stock", a.stock, "Plank length L[,COUNT] in units: nest the pieces on stock");
  command->add_option("--kerf", a.kerf, "Saw kerf between pieces on a plank, in units")->capture_default_str();
}

// Reads the mesh and the tiling and writes the workshop folder (src/output/sheets/workshop.h).
int run_sheets(const SheetsArgs& a) {
  ss::RawMesh raw = ss::read_mesh(a.mesh);
  ss::ValidationOptions validation;
  validation.triangulate_polygons = a.triangulate;
  const ss::Topology topology = ss::build_disk_topology(raw, validation);
  nlohmann::json tiling;
  {
    std::ifstream in(a.tiling, std::ios::binary);
    if (!in) throw ss::InputError("cannot open tiling file " + a.tiling);
    try {
      tiling = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw ss::InputError(a.tiling + ": not a JSON document (" + e.what() + ")");
    }
  }
  ss::WorkshopOptions o;
  o.unit = a.units;
  o.scale = a.scale;
  o.mark_every = a.mark_every;
  o.kerf = a.kerf;
  if (!a.sheet.empty()) o.sheet = ss::parse_sheet_size(a.sheet);
  if (!a.stock.empty()) std::tie(o.stock, o.stock_count) = ss::parse_stock(a.stock);
  ss::WorkshopSummary s;
  try {
    s = ss::write_workshop(a.output, raw, topology, tiling, o);
  } catch (const ss::FileWriteError& e) {
    throw ss::InputError(e.what());  // an output folder that cannot be written is bad input (exit 2)
  }
  std::cout << "sheets: " << s.strips << " strips, " << s.parts << " pieces on " << s.sheets << " sheet files, "
            << s.mark_pairs << " mark pairs; material " << s.total_material_length << " " << a.units << ", area "
            << s.total_area << " " << a.units << "2, waste " << 100 * s.waste << " %\n";
  if (s.nested)
    std::cout << "nesting: " << s.nesting.planks.size() << " planks (lower bound " << s.nesting.lower_bound
              << ", by length " << s.nesting.length_bound << ", first-fit decreasing " << s.nesting.first_fit_decreasing << ", "
              << (s.nesting.optimal ? "proved optimal" : "not proved optimal") << "), waste " << 100 * s.nesting_waste
              << " %\n";
  std::cout << "cut mesh: " << s.face_pieces << " pieces, " << s.unlabelled_pieces << " without a strip\n"
            << "wrote " << a.output << "/: " << s.files.size() << " files\n";
  return 0;
}

// All the machine's cores.
int default_jobs() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

// Most of the machine's memory, in MB: nine tenths, leaving room for the system and the pages
// the count does not see (memory_budget.h).
long default_max_memory_mb() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<long>(0.9 * static_cast<double>(pages) * static_cast<double>(page) / (1 << 20)) : 0;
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
  bool repair = false;  // --repair: CGAL's polygon-soup repair first (repair.h)
  bool no_severing = false;
  bool fallback = false;
  std::string checkpoint;  // a folder: each side's state after each strip, resumed from when there
  int jobs = default_jobs();  // more than 1: the two sides at once (threads; processes under the exact kernel)
  long max_memory_mb = default_max_memory_mb();  // 0: no budget
  SheetsArgs sheets;       // sheets.output: `--sheets DIR`, the workshop folder written after the tiling
  std::string keep_partial;  // a file: the tiling so far when it cannot finish
  Limits limits;
};

// The progress line of a tiling run, for runs over a second: on a terminal one line rewritten
// in place; in a log the first line and then one every ten seconds, so that a log holds a
// handful of lines, not one per strip. Two processes share the terminal: each writes whole
// lines, naming its side.
class Progress {
 public:
  Progress(Clock::time_point t0, int jobs) : t0_(t0), jobs_(jobs), tty_(isatty(2) != 0 && jobs == 1) {}
  std::function<void(int, int)> for_side(int side) {
    return [this, side](int done, int estimate) { show(side, done, estimate); };
  }
  // Ends the line rewritten in place, when there is one.
  void finish() const {
    if (shown_) std::cerr << "\n";
  }

 private:
  void show(int side, int done, int estimate) {
    const std::lock_guard<std::mutex> one_line_at_a_time(mutex_);  // two sides' threads share it
    done_by_side_[side > 0 ? 0 : 1] = done;
    const double elapsed = seconds_between(t0_, Clock::now());
    if (elapsed < 1.0) return;
    if (!tty_) {
      if (last_logged_ >= 0 && elapsed - last_logged_ < 10.0) return;
      last_logged_ = elapsed;
    }
    const int total = jobs_ == 1 ? done_by_side_[0] + done_by_side_[1] : done;
    std::cerr << (tty_ ? "\r" : "") << "straightstrip: "
              << (jobs_ == 1 ? std::string() : "side " + std::to_string(side) + ": ") << "strip " << total
              << " of about " << std::max(total, estimate) << ", " << static_cast<long>(elapsed) << " s elapsed"
              << (tty_ ? "" : "\n") << std::flush;
    shown_ = tty_;
  }

  Clock::time_point t0_;
  int jobs_;
  bool tty_;
  double last_logged_ = -1;
  std::array<int, 2> done_by_side_{0, 0};
  bool shown_ = false;
  std::mutex mutex_;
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
                                   std::string(args.triangulate ? "t" : "f"), std::string(args.no_severing ? "t" : "f"),
                                   std::string(args.repair ? "t" : "f")})
    mix(field);
  if (args.fallback) mix("fallback");  // only when given, so that other runs' fingerprints stay
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// Where the sides' checkpoints go: the --checkpoint folder, or for two processes without one
// a temporary folder (removed at the end) through which they hand their sides back.
class CheckpointFolder {
 public:
  CheckpointFolder(const std::string& given, bool processes) : folder_(given) {
    if (folder_.empty() && processes) {
      std::string name = (std::filesystem::temp_directory_path() / "straightstrip-sides-XXXXXX").string();
      if (!mkdtemp(name.data())) throw std::runtime_error("cannot make a temporary folder for the two sides");
      folder_ = name;
      temporary_ = true;
    }
    if (!folder_.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(folder_, ec);
      if (ec) throw ss::InputError("cannot make the checkpoint folder '" + folder_.string() + "': " + ec.message());
    }
  }
  CheckpointFolder(const CheckpointFolder&) = delete;
  CheckpointFolder& operator=(const CheckpointFolder&) = delete;
  ~CheckpointFolder() {
    std::error_code ec;
    if (temporary_) std::filesystem::remove_all(folder_, ec);
  }
  bool empty() const { return folder_.empty(); }
  std::string file(int side) const { return (folder_ / (side > 0 ? "side+1.ckpt" : "side-1.ckpt")).string(); }

 private:
  std::filesystem::path folder_;
  bool temporary_ = false;
};

// The exact kernel's counters (ExactReal's) as this process has them; zero under the double kernel.
template <ss::Kernel K>
std::array<long, 3> sign_counts() {
  return K::is_exact ? std::array<long, 3>{ss::ExactReal::refined_signs(), ss::ExactReal::field_zeros(),
                                           ss::ExactReal::core_signs()}
                     : std::array<long, 3>{0, 0, 0};
}

// One side's run from where its state stopped to its end, with the progress line and a
// checkpoint after every strip. The exact kernel's counters are this process's: each side adds
// what its run added to what its checkpoint held, so that the sides' counts survive processes
// and resumed runs.
template <ss::Kernel K>
struct SideWork {
  const ss::Mesh<K>& mesh;
  const ss::SourceGeodesic<K>& walk;
  const typename K::FT& delta;
  const ss::TilingOptions& options;
  Progress& progress;
  const CheckpointFolder& folder;
  const std::string& fingerprint;
  std::array<long, 3> counted_here{0, 0, 0};  // by the sides run in this process
  std::vector<ss::TilingSide<K>> ended;        // each side as its run left it, finished or stopped
  std::mutex ended_mutex;                      // the two sides may end at once, in two threads

  void keep(const ss::TilingSide<K>& s) {
    const std::lock_guard<std::mutex> lock(ended_mutex);
    ended.push_back(s);
  }

  void operator()(ss::TilingSide<K>& s) {
    ss::TilingOptions side_options = options;
    side_options.progress = progress.for_side(s.side);
    std::array<long, 3> since = sign_counts<K>();
    auto count = [&] {  // into s's stats (tile_side leaves those three alone) and this process's
      const std::array<long, 3> now = sign_counts<K>();
      s.stats.exact_refined_signs += now[0] - since[0];
      s.stats.exact_field_zeros += now[1] - since[1];
      s.stats.exact_core_signs += now[2] - since[2];
      for (int i = 0; i < 3; ++i) counted_here[i] += now[i] - since[i];
      since = now;
    };
    std::function<void(const ss::TilingSide<K>&)> save;
    if (!folder.empty())
      save = [&](const ss::TilingSide<K>& done) {
        count();  // `done` is `s`
        ss::write_checkpoint(folder.file(s.side), fingerprint, done);
      };
    try {
      tile_side(mesh, walk, delta, s, side_options, save);
    } catch (...) {
      keep(s);
      throw;
    }
    count();
    keep(s);
  }
};

// Side `side`'s job: from its checkpoint when --checkpoint holds one, else from S.
template <ss::Kernel K>
ss::SideJob<K> side_job(int side, bool resume, SideWork<K>& work) {
  ss::SideJob<K> job;
  job.state.side = side;
  if (!work.folder.empty()) job.checkpoint = work.folder.file(side);
  job.fingerprint = work.fingerprint;
  if (resume) {
    if (auto stored = ss::read_checkpoint<K>(job.checkpoint, work.fingerprint)) {
      job.state = std::move(*stored);
      std::cerr << "straightstrip: side " << job.state.side << " resumed from " << job.checkpoint << ": "
                << job.state.strips.size() << " strips" << (job.state.finished ? " (finished)" : "") << "\n";
    }
  }
  job.run = [&work](ss::TilingSide<K>& s) { work(s); };
  return job;
}

int report_failure(const std::exception_ptr& failure);

// The most memory held while each stage ran (this process's sides; a side run in a process of
// its own is not in them), as stats "peak_mb_<stage>".
void add_memory_peaks(nlohmann::json& doc) {
  const auto peaks = ss::memory_peaks();
  for (size_t i = 0; i < peaks.size(); ++i)
    doc["stats"]["peak_mb_" + std::string(ss::kMemoryStageNames[i])] = static_cast<double>(peaks[i]) / (1 << 20);
}

template <ss::Kernel K>
void write_tiling(const TileArgs& args, const Loaded<K>& in, const ss::InputNumber& width, bool severing,
                  const ss::SourceGeodesic<K>& walk, const ss::Tiling<K>& tiling, const ss::DegeneracyLog& log,
                  double seconds, const std::array<long, 3>& counted_in_sides) {
  const ss::NamedPolylines lines = ss::tiling_polylines(tiling);
  const std::vector<ss::StripProfile> profiles = ss::strip_profiles(tiling);
  nlohmann::json doc = ss::tiling_document(in.mesh, in.input, width, severing, walk, tiling);
  ss::add_tiling_stats<K>(doc, tiling, log, seconds, counted_in_sides);
  add_memory_peaks(doc);
  const std::string obj = ss::sibling_path(args.output, ".obj");
  const std::string svg = ss::sibling_path(args.output, ".svg");
  write_outputs(args.output, doc, {obj}, [&] {
    ss::write_polylines_obj(obj, lines.lines, lines.names);
    ss::write_width_profiles_svg(svg, profiles, width.nearest,
                                 "Strip widths over their material (thesis Fig. 1.1b): " + in.input.mesh_file +
                                     ", width " + ss::round_trip_text(width.nearest) + ", " + std::string(K::name) +
                                     " kernel");
  });
  print_mesh(in) << "tiling (" << K::name << " kernel, width " << width.nearest << "): " << tiling.strips.size()
                 << " strips, " << tiling.curves.size() << " curves, material usage " << tiling.material_usage
                 << ", " << seconds << " s\n"
                 << "wrote " << args.output << ", " << obj << " and " << svg << "\n";
}

// --max-strips: a width that would need more strips than this is refused before the tiling starts
// (the estimate the progress line shows, tiling.h).
void check_strip_count(const Limits& limits, const std::string& width_text, const ss::InputNumber& width, double area,
                       double source_length) {
  if (limits.max_strips < 0) throw ss::InputError("--max-strips must be 0 (no limit) or positive");
  const double estimate = ss::estimated_strips(area, width.nearest, source_length);
  if (limits.max_strips > 0 && estimate > static_cast<double>(limits.max_strips)) {
    char figures[160];
    std::snprintf(figures, sizeof figures, "about %.0f strips (area %.6g over width %.6g times the source's length %.6g)",
                  estimate, area, width.nearest, source_length);
    throw ss::InputError("--width " + width_text + " needs " + figures +
                         ", more than --max-strips " + std::to_string(limits.max_strips) +
                         "; give a wider --width, or --max-strips 0 for no limit");
  }
}

// --keep-partial: the tiling as far as it got, when a side stopped (docs/format.md §2). Nothing
// when no side says why it stopped (the sides finished and joining them failed). A file that
// cannot be written is said on stderr; the tiling's own failure is the run's error.
template <ss::Kernel K>
void write_partial_tiling(const TileArgs& args, const Loaded<K>& in, const ss::InputNumber& width, bool severing,
                          const ss::SourceGeodesic<K>& walk, const std::vector<ss::TilingSide<K>>& ended) {
  std::array<ss::TilingSide<K>, 2> sides;
  sides[0].side = +1;
  sides[1].side = -1;
  for (const ss::TilingSide<K>& s : ended) sides[s.side > 0 ? 0 : 1] = s;
  // Side +1's failure when it failed (the one the run reports), whichever thread ended first.
  const ss::TilingSide<K>* failed = sides[0].failure ? &sides[0] : sides[1].failure ? &sides[1] : nullptr;
  if (!failed) return;
  const ss::Tiling<K> tiling = ss::partial_tiling(walk, sides[0], sides[1]);
  const int local = failed->failure->curve;  // side-local: 0 is S, side −1's follow side +1's
  const int curve = local == 0 ? 0 : local + (failed->side > 0 ? 0 : static_cast<int>(sides[0].curves.size()));
  try {
    ss::write_json_file(args.keep_partial, ss::partial_tiling_document(in.mesh, in.input, width, severing, walk, tiling,
                                                                      failed->side, curve, *failed->failure));
    std::cerr << "straightstrip: wrote the partial tiling (" << tiling.strips.size() << " strips, failure class "
              << failed->failure->failure_class << ") to " << args.keep_partial << "\n";
  } catch (const ss::FileWriteError& e) {
    std::cerr << "straightstrip: error: --keep-partial: " << e.what() << "\n";
  }
}

// How --jobs runs the two sides: one after the other, or at once in two threads sharing the
// mesh; the exact kernel's numbers share state between copies (exact_real.h), so its sides run
// in two processes instead.
template <ss::Kernel K>
ss::Parallelism parallelism_for(int jobs) {
  if (jobs == 1) return ss::Parallelism::sequential;
  return K::is_exact ? ss::Parallelism::processes : ss::Parallelism::threads;
}

// Each side from its checkpoint (when there is one) on to its end: here, in two threads, or in
// two child processes that hand their sides back through checkpoint files; then the tiling.
template <ss::Kernel K>
int run_tile(const TileArgs& args) {
  const auto t0 = Clock::now();
  if (!args.keep_partial.empty() && K::is_exact && args.jobs > 1)
    throw ss::InputError(
        "--keep-partial needs --jobs 1 under the exact kernel (its sides run in processes, and a side's process "
        "hands back only a finished side)");
  const ss::InputNumber width = parse_width(args.width);
  check_outputs_writable(args.output, {".obj", ".svg"});
  Loaded<K> in = load<K>(args);
  if (args.direction == "auto") choose_direction(in);
  const typename K::FT delta = K::from_input(width);

  ss::DegeneracyLog log;
  const ss::SourceGeodesic<K> walk =
      ss::trace_source_geodesic_or_suggest(in.mesh, in.input.point, in.input.direction, log);
  check_snap(args.limits, !args.point.empty(), walk.snap_distance, in.mesh.diagonal());
  check_strip_count(args.limits, args.width, width, in.mesh.area(), walk.curve.length());
  ss::TilingOptions options;
  options.candidates.directions_per_corner = args.directions;
  options.candidates.max_bends = args.max_bends;
  options.severing = !args.no_severing;
  options.fallback = args.fallback;
  ss::set_memory_budget(static_cast<std::size_t>(args.max_memory_mb) << 20);
  const ss::Parallelism parallelism = parallelism_for<K>(args.jobs);
  const bool processes = parallelism == ss::Parallelism::processes;
  Progress progress(t0, args.jobs);
  const std::string fingerprint = args.checkpoint.empty() && !processes
                                      ? std::string()
                                      : tile_fingerprint(args, in.input.mesh_file, K::name.data());
  const CheckpointFolder folder(args.checkpoint, processes);
  SideWork<K> work{in.mesh, walk, delta, options, progress, folder, fingerprint, {0, 0, 0}, {}, {}};
  const bool resume = !args.checkpoint.empty();
  ss::SideJob<K> plus = side_job<K>(+1, resume, work);
  ss::SideJob<K> minus = side_job<K>(-1, resume, work);

  ss::Tiling<K> tiling;
  try {
    const auto sides = ss::run_sides(in.mesh, std::move(plus), std::move(minus), parallelism, report_failure);
    tiling = ss::join_sides(in.mesh, walk, delta, sides[0], sides[1], log);
  } catch (...) {
    progress.finish();
    if (!args.keep_partial.empty()) write_partial_tiling(args, in, width, options.severing, walk, work.ended);
    throw;
  }
  progress.finish();
  const double seconds = seconds_between(t0, Clock::now());
  write_tiling(args, in, width, options.severing, walk, tiling, log, seconds, work.counted_here);
  if (!args.sheets.output.empty()) {
    SheetsArgs sheets = args.sheets;
    sheets.mesh = in.input.mesh_file;
    sheets.tiling = args.output;
    sheets.triangulate = args.triangulate;
    return run_sheets(sheets);
  }
  return 0;
}

// A failure's message on stderr and its exit status (the top of this file).
int report_failure(const std::exception_ptr& failure) {
  auto error = [](const std::exception& e, int status, const char* advice = "") {
    std::cerr << "straightstrip: error: " << e.what() << advice << "\n";
    return status;
  };
  try {
    std::rethrow_exception(failure);
  } catch (const ss::SideProcessFailed& e) {
    return e.status;  // the side's process said why
  } catch (const ss::InputError& e) {
    return error(e, 2);
  } catch (const ss::CheckpointError& e) {
    return error(e, 2);
  } catch (const ss::FileWriteError& e) {
    return error(e, 2);  // a path the user gave
  } catch (const ss::UndecidableSign& e) {
    return error(e, 1,
                 "; the configuration is exactly degenerate (a symmetry of the mesh?): --kernel double decides it "
                 "within its stated tolerance");
  } catch (const ss::TilingError& e) {
    return error(e, 1);
  } catch (const ss::NestingError& e) {
    return error(e, 1);
  } catch (const ss::WalkError& e) {
    return error(e, 1);
  } catch (const ss::UnsupportedVertex& e) {
    return error(e, 1);
  } catch (const std::bad_alloc&) {
    std::cerr << "straightstrip: error: out of memory; no file written";
    if (const std::string_view* stage = ss::memory_exhausted_in())
      std::cerr << ": the " << *stage << " stage would hold more than --max-memory " << ss::memory_budget() / (1 << 20) << " MB";
    std::cerr << " (memory per process: README, \"Long runs\")\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "straightstrip: internal error: " << e.what() << "\n";
    return 3;
  }
}

struct GenArgs {
  std::string shape, output;
  long faces = 1000;
  std::uint64_t seed = 1;
  bool list = false;
  std::map<std::string, double> values;
  std::map<std::string, CLI::Option*> options;
};

CLI::App* add_gen(CLI::App& app, GenArgs& a) {
  auto* gen = app.add_subcommand("gen", "Generate a test mesh (OFF) of a named shape at a target face count");
  std::string shape_help = "Shape:";
  for (const auto& info : ss::shape_catalogue()) shape_help += " " + info.name;
  gen->add_option("shape", a.shape, shape_help);
  gen->add_option("--faces", a.faces, "Target face count (the grid gets as close as it can)")->capture_default_str();
  gen->add_option("--seed", a.seed, "Seed for shapes with random parts (jittered_grid, terrain, scan)")->capture_default_str();
  gen->add_option("-o,--output", a.output, "Output OFF file (default: SHAPE.off)");
  gen->add_flag("--list", a.list, "List the shapes and their parameters");
  std::set<std::string> seen;
  for (const auto& info : ss::shape_catalogue()) {
    for (const auto& p : info.parameters) {
      if (!seen.insert(p.name).second) continue;
      a.options[p.name] = gen->add_option("--" + p.name, a.values[p.name], "Shape parameter (see --list)");
    }
  }
  return gen;
}

int run_gen(const GenArgs& a) {
  if (a.list) {
    for (const auto& info : ss::shape_catalogue()) {
      std::cout << info.name << ": " << info.description << "\n";
      for (const auto& p : info.parameters)
        std::cout << "    --" << p.name << " (default " << p.default_value << "): " << p.meaning << "\n";
    }
    return 0;
  }
  if (a.shape.empty()) throw ss::InputError("gen needs a shape (see `straightstrip gen --list`)");
  std::map<std::string, double> given;
  for (const auto& [name, option] : a.options)
    if (option->count() > 0) given[name] = a.values.at(name);
  const ss::RawMesh raw = ss::generate(a.shape, a.faces, a.seed, given);
  const std::string out = a.output.empty() ? a.shape + ".off" : a.output;
  ss::write_off_file(raw, out);
  std::cout << "wrote " << out << ": " << raw.points.size() << " vertices, " << raw.faces.size() << " faces\n";
  return 0;
}

constexpr const char* kRepairHelp =
    "Repair the mesh first (CGAL polygon-soup repair: merge duplicate and nearly coincident vertices, drop "
    "degenerate faces, orient, keep the largest component); each change is said on stderr";

// The options every geometric command shares: the mesh, the point and direction, the kernel.
template <class Args>
void add_input_options(CLI::App* command, Args& a, const char* direction_help) {
  command->add_option("mesh", a.mesh, "Mesh file (OFF, OBJ, PLY, STL); default: the built-in synthetic roof");
  command->add_flag("--repair", a.repair, kRepairHelp);
  command->add_option("--point", a.point, "Point x,y,z (snapped to the mesh); default: the bounding box centre");
  command->add_option("--direction", a.direction, direction_help);
}
void add_limit_options(CLI::App* command, Limits& limits) {
  command->add_flag("--allow-extreme-geometry", limits.allow_extreme_geometry,
                    "Skip the scale checks: a vertex a million times farther out than the median one, corner "
                    "angles the double kernel cannot resolve (below 1e-10 rad)");
  command->add_option("--max-snap", limits.max_snap,
                      "Refuse a --point farther from the mesh than this fraction of its bounding-box diagonal "
                      "('inf': no limit)")
      ->capture_default_str();
}
void add_kernel_option(CLI::App* command, std::string& kernel) {
  command->add_option("--kernel", kernel, "Arithmetic: double or exact")
      ->check(CLI::IsMember({"double", "exact"}))
      ->capture_default_str();
}

CLI::App* add_walk(CLI::App& app, WalkArgs& a) {
  auto* walk = app.add_subcommand("walk", "Trace the straightest source geodesic through a point (thesis 3.1)");
  add_input_options(walk, a,
                    "Direction x,y,z (projected to the surface), or auto: the longest S that does not cross "
                    "itself among directions every 5 degrees; default: 1,0,0");
  add_kernel_option(walk, a.kernel);
  walk->add_option("-o,--output", a.output, "Output tiling JSON (an OBJ polyline is written beside it)")
      ->capture_default_str();
  walk->add_flag("--triangulate", a.triangulate, "Split polygons into triangle fans instead of refusing them");
  walk->add_option("--max-steps", a.max_steps, "Step bound for the walk (default 16*faces+64)")
      ->check(CLI::NonNegativeNumber);
  add_limit_options(walk, a.limits);
  return walk;
}

CLI::App* add_tile(CLI::App& app, TileArgs& a) {
  auto* tile = app.add_subcommand("tile", "The straight strip tiling (thesis 3.2-3.4): curves, strips, usage");
  add_input_options(tile, a,
                    "Direction x,y,z, or auto: the longest S that does not cross itself among directions every "
                    "5 degrees; default: 1,0,0");
  tile->add_option("--width", a.width, "Material width delta (read exactly)")->capture_default_str();
  add_kernel_option(tile, a.kernel);
  tile->add_option("-o,--output", a.output, "Output tiling JSON (OBJ and SVG written beside it)")->capture_default_str();
  tile->add_option("--directions", a.directions, "Directions tried per convex corner, between the cone's edges")
      ->capture_default_str();
  tile->add_flag("--triangulate", a.triangulate, "Split polygons into triangle fans instead of refusing them");
  tile->add_option("--max-bends", a.max_bends,
                   "Vertices a butterfly's quasi-geodesics may bend at on the way to another apex (the "
                   "windows multiply at each: 2 takes ten times as long as 1 on the 1K hull)")
      ->check(CLI::Range(0, 3))
      ->capture_default_str();
  tile->add_option("--checkpoint", a.checkpoint,
                   "Folder for each side's state after every strip; a run given a folder with a checkpoint of the "
                   "same computation goes on from it");
  tile->add_option("--jobs", a.jobs,
                   "Cores: more than 1 computes the two sides at once (in threads; in processes under the exact "
                   "kernel); default all of them")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  tile->add_option("--max-memory", a.max_memory_mb,
                   "MB the run may hold; a stage that would hold more stops the run (exit 1, naming the stage); "
                   "default nine tenths of the machine's memory, 0 no limit")
      ->check(CLI::Range(0L, 1L << 40))
      ->capture_default_str();
  tile->add_option("--keep-partial", a.keep_partial,
                   "When the tiling cannot finish, write the curves tiled so far, the failing curve's U and the "
                   "failure class to this file (\"complete\": false; check accepts it)");
  tile->add_flag("--no-severing", a.no_severing,
                 "Fail where no neighbour spans the mesh instead of severing (thesis 3.5)");
  tile->add_flag("--fallback", a.fallback,
                 "Where neither the thesis' candidates nor their severed pieces give a next curve, also try "
                 "pieces through points inside R (docs/algorithm.md §4.3; off by default: experimental)");
  tile->add_option("--sheets", a.sheets.output,
                   "Also write the workshop folder here (cut sheets, cut list, nesting: as `sheets`)");
  add_sheets_options(tile, a.sheets);
  add_limit_options(tile, a.limits);
  tile->add_option("--max-strips", a.limits.max_strips,
                   "Refuse a width whose estimated strip count (area / (width * source length)) exceeds this; 0: no "
                   "limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  return tile;
}

CLI::App* add_bound(CLI::App& app, BoundArgs& a) {
  auto* bound = app.add_subcommand("bound", "Windows from the source geodesic and its upper bound U on one side "
                                            "(thesis 3.2, ch. 4)");
  add_input_options(bound, a, "Direction x,y,z; default: 1,0,0");
  bound->add_option("--width", a.width, "Material width delta (read exactly)")->capture_default_str();
  bound->add_option("--side", a.side, "Side: 1 (left of the direction) or -1")->capture_default_str();
  add_kernel_option(bound, a.kernel);
  bound->add_option("-o,--output", a.output, "Output JSON (OBJ and SVG written beside it)")->capture_default_str();
  bound->add_option("--svg-face", a.svg_face, "Centre face of the SVG of unfolded windows (default: first convex corner)");
  bound->add_option("--svg-rings", a.svg_rings, "Faces unfolded around it, in edge steps")->capture_default_str();
  bound->add_flag("--triangulate", a.triangulate, "Split polygons into triangle fans instead of refusing them");
  add_limit_options(bound, a.limits);
  return bound;
}

CLI::App* add_sheets(CLI::App& app, SheetsArgs& a) {
  auto* sheets = app.add_subcommand("sheets", "From a tiling to the workshop: numbered cut sheets (SVG, DXF), a cut "
                                              "list, stock nesting, the model by strip (thesis Fig. 1.1b)");
  sheets->add_option("mesh", a.mesh, "Mesh file (OFF, OBJ, PLY) the tiling was made on")->required();
  sheets->add_option("tiling", a.tiling, "Tiling JSON (docs/format.md)")->required();
  sheets->add_option("-o,--output", a.output, "Output folder, written whole or not at all")->required();
  add_sheets_options(sheets, a);
  sheets->add_flag("--triangulate", a.triangulate, "Split polygons into triangle fans, as `tile --triangulate` did");
  return sheets;
}

struct CheckArgs {
  std::string mesh, tiling, report;
  ss::CheckOptions options;
};

CLI::App* add_check(CLI::App& app, CheckArgs& a) {
  auto* check = app.add_subcommand(
      "check", "Verify any tiling file independently (CGAL shortest paths; no shared geometry code)");
  check->add_option("mesh", a.mesh, "Mesh file (OFF, OBJ, PLY, STL)")->required();
  check->add_flag("--repair", a.options.repair, std::string(kRepairHelp) + ", as the tiling's command did");
  check->add_option("tiling", a.tiling, "Tiling JSON (docs/format.md)")->required();
  check->add_option("--json", a.report, "Also write the report as JSON here");
  check->add_flag("--triangulate", a.options.triangulate_polygons,
                  "Split polygons into triangle fans, as `walk --triangulate` did");
  return check;
}

struct ViewArgs {
  std::string mesh, tiling;
  std::string output = "view.html";
  bool triangulate = false;
};

CLI::App* add_view(CLI::App& app, ViewArgs& a) {
  auto* view = app.add_subcommand("view", "Write one self-contained HTML page showing the mesh and a tiling, curve or "
                                          "bound file in a browser (docs/serve_api.md)");
  view->add_option("mesh", a.mesh, "Mesh file (OFF, OBJ, PLY)")->required();
  view->add_option("tiling", a.tiling, "Tiling, curve or bound JSON (docs/format.md); default: the mesh alone");
  view->add_option("-o,--output", a.output, "Output HTML file")->capture_default_str();
  view->add_flag("--triangulate", a.triangulate, "Split polygons into triangle fans, as `tile --triangulate` did");
  return view;
}

int run_view(const ViewArgs& a) {
  ss::RawMesh raw = ss::read_mesh(a.mesh);
  ss::ValidationOptions validation;
  validation.triangulate_polygons = a.triangulate;
  const ss::Topology topology = ss::build_disk_topology(raw, validation);
  const ss::view::PageMesh mesh = ss::view::page_mesh(raw, topology);
  nlohmann::json doc;  // null: the mesh alone
  if (!a.tiling.empty()) {
    std::ifstream in(a.tiling);
    if (!in) throw ss::InputError("cannot read '" + a.tiling + "'");
    try {
      doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
      throw ss::InputError(a.tiling + ": not JSON: " + e.what());
    }
    ss::view::check_document_fits(doc, mesh, a.tiling);
  }
  ss::write_file_atomically(a.output, ss::view::view_page(mesh, doc, false));
  std::cout << "wrote " << a.output << ": " << mesh.faces.size() << " faces"
            << (doc.is_null() ? std::string() : ", " + std::to_string(doc.value("curves", nlohmann::json::array()).size()) +
                                                    " curves, " + std::to_string(doc.value("strips", nlohmann::json::array()).size()) +
                                                    " strips")
            << "\n";
  return 0;
}

CLI::App* add_serve(CLI::App& app, ss::view::ServeOptions& a) {
  auto* serve = app.add_subcommand("serve", "Serve the viewer page with editing on at 127.0.0.1: drag p and v on the mesh, "
                                            "see S, run the tiling (docs/serve_api.md)");
  serve->add_option("mesh", a.mesh, "Mesh file (OFF, OBJ, PLY)")->required();
  serve->add_option("--port", a.port, "TCP port on 127.0.0.1; 0: a free one (printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  serve->add_flag("--triangulate", a.triangulate, "Split polygons into triangle fans instead of refusing them");
  return serve;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"straightstrip: straight strip tiling of open surface meshes by width-bounded geodesics\n"
               "(Kahlert, Olson, Zhang; thesis 2009). Exit status: 0 ok, 1 the computation failed for\n"
               "these inputs, 2 bad input, 3 internal error."};
  app.require_subcommand(1);
  GenArgs ga;
  WalkArgs wa;
  TileArgs ta;
  BoundArgs ba;
  CheckArgs ca;
  SheetsArgs sa;
  ViewArgs va;
  ss::view::ServeOptions so;
  CLI::App* gen = add_gen(app, ga);
  CLI::App* walk = add_walk(app, wa);
  CLI::App* tile = add_tile(app, ta);
  CLI::App* bound = add_bound(app, ba);
  CLI::App* check = add_check(app, ca);
  CLI::App* sheets = add_sheets(app, sa);
  CLI::App* view = add_view(app, va);
  CLI::App* serve = add_serve(app, so);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*gen) return run_gen(ga);
    if (*sheets) return run_sheets(sa);
    if (*view) return run_view(va);
    if (*serve) return ss::view::serve(so, std::cout, std::cerr);
    if (*check && !ca.report.empty()) ss::check_writable(ca.report);
    if (*check) return ss::run_check_command(ca.mesh, ca.tiling, ca.report, std::cout, std::cerr, ca.options);
    if (*tile) return ta.kernel == "exact" ? run_tile<ss::ExactKernel>(ta) : run_tile<ss::DoubleKernel>(ta);
    if (*bound) return ba.kernel == "exact" ? run_bound<ss::ExactKernel>(ba) : run_bound<ss::DoubleKernel>(ba);
    if (*walk) return wa.kernel == "exact" ? run_walk<ss::ExactKernel>(wa) : run_walk<ss::DoubleKernel>(wa);
  } catch (...) {
    return report_failure(std::current_exception());
  }
  return 0;
}
