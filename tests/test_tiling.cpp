// The tiling (thesis 3.2–3.4; docs/algorithm.md §4, §6) where its answer is known in closed form:
// a plane tiled by parallel lines exactly δ apart with usage area / (δ Σ lengths), and a
// cylinder prism tiled along its axis by generators δ apart.
#include "mesh_builders.h"

#include "candidates/degeneracy_kinds.h"
#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "mesh/generators.h"
#include "output/width_profile_svg.h"
#include "tiling/checkpoint.h"
#include "tiling/tiling.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include <unistd.h>

using namespace straightstrip;
using namespace straightstrip::test;

TEMPLATE_TEST_CASE("a plane is tiled by parallel lines exactly δ apart", "[tiling]", DoubleKernel, ExactKernel) {
  using K = TestType;
  // The unit square (spacing 0.05), S: y = 0.41, δ = 0.1: curves at 0.01, 0.11, ..., 0.91.
  const auto mesh = make_mesh<K>(flat_grid(20, 20, "0.05"));
  DegeneracyLog log;
  const auto S = trace_source_geodesic(mesh, triple("0.5", "0.41", "0"), triple("1", "0", "0"), log);
  const auto delta = K::from_input(exact("0.1"));
  const Tiling<K> T = tile(mesh, S, delta, log);
  REQUIRE(T.curves.size() == 10);
  REQUIRE(T.strips.size() == 11);
  std::set<long> levels;
  for (const auto& c : T.curves) {
    // Every point of a curve on one line y = 0.01 + 0.1 k, exactly under the exact kernel.
    const typename K::FT y0 = c.curve.points.front().xyz.y;
    for (const auto& p : c.curve.points) {
      if constexpr (K::is_exact) {
        CHECK(K::sign(p.xyz.y - y0, 1.0) == Sign::zero);
      } else {
        CHECK(p.xyz.y == Approx(y0).margin(1e-12));
      }
    }
    const double k = (K::to_double(y0) - 0.01) / 0.1;
    CHECK(std::abs(k - std::round(k)) < 1e-9);
    levels.insert(std::lround(k));
    CHECK(c.length == Approx(1.0).margin(1e-12));
  }
  CHECK(levels.size() == 10);
  // Usage: area 1 over δ times eleven inner lengths of 1 (S counts twice).
  CHECK(T.material_usage == Approx(1.0 / (0.1 * 11)).epsilon(1e-12));
  double area = 0;
  for (const auto& s : T.strips) {
    area += s.area;
    if (s.outer >= 0) {
      CHECK(s.area == Approx(0.1).epsilon(1e-9));
      CHECK(s.max_width == Approx(0.1).epsilon(1e-9));
    }
  }
  CHECK(area == Approx(1.0).epsilon(1e-9));
}

