#include "tiling/checkpoint.h"

#include "candidates/degeneracy_kinds.h"
#include "kernel/exact_kernel.h"
#include "output/atomic_file.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>
#include <vector>

namespace straightstrip {
namespace {

constexpr const char* kMagic = "straightstrip checkpoint 3";

// Every stage's degeneracy kinds, which a checkpoint names by code.
constexpr std::array kDegeneracyKinds{
    DegeneracyKind::user_point_on_vertex,         DegeneracyKind::user_point_on_edge,
    DegeneracyKind::walk_through_vertex,          DegeneracyKind::walk_along_edge,
    DegeneracyKind::window_edge_through_vertex,   DegeneracyKind::zero_width_window,
    DegeneracyKind::upper_bound_corner_on_vertex, DegeneracyKind::upper_bound_corner_on_edge,
    DegeneracyKind::candidate_tangent,            DegeneracyKind::equal_area_tie,
};

std::string bits(double x) {  // every bit of a double, and read back by strtod
  char buf[40];
  std::snprintf(buf, sizeof buf, "%a", x);
  return buf;
}

// The kernel's numbers as a table of entries (one per line) that points refer to by index.
template <Kernel K>
struct NumberTable;

template <>
struct NumberTable<DoubleKernel> {
  std::vector<std::string> entries;
  std::vector<double> values;
  std::size_t add(double x) {
    entries.push_back(bits(x));
    return entries.size() - 1;
  }
  const std::vector<std::string>& lines() const { return entries; }
  void read(const std::string& line) {
    char* end = nullptr;
    const double x = std::strtod(line.c_str(), &end);
    if (end == line.c_str() || *end != '\0') throw std::invalid_argument("not a double: \"" + line + "\"");
    values.push_back(x);
  }
  double value(std::size_t i) const {
    if (i >= values.size()) throw std::invalid_argument("number entry " + std::to_string(i) + " is not defined");
    return values[i];
  }
};

template <>
struct NumberTable<ExactKernel> {
  ExactRealTable table;
  std::size_t add(const ExactReal& x) { return table.add(x); }
  const std::vector<std::string>& lines() const { return table.lines(); }
  void read(const std::string& line) {
    // The canonical shared radical of the square-free radicand, as the run made it.
    table.read(line, [](const mpz_class& r) { return ExactKernel::sqrt_of_rational(mpq_class(r)); });
  }
  const ExactReal& value(std::size_t i) const { return table.value(i); }
};

// Reads a checkpoint line by line, naming the line in every complaint.
class LineReader {
 public:
  LineReader(std::istream& in, std::string path) : in_(in), path_(std::move(path)) {}
  std::string next() {
    std::string line;
    if (!std::getline(in_, line)) fail("the file ends early (a checkpoint cut short?)");
    ++number_;
    return line;
  }
  // The next line, which must start with `word` and a space; the rest of it.
  std::istringstream expect(const std::string& word) {
    const std::string line = next();
    if (line.rfind(word + " ", 0) != 0 && line != word) fail("expected '" + word + "'");
    return std::istringstream(line.size() > word.size() ? line.substr(word.size() + 1) : std::string());
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw CheckpointError("checkpoint " + path_ + ", line " + std::to_string(number_) + ": " + why);
  }
  template <class T>
  T take(std::istringstream& s, const char* what) const {
    T v{};
    if (!(s >> v)) fail(std::string("expected ") + what);
    return v;
  }
  double take_double(std::istringstream& s, const char* what) const {
    std::string w;
    if (!(s >> w)) fail(std::string("expected ") + what);
    char* end = nullptr;
    const double x = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0') fail(std::string("not a number: ") + what);
    return x;
  }
  std::string rest(std::istringstream& s) const {
    std::string r;
    std::getline(s, r);
    if (!r.empty() && r[0] == ' ') r.erase(0, 1);
    return r;
  }