TEMPLATE_TEST_CASE("a plane with S along a grid row, δ a multiple of the spacing, is tiled along grid rows",
                   "[tiling][degeneracy]", DoubleKernel, ExactKernel) {
  using K = TestType;
  // The unit square (spacing 0.1) with S on the row y = 0.5: every curve runs along a grid
  // row, through vertices and along edges, and U's pieces meet at vertices. δ = 0.1 k puts
  // the curves on the rows y = 0.5 ± 0.1 k j, the last ones within δ of the boundary. The
  // number of strips is the curves' plus one, and the usage area 1 / (δ Σ inner lengths),
  // with S counted twice: 1 / (δ (n_strips)). Before U's meeting points and the straight
  // run's start were written in their true shape (a vertex, an edge point), a point on an
  // edge labelled as inside one face let the face-by-face area leak across that edge: the
  // tiling failed ("the strips' areas sum to 1.54") or found no valid neighbour.
  const auto mesh = make_mesh<K>(flat_grid(10, 10, "0.1"));
  DegeneracyLog log;
  const auto S = trace_source_geodesic(mesh, triple("0.05", "0.5", "0"), triple("1", "0", "0"), log);
  for (const auto& [width, curves] : {std::pair<const char*, size_t>{"0.1", 9}, {"0.2", 5}, {"0.3", 3}}) {
    INFO("δ = " << width);
    const double d = std::stod(width);
    const Tiling<K> T = tile(mesh, S, K::from_input(exact(width)), log);
    REQUIRE(T.curves.size() == curves);
    REQUIRE(T.strips.size() == curves + 1);
    for (const auto& c : T.curves) {
      const typename K::FT y0 = c.curve.points.front().xyz.y;
      const double k = (K::to_double(y0) - 0.5) / d;
      CHECK(std::abs(k - std::round(k)) < 1e-9);
      for (const auto& p : c.curve.points) {
        CHECK(p.kind != PointKind::face);  // on the grid's edges: vertices and edge points
        if constexpr (K::is_exact) {
          CHECK(K::sign(p.xyz.y - y0, 1.0) == Sign::zero);
        } else {
          CHECK(p.xyz.y == Approx(y0).margin(1e-12));
        }
      }
      CHECK(c.length == Approx(1.0).margin(1e-12));
    }
    CHECK(T.material_usage == Approx(1.0 / (d * static_cast<double>(T.strips.size()))).epsilon(1e-12));
    double area = 0;
    for (const auto& s : T.strips) {
      area += s.area;
      if (s.outer >= 0) CHECK(s.area == Approx(d).epsilon(1e-9));
    }
    CHECK(area == Approx(1.0).epsilon(1e-9));
  }
}

TEST_CASE("a cylinder prism cut along its axis is tiled by generators δ apart", "[tiling]") {
  using K = DoubleKernel;
  // 32 columns over a quarter turn of radius 1; S along the axis between two generators.
  const int cols = 32;
  const double span = kPi / 2, r = 1;
  const auto mesh = make_mesh<K>(cylinder_prism(r, span, cols, 16, 1.0));
  DegeneracyLog log;
  const double a0 = 0.5 * span / cols * 21;  // inside a column
  const auto S = trace_source_geodesic(mesh, triple(r * std::cos(a0), r * std::sin(a0), 0.5), triple(0, 0, 1), log);
  const Tiling<K> T = tile(mesh, S, 0.1, log);
  // Unrolled, the prism is a strip of width cols · chord; the generators sit at arclength
  // multiples of δ from S. Compare positions along the unrolled width.
  const double chord = 2 * r * std::sin(span / cols / 2);
  auto unrolled = [&](const Vec3<K>& p) {
    const double a = std::atan2(p.y, p.x);
    const int col = std::min(cols - 1, std::max(0, static_cast<int>(std::floor(a / (span / cols)))));
    const double a_lo = col * span / cols;
    const Vec3<K> v0(r * std::cos(a_lo), r * std::sin(a_lo), 0), v1(r * std::cos(a_lo + span / cols), r * std::sin(a_lo + span / cols), 0);
    const Vec3<K> e = v1 - v0;
    const double t = ((p.x - v0.x) * e.x + (p.y - v0.y) * e.y) / (e.x * e.x + e.y * e.y);
    return (col + t) * chord;
  };
  const double u0 = unrolled(S.curve.points.front().xyz);
  std::set<long> steps;
  for (const auto& c : T.curves) {
    const double u = unrolled(c.curve.points.front().xyz);
    for (const auto& p : c.curve.points) CHECK(unrolled(p.xyz) == Approx(u).margin(1e-9));  // a generator
    const double k = (u - u0) / 0.1;
    CHECK(std::abs(k - std::round(k)) < 1e-7);  // δ apart, up to the decimal coordinates' rounding
    steps.insert(std::lround(k));
  }
  CHECK(steps.size() == T.curves.size());
  CHECK(T.material_usage > 0.9);
}

TEST_CASE("the two kernels tile the jittered grid identically, every curve on a line kδ from S", "[tiling][exact]") {
  // The generated 200-face jittered grid (seed 1): flat, with its interior vertices moved off
  // the grid lines, so the curves cross edges at generic points. S: y = 0.5 from the
  // bounding-box centre, δ = 0.1. The neighbours are the lines y = 0.5 ± 0.1 k; the last U on
  // each side runs along the boundary y = 0 or 1, where R reaches it everywhere. Usage is
  // area 1 / (δ · Σ inner lengths 10) = 1.
  const RawMesh raw = generate("jittered_grid", 200);
  const auto exact_mesh = make_mesh<ExactKernel>(raw);
  const auto double_mesh = make_mesh<DoubleKernel>(raw);
  DegeneracyLog log;
  const auto Sx = trace_source_geodesic(exact_mesh, triple("0.5", "0.5", "0"), triple("1", "0", "0"), log);
  const auto Sd = trace_source_geodesic(double_mesh, triple("0.5", "0.5", "0"), triple("1", "0", "0"), log);
  const Tiling<ExactKernel> X = tile(exact_mesh, Sx, ExactKernel::from_input(exact("0.1")), log);
  const Tiling<DoubleKernel> D = tile(double_mesh, Sd, 0.1, log);
  REQUIRE(X.curves.size() == 9);
  REQUIRE(D.curves.size() == X.curves.size());
  std::set<long> levels;
  for (size_t i = 0; i < X.curves.size(); ++i) {
    INFO("curve " << i);
    const auto& x = X.curves[i];
    const auto& d = D.curves[i];
    CHECK(x.parent == d.parent);
    CHECK(x.side == d.side);
    CHECK(x.origin == d.origin);
    REQUIRE(x.curve.points.size() == d.curve.points.size());
    const ExactKernel::FT y0 = x.curve.points.front().xyz.y;
    for (size_t j = 0; j < x.curve.points.size(); ++j) {
      const auto& p = x.curve.points[j];
      const auto& q = d.curve.points[j];
      CHECK(ExactKernel::sign(p.xyz.y - y0, 1.0) == Sign::zero);  // on one line, exactly
      CHECK(p.kind == q.kind);
      CHECK(ExactKernel::to_double(p.xyz.x) == Approx(q.xyz.x).margin(1e-12));
      CHECK(ExactKernel::to_double(p.xyz.y) == Approx(q.xyz.y).margin(1e-12));
    }
    const double k = (ExactKernel::to_double(y0) - 0.5) / 0.1;
    CHECK(std::abs(k - std::round(k)) < 1e-12);
    levels.insert(std::lround(k));
  }
  CHECK(levels.size() == 9);  // −4 … 4
  CHECK(X.material_usage == Approx(1.0).margin(1e-12));
  CHECK(D.material_usage == Approx(1.0).margin(1e-12));
  REQUIRE(X.strips.size() == D.strips.size());
  for (size_t i = 0; i < X.strips.size(); ++i) CHECK(X.strips[i].area == Approx(D.strips[i].area).margin(1e-12));
}