 private:
  std::istream& in_;
  std::string path_;
  long number_ = 0;
};

}  // namespace

template <Kernel K>
void write_checkpoint(const std::string& path, const std::string& fingerprint, const TilingSide<K>& side) {
  NumberTable<K> numbers;
  std::ostringstream body;  // everything after the number table, which it refers to
  body << "curves " << side.curves.size() << "\n";
  for (const TilingCurve<K>& c : side.curves) {
    body << "curve " << c.id << " " << c.parent << " " << c.side << " " << bits(c.length) << " " << c.curve.points.size()
         << " " << c.origin << "\n";
    for (const SurfacePoint<K>& p : c.curve.points) {
      body << "p " << static_cast<int>(p.kind) << " " << p.vertex << " " << p.halfedge << " " << p.face << " "
           << numbers.add(p.t);
      for (const auto& b : p.bary) body << " " << numbers.add(b);
      body << " " << numbers.add(p.xyz.x) << " " << numbers.add(p.xyz.y) << " " << numbers.add(p.xyz.z) << "\n";
    }
    body << "j";
    for (size_t j : c.curve.joints) body << " " << j;
    body << "\nlevels " << c.curve.level_points.size() << "\n";
    for (const LevelPoint& l : c.curve.level_points) {
      body << "l " << l.index << " " << l.segment << " " << l.face << " " << l.crossings.size();
      for (int h : l.crossings) body << " " << h;
      body << "\n";
    }
  }
  body << "strips " << side.strips.size() << "\n";
  for (const TilingStrip& s : side.strips) {
    body << "strip " << s.inner << " " << s.outer << " " << s.side << " " << bits(s.area) << " " << bits(s.inner_length)
         << " " << bits(s.usage) << " " << bits(s.max_width) << " " << s.width_profile.size() << "\nw";
    for (const auto& w : s.width_profile) body << " " << bits(w[0]) << " " << bits(w[1]);
    body << "\n";
  }
  body << "events " << side.log.events().size() << "\n";
  for (const DegeneracyEvent& e : side.log.events()) {
    body << "e " << static_cast<int>(e.kind.code) << " " << e.vertices.size();
    for (int v : e.vertices) body << " " << v;
    body << " " << e.faces.size();
    for (int f : e.faces) body << " " << f;
    body << " " << e.decision << "\n";
  }
  body << "end\n";

  try {
    write_file_atomically(path, [&](std::ostream& out) {
      out << kMagic << "\nfingerprint " << fingerprint << "\nkernel " << K::name << "\nside " << side.side
          << "\nfinished " << (side.finished ? 1 : 0) << "\nstats";
      TilingStats::fields([&](const char*, auto member) {
        const auto& value = side.stats.*member;
        if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>)
          out << " " << bits(value);
        else
          out << " " << value;
      });
      const auto& lines = numbers.lines();
      out << "\nnumbers " << lines.size() << "\n";
      for (const std::string& l : lines) out << l << "\n";
      out << body.str();
    });
  } catch (const FileWriteError& e) {
    throw CheckpointError("cannot write checkpoint " + path + ": " + e.reason);
  }
}

namespace {

// The sections of a checkpoint, each read by its own function in the file's order.
template <Kernel K>
struct CheckpointReader {
  LineReader& r;
  NumberTable<K> numbers;

  typename K::FT number(std::istringstream& s) {
    const auto i = r.take<std::size_t>(s, "a number entry");
    try {
      return numbers.value(i);
    } catch (const std::invalid_argument& e) {
      r.fail(e.what());
    }
  }

  void header(const std::string& fingerprint, TilingSide<K>& side) {
    if (r.next() != kMagic) r.fail("not a straightstrip checkpoint (or of another version)");
    {
      auto s = r.expect("fingerprint");
      if (r.rest(s) != fingerprint)
        r.fail("written by another computation (another mesh, source, width, option or build); remove it to start "
               "afresh");
    }
    {
      auto s = r.expect("kernel");
      if (r.rest(s) != K::name) r.fail("written under another kernel");
    }
    {
      auto s = r.expect("side");
      side.side = r.take<int>(s, "the side");
      if (side.side != 1 && side.side != -1) r.fail("the side is 1 or -1");
    }
    {
      auto s = r.expect("finished");
      side.finished = r.take<int>(s, "0 or 1") != 0;
    }
    auto s = r.expect("stats");
    TilingStats::fields([&](const char* name, auto member) {
      auto& value = side.stats.*member;
      if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>)
        value = r.take_double(s, name);
      else
        value = r.take<long>(s, "a count");
    });
  }

  void number_table() {
    auto s = r.expect("numbers");
    const auto n = r.take<std::size_t>(s, "the number count");
    for (std::size_t i = 0; i < n; ++i) {
      const std::string line = r.next();
      try {
        numbers.read(line);
      } catch (const std::invalid_argument& e) {
        r.fail(e.what());
      } catch (const std::domain_error& e) {  // a division by zero, a root of a negative
        r.fail(e.what());
      }
    }
  }

  SurfacePoint<K> point() {
    auto p = r.expect("p");
    SurfacePoint<K> q;
    const int kind = r.take<int>(p, "the point kind");
    if (kind < 0 || kind > 2) r.fail("unknown point kind");
    q.kind = static_cast<PointKind>(kind);
    q.vertex = r.take<int>(p, "the vertex");
    q.halfedge = r.take<int>(p, "the halfedge");
    q.face = r.take<int>(p, "the face");
    q.t = number(p);
    for (auto& b : q.bary) b = number(p);
    q.xyz.x = number(p);
    q.xyz.y = number(p);
    q.xyz.z = number(p);
    return q;
  }

  void level_points(std::size_t points, TilingCurve<K>& curve) {
    auto ls = r.expect("levels");
    for (auto n_l = r.take<std::size_t>(ls, "the level point count"); n_l > 0; --n_l) {
      auto l = r.expect("l");
      LevelPoint lp;
      lp.index = r.take<std::size_t>(l, "the point index");
      lp.segment = r.take<std::size_t>(l, "the segment");
      lp.face = r.take<int>(l, "the face");
      for (auto n_h = r.take<std::size_t>(l, "the crossing count"); n_h > 0; --n_h)
        lp.crossings.push_back(r.take<int>(l, "a halfedge"));
      if (lp.index >= points || lp.segment + 1 >= points) r.fail("a level point beyond the curve's points");
      curve.curve.level_points.push_back(std::move(lp));
    }
  }

  void curves(TilingSide<K>& side) {
    auto s = r.expect("curves");
    const auto n = r.take<std::size_t>(s, "the curve count");
    for (std::size_t i = 0; i < n; ++i) {
      auto c = r.expect("curve");
      TilingCurve<K> curve;
      curve.id = r.take<int>(c, "the id");
      curve.parent = r.take<int>(c, "the parent");
      curve.side = r.take<int>(c, "the side");
      curve.length = r.take_double(c, "the length");
      const auto points = r.take<std::size_t>(c, "the point count");
      curve.origin = r.rest(c);
      if (curve.id != static_cast<int>(i) + 1 || curve.parent != curve.id - 1 || curve.side != side.side)
        r.fail("curve numbers out of order");
      for (std::size_t k = 0; k < points; ++k) curve.curve.points.push_back(point());
      auto j = r.expect("j");
      for (std::size_t x; j >> x;) curve.curve.joints.push_back(x);
      level_points(points, curve);
      side.curves.push_back(std::move(curve));
    }
  }

  void strips(TilingSide<K>& side) {
    auto s = r.expect("strips");
    const auto n = r.take<std::size_t>(s, "the strip count");
    for (std::size_t i = 0; i < n; ++i) {
      auto t = r.expect("strip");
      TilingStrip strip;
      strip.inner = r.take<int>(t, "the inner curve");
      strip.outer = r.take<int>(t, "the outer curve");
      strip.side = r.take<int>(t, "the side");
      strip.area = r.take_double(t, "the area");
      strip.inner_length = r.take_double(t, "the inner length");
      strip.usage = r.take_double(t, "the usage");
      strip.max_width = r.take_double(t, "the largest width");
      const auto samples = r.take<std::size_t>(t, "the profile's size");
      auto w = r.expect("w");
      for (std::size_t k = 0; k < samples; ++k) {
        const double at = r.take_double(w, "a profile sample");
        strip.width_profile.push_back({at, r.take_double(w, "a profile sample")});
      }
      side.strips.push_back(std::move(strip));
    }
  }

  void events(TilingSide<K>& side) {
    auto s = r.expect("events");
    const auto n = r.take<std::size_t>(s, "the event count");
    for (std::size_t i = 0; i < n; ++i) {
      auto e = r.expect("e");
      DegeneracyEvent event;
      const int kind = r.take<int>(e, "the kind");
      const auto known = std::find_if(kDegeneracyKinds.begin(), kDegeneracyKinds.end(),
                                      [kind](const DegeneracyKindValue& k) { return k.code == kind; });
      if (known == kDegeneracyKinds.end()) r.fail("unknown degeneracy kind");
      event.kind = *known;
      for (auto n_v = r.take<std::size_t>(e, "the vertex count"); n_v > 0; --n_v)
        event.vertices.push_back(r.take<int>(e, "a vertex"));
      for (auto n_f = r.take<std::size_t>(e, "the face count"); n_f > 0; --n_f)
        event.faces.push_back(r.take<int>(e, "a face"));
      event.decision = r.rest(e);
      side.log.record(std::move(event));
    }
  }
};

}  // namespace

template <Kernel K>
std::optional<TilingSide<K>> read_checkpoint(const std::string& path, const std::string& fingerprint) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (!std::filesystem::exists(path)) return std::nullopt;
    throw CheckpointError("cannot read checkpoint " + path);
  }
  return read_checkpoint<K>(in, path, fingerprint);
}

template <Kernel K>
TilingSide<K> read_checkpoint(std::istream& in, const std::string& path, const std::string& fingerprint) {
  LineReader r(in, path);
  CheckpointReader<K> read{r, {}};
  TilingSide<K> side;
  read.header(fingerprint, side);
  read.number_table();
  read.curves(side);
  read.strips(side);
  read.events(side);
  if (r.next() != "end") r.fail("expected 'end'");
  if (side.strips.size() != side.curves.size() + (side.finished ? 1 : 0))
    r.fail("the strips do not match the curves (one per curve, and one more when finished)");
  return side;
}

template void write_checkpoint<DoubleKernel>(const std::string&, const std::string&, const TilingSide<DoubleKernel>&);
template void write_checkpoint<ExactKernel>(const std::string&, const std::string&, const TilingSide<ExactKernel>&);
template std::optional<TilingSide<DoubleKernel>> read_checkpoint<DoubleKernel>(const std::string&, const std::string&);
template std::optional<TilingSide<ExactKernel>> read_checkpoint<ExactKernel>(const std::string&, const std::string&);
template TilingSide<DoubleKernel> read_checkpoint<DoubleKernel>(std::istream&, const std::string&, const std::string&);
template TilingSide<ExactKernel> read_checkpoint<ExactKernel>(std::istream&, const std::string&, const std::string&);

}  // namespace straightstrip