TEST_CASE("a hemisphere oriented as in thesis Fig. 2.2 is tiled by severed great arcs through S's poles", "[tiling][severing]") {
  // The generated hat (2K faces): the unit hemisphere z ≥ 0 bounded by the great circle z = 0.
  // S from near the top along x (the default point, the bounding box's centre, snapped into a
  // face: from the pole vertex itself S would run through a vertex on every ring) runs from
  // about the rim point (−1, 0, 0) to about (1, 0, 0). On the sphere the
  // only non-crossing great arcs are those through those two poles (thesis 2.4, Fig. 2.2), and
  // on the mesh the discrete arcs miss the poles by about an edge, so no neighbour spans the
  // hemisphere: every one is severed on its parent near a pole (thesis 3.5).
  using K = DoubleKernel;
  const RawMesh raw = generate("hat", 2000);
  const auto mesh = make_mesh<K>(raw);
  DegeneracyLog log;
  const auto S = trace_source_geodesic(mesh, triple(0, 0, 0.5), triple(1, 0, 0), log);
  TilingOptions no_severing;
  no_severing.severing = false;
  CHECK_THROWS_AS(tile(mesh, S, 0.1, log, no_severing), TilingError);
  const Tiling<K> T = tile(mesh, S, 0.1, log);
  // The edge length h bounds how far a polyhedral geodesic strays from the sphere's great
  // circle over a half turn (the faces' chords lie inside the sphere by r(1 − cos(h/2)), and
  // the arcs' directions wander by the vertices' angle deficits, about h² each): measured
  // 0.06 at 2K faces (0.14 at 1K, where h is 0.12), below h = 0.08.
  double h = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int i = 0; i < 3; ++i)
      h = std::max(h, (mesh.point(mesh.face(f)[(i + 1) % 3]) - mesh.point(mesh.face(f)[i])).approx_norm());
  REQUIRE(T.curves.size() > 20);  // π / δ ≈ 31 arcs at the top
  long severed = 0;
  std::vector<std::pair<double, int>> tilt;  // the great circle's angle about the x-axis, by side
  for (const auto& c : T.curves) {
    INFO("curve " << c.id << " (" << c.origin << ")");
    if (!c.curve.joints.empty()) ++severed;
    // Its own points: those not on its parent (a severed chain shares its parent's ends).
    std::vector<std::array<double, 3>> own;
    const auto* parent = c.parent >= 0 ? &T.curves[static_cast<size_t>(c.parent)].curve : nullptr;
    for (const auto& p : c.curve.points) {
      bool shared = false;
      if (parent)
        for (const auto& q : parent->points) shared = shared || (p.xyz - q.xyz).approx_norm() < 1e-12;
      if (!shared) own.push_back(p.xyz.to_double());
    }
    REQUIRE(own.size() >= 2);
    // The great circle through the poles nearest the curve: the plane through the x-axis at
    // the mean angle of its points near the top, where the angle is well conditioned.
    double sum = 0;
    int n = 0;
    for (const auto& p : own)
      if (std::abs(p[0]) < 0.5) sum += std::atan2(p[2], p[1]), ++n;
    REQUIRE(n > 0);
    const double a = sum / n;
    double worst = 0;
    for (const auto& p : own) worst = std::max(worst, std::abs(-p[1] * std::sin(a) + p[2] * std::cos(a)));
    CHECK(worst < h);
    tilt.emplace_back(a, c.side);
  }
  CHECK(severed > static_cast<long>(T.curves.size()) / 2);
  // Non-crossing: the arcs' angles atan2(z, y) about the x-axis lie on their side of S's
  // (about π/2): side +1, on S's left seen from above (towards +y), below it; side −1 above.
  const double a0 = tilt[0].first;
  for (size_t i = 1; i < tilt.size(); ++i) {
    INFO("curve " << i);
    CHECK((tilt[i].first - a0) * -tilt[i].second > 0);
  }
  double area = 0;
  for (const auto& s : T.strips) area += s.area;
  CHECK(area == Approx(mesh.area()).epsilon(1e-6));
}

TEST_CASE("the width-profile picture marks a strip wider than δ, not one a rounding above it", "[tiling][output]") {
  // A tiling's widths are doubles: 4e-15 above δ is rounding (seen on the 2K hull), 20 %
  // above is a violation.
  const double delta = 0.1;
  std::vector<StripProfile> strips(2);
  strips[0] = {0, 1, 1.0, 0.9, {{0.0, 0.09}, {0.5, delta * (1 + 4e-15)}, {1.0, 0.09}}};
  strips[1] = {1, 2, 1.0, 0.9, {{0.0, 0.09}, {0.5, 1.2 * delta}, {1.0, 0.09}}};
  const auto path = std::filesystem::temp_directory_path() / "straightstrip_profile_test.svg";
  write_width_profiles_svg(path.string(), strips, delta, "test");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string svg = text.str();
  std::filesystem::remove(path);
  const auto row0 = svg.find("strip 0:"), row1 = svg.find("strip 1:");
  REQUIRE(row0 != std::string::npos);
  REQUIRE(row1 != std::string::npos);
  const std::string first = svg.substr(row0, row1 - row0), second = svg.substr(row1);
  CHECK(first.find("VIOLATION") == std::string::npos);
  CHECK(second.find("VIOLATION") != std::string::npos);
}

namespace {
// The checkpoint's text with the one field a resumed run may change (seconds) set aside, and
// each number written as a hash of its whole expression tree instead of its table index: a
// resumed run's curves share fewer nodes with the mesh's own (the mesh's are rebuilt apart from
// the curves' copies), so its table lists some subexpressions twice, but every tree is the same.
template <Kernel K>
std::string checkpoint_text(const TilingSide<K>& side, const std::string& path) {
  TilingSide<K> copy = side;
  copy.stats.seconds = 0;
  write_checkpoint(path, "test", copy);
  std::ifstream in(path);
  std::vector<std::uint64_t> tree;  // per table entry
  auto mix = [](std::uint64_t h, const std::string& s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return (h ^ 0xff) * 1099511628211ull;
  };
  std::string out, line;
  size_t entries = 0;
  while (std::getline(in, line)) {
    if (line.rfind("numbers ", 0) == 0) {
      entries = std::stoul(line.substr(8));
      continue;
    }
    std::istringstream words(line);
    std::vector<std::string> w{std::istream_iterator<std::string>(words), {}};
    if (entries > 0) {  // a table entry: a leaf, or an operation on earlier entries
      --entries;
      std::uint64_t h = mix(1469598103934665603ull, w[0]);
      if (w[0] == "q" || w[0] == "r" || w.size() == 1) {
        h = mix(h, line);
      } else {
        for (size_t k = 1; k < w.size(); ++k) h = mix(h, std::to_string(tree.at(std::stoul(w[k]))));
      }
      tree.push_back(h);
      continue;
    }
    const size_t first = !w.empty() && w[0] == "p" ? 5 : 0;  // a point's numbers, from field 5
    if (first > 0) {
      for (size_t k = first; k < w.size(); ++k) w[k] = std::to_string(tree.at(std::stoul(w[k])));
      line.clear();
      for (const auto& x : w) line += x + " ";
    }
    out += line + "\n";
  }
  return out;
}
struct StopHere {};
}  // namespace

TEMPLATE_TEST_CASE("a side stopped after a strip and resumed from its checkpoint goes on exactly as before",
                   "[tiling][checkpoint]", DoubleKernel, ExactKernel) {
  // The 50-face hat (a hemisphere: its unfoldings are irrational, so under the exact kernel the
  // curves are square-root expressions many unfoldings deep), δ 0.3, from a source off its
  // mirror planes. Side +1 once to its third strip in one go; once stopped after its first
  // strip, written, read back and resumed to its third. The two checkpoints must be the same
  // text: the same curves, to the last node of their expressions (or bit of their doubles),
  // the same strips and the same degeneracy records.
  using K = TestType;
  const auto mesh = make_mesh<K>(generate("hat", 50));
  DegeneracyLog walk_log;
  const auto S = trace_source_geodesic(mesh, triple("0.11", "0.05", "0.99"), triple("1", "0.07", "0"), walk_log);
  const typename K::FT delta = K::from_input(exact("0.3"));
  const auto folder = std::filesystem::temp_directory_path() /
                      ("straightstrip_checkpoint_" + std::string(K::name) + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "side.ckpt").string();
  auto run_until = [&](TilingSide<K>& side, size_t strips) {
    try {
      tile_side<K>(mesh, S, delta, side, TilingOptions{}, [&](const TilingSide<K>& s) {
        if (s.strips.size() >= strips) throw StopHere{};
      });
    } catch (const StopHere&) {
    }
  };
  TilingSide<K> whole;
  whole.side = +1;
  run_until(whole, 3);
  REQUIRE(whole.strips.size() == 3);
  REQUIRE_FALSE(whole.finished);
  CHECK(whole.stats.severed_curves > 0);  // severed chains (Polyline::joints) are among what is stored

  TilingSide<K> first;
  first.side = +1;
  run_until(first, 1);
  REQUIRE(first.strips.size() == 1);
  write_checkpoint(path, "this run", first);
  CHECK_THROWS_AS(read_checkpoint<K>(path, "another run"), CheckpointError);
  std::optional<TilingSide<K>> resumed = read_checkpoint<K>(path, "this run");
  REQUIRE(resumed);
  CHECK(resumed->strips.size() == 1);
  CHECK(resumed->log.size() == first.log.size());
  run_until(*resumed, 3);
  REQUIRE(resumed->strips.size() == 3);
  const std::string a = checkpoint_text(whole, path), b = checkpoint_text(*resumed, path);
  CHECK(a.size() > 1000);
  CHECK(a == b);
  std::filesystem::remove_all(folder);
}

TEST_CASE("a checkpoint that is cut short or malformed is refused with its line", "[tiling][checkpoint]") {
  const auto mesh = make_mesh<DoubleKernel>(generate("hat", 50));
  DegeneracyLog log;
  const auto S = trace_source_geodesic(mesh, triple("0.11", "0.05", "0.99"), triple("1", "0.07", "0"), log);
  TilingSide<DoubleKernel> side;
  side.side = -1;
  tile_side(mesh, S, 0.3, side, TilingOptions{});
  REQUIRE(side.finished);
  const auto folder = std::filesystem::temp_directory_path() / ("straightstrip_checkpoint_bad_" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "side.ckpt").string();
  CHECK_FALSE(read_checkpoint<DoubleKernel>(path, "fp"));  // none there: a fresh start
  write_checkpoint(path, "fp", side);
  std::vector<std::string> lines;
  {
    std::ifstream in(path);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  auto write_lines = [&](const std::vector<std::string>& ls) {
    std::ofstream out(path);
    for (const auto& l : ls) out << l << "\n";
  };
  auto refusal = [&]() -> std::string {
    try {
      read_checkpoint<DoubleKernel>(path, "fp");
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "accepted";
  };
  write_lines({lines.begin(), lines.begin() + static_cast<long>(lines.size() / 2)});
  CHECK_THAT(refusal(), Catch::Contains("ends early"));
  std::vector<std::string> broken = lines;
  const auto p = std::find_if(broken.begin(), broken.end(), [](const std::string& l) { return l.rfind("p ", 0) == 0; });
  REQUIRE(p != broken.end());
  *p = "p 0 -1 -1 0 999999999 0 0 0 0 0";  // a number entry that is not in the table
  write_lines(broken);
  CHECK_THAT(refusal(), Catch::Contains("line " + std::to_string(p - broken.begin() + 1) + ":"));
  write_lines(lines);
  CHECK(read_checkpoint<DoubleKernel>(path, "fp")->strips.size() == side.strips.size());
  std::filesystem::remove_all(folder);
}

TEST_CASE("the exact kernel tiles a hat whose severed sources pass through U's corners, by construction",
          "[tiling][exact][severing]") {
  // The 50-face hat at δ 0.3 from a source off its mirror planes: most curves are severed,
  // chains of a geodesic N through a corner of the parent's U and the parent's kept part, so
  // the corner lies exactly δ from a kept segment, on its strip's level line again. The next
  // upper bound meets two bounds there whose equality the exact kernel could not prove (the
  // expressions run through every unfolding since S); it was refused at curve 5 on both
  // sides. Known by construction now (Polyline::level_points): it tiles, with
  // the double kernel's strips, and passes the width bound.
  const RawMesh raw = generate("hat", 50);
  const auto exact_mesh = make_mesh<ExactKernel>(raw);
  const auto double_mesh = make_mesh<DoubleKernel>(raw);
  DegeneracyLog log;
  const auto p = triple("0.11", "0.05", "0.99"), d = triple("1", "0.07", "0");
  const Tiling<ExactKernel> X =
      tile(exact_mesh, trace_source_geodesic(exact_mesh, p, d, log), ExactKernel::from_input(exact("0.3")), log);
  const Tiling<DoubleKernel> D = tile(double_mesh, trace_source_geodesic(double_mesh, p, d, log), 0.3, log);
  CHECK(X.stats.severed_curves >= 4);
  size_t certified = 0;
  for (const auto& c : X.curves) certified += c.curve.level_points.size();
  CHECK(certified > 0);
  REQUIRE(X.strips.size() == D.strips.size());
  // Not closer than 5e-4: the vertex rule (docs/algorithm.md §11.12) measures a candidate's
  // distance at a spherical vertex of S from the candidate's pseudo-sources under the exact
  // kernel, where its windows hold the vertex only on their boundary rays, and from a window
  // under the double kernel, whose tolerance claims the vertex. Here the exact kernel refuses a
  // few bitangents (curves 2-10) by misses near 1e-7 that the double kernel accepts, and the
  // usages differ by 2.2e-4 (0.60426 against 0.60440): which near-tied candidate each kernel
  // keeps, not a width (the exact strips hold δ, below); §11.12 lists it as open.
  CHECK(X.material_usage == Approx(D.material_usage).epsilon(5e-4));
  for (const TilingStrip& s : X.strips) CHECK(s.max_width <= 0.3 * (1 + 1e-9));
}

TEST_CASE("a severed chain keeps its joints and level points, and its windows are given them",
          "[tiling][severing]") {
  // The 50-face hat at δ 0.3 (as above), under the double kernel: its severed curves are chains
  // (thesis 3.5) whose joints the next windows turn at and whose level points lie exactly δ
  // from the line of the kept segment they name, developed across their crossings.
  using K = DoubleKernel;
  const auto mesh = make_mesh<K>(generate("hat", 50));
  DegeneracyLog log;
  const auto S = trace_source_geodesic(mesh, triple("0.11", "0.05", "0.99"), triple("1", "0.07", "0"), log);
  const double delta = 0.3;
  const Tiling<K> T = tile(mesh, S, delta, log);
  long chains = 0, level_points = 0, on_strip = 0;
  for (const auto& c : T.curves) {
    const SeveredChain<K>& chain = c.curve;
    if (chain.joints.empty()) {
      CHECK(chain.level_points.empty());  // a geodesic has no level points
      continue;
    }
    ++chains;
    INFO("curve " << c.id << " (" << c.origin << ")");
    CHECK(std::is_sorted(chain.joints.begin(), chain.joints.end()));
    CHECK(chain.joints.front() > 0);
    CHECK(chain.joints.back() + 1 < chain.points.size());
    WindowStats ws;
    const auto W = propagate_from_source(mesh, chain, c.side, delta, log, ws, chain.joints);
    CHECK(W.joints() == chain.joints);
    for (const LevelPoint& lp : chain.level_points) {
      ++level_points;
      REQUIRE(lp.segment + 1 < chain.points.size());
      REQUIRE(lp.index < chain.points.size());
      const Vec3<K>& x = chain.points[lp.index].xyz;
      // The chain's own strip of that segment, where it reaches the face the crossings lead to
      // (other strips may cover that face first), is at distance δ there.
      const int face = lp.crossings.empty() ? lp.face : Mesh<K>::face_of(lp.crossings.back());
      for (const int id : W.windows_in_face(face)) {
        const Window<K>& w = W.windows()[static_cast<size_t>(id)];
        const Window<K>* root = &w;
        if (w.kind != WindowKind::linear) continue;
        while (root->parent >= 0) root = &W.windows()[static_cast<size_t>(root->parent)];
        if (root->origin != WindowOrigin::source_segment || root->segment != static_cast<int>(lp.segment) ||
            root->face != lp.face)
          continue;
        ++on_strip;
        CHECK(W.window_distance(w, x) == Approx(delta).margin(1e-9));
      }
    }
  }
  CHECK(chains >= 4);
  CHECK(level_points > 0);
  CHECK(on_strip > 0);
}

TEST_CASE("a checkpoint names every stage's degeneracy kinds by their codes and reads them back",
          "[tiling][checkpoint][degeneracy]") {
  // Each stage declares its own kinds (walk.h, windows.h, upper_bound.h,
  // candidates/degeneracy_kinds.h); the codes are the checkpoint's, so they are distinct, and
  // the names are what the tiling file writes.
  const std::vector<DegeneracyKindValue> kinds{
      DegeneracyKind::user_point_on_vertex,         DegeneracyKind::user_point_on_edge,
      DegeneracyKind::walk_through_vertex,          DegeneracyKind::walk_along_edge,
      DegeneracyKind::window_edge_through_vertex,   DegeneracyKind::zero_width_window,
      DegeneracyKind::upper_bound_corner_on_vertex, DegeneracyKind::upper_bound_corner_on_edge,
      DegeneracyKind::candidate_tangent,            DegeneracyKind::equal_area_tie};
  std::set<int> codes;
  for (const auto& k : kinds) codes.insert(k.code);
  CHECK(codes.size() == kinds.size());
  CHECK(to_string(DegeneracyKind::walk_along_edge) == "walk_along_edge");
  CHECK(to_string(DegeneracyKind::equal_area_tie) == "equal_area_tie");
  CHECK_FALSE(DegeneracyKind::candidate_tangent == DegeneracyKind::equal_area_tie);

  // A finished side with no curve (R reached the boundary at once) and one event of each kind.
  TilingSide<DoubleKernel> side;
  side.side = 1;
  side.finished = true;
  side.strips.push_back(TilingStrip{0, -1, 1, 0.5, 1.0, 5.0, 0, {}});
  for (size_t i = 0; i < kinds.size(); ++i)
    side.log.record({kinds[i], {static_cast<int>(i)}, {static_cast<int>(2 * i)}, "decided " + std::to_string(i)});
  const auto folder = std::filesystem::temp_directory_path() / ("straightstrip_checkpoint_kinds_" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const std::string path = (folder / "side.ckpt").string();
  write_checkpoint(path, "fp", side);
  const auto back = read_checkpoint<DoubleKernel>(path, "fp");
  REQUIRE(back);
  REQUIRE(back->log.size() == kinds.size());
  for (size_t i = 0; i < kinds.size(); ++i) {
    const DegeneracyEvent& e = back->log.events()[i];
    CHECK(e.kind == kinds[i]);
    CHECK(e.kind.name == kinds[i].name);
    CHECK(e.vertices == std::vector<int>{static_cast<int>(i)});
    CHECK(e.decision == "decided " + std::to_string(i));
  }
  // A code no stage declares (4, retired) is refused.
  std::vector<std::string> lines;
  {
    std::ifstream in(path);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  const auto e = std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return l.rfind("e 0 ", 0) == 0; });
  REQUIRE(e != lines.end());
  e->replace(0, 4, "e 4 ");
  {
    std::ofstream out(path);
    for (const auto& l : lines) out << l << "\n";
  }
  std::string refusal = "accepted";
  try {
    read_checkpoint<DoubleKernel>(path, "fp");
  } catch (const CheckpointError& x) {
    refusal = x.what();
  }
  CHECK_THAT(refusal, Catch::Contains("unknown degeneracy kind"));
  std::filesystem::remove_all(folder);
}
