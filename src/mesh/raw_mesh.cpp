// Mesh file readers (OFF, OBJ, PLY, STL) and the exact OFF writer (docs/algorithm.md §0: bad input is refused with a
// message naming the element and the file line; §7: coordinates are read exactly).
//
// The readers only parse: they check what the file format itself requires (counts, index
// syntax, index range, finite coordinates) and leave every geometric and topological check
// to build_disk_topology, so that generated meshes and files are validated by one code path.
// Vertex and face ids in messages are 0-based in every format (OBJ files count from 1, so
// an OBJ message also quotes the index as written).
#include "mesh/raw_mesh.h"

#include "output/atomic_file.h"

#include <mpfr.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace straightstrip {

std::string RawMesh::vertex_name(int v) const {
  std::string s = "vertex " + std::to_string(v);
  if (v >= 0 && static_cast<size_t>(v) < point_line.size() && point_line[v] > 0)
    s += " (line " + std::to_string(point_line[v]) + ")";
  return s;
}

std::string RawMesh::face_name(int f) const {
  std::string s = "face " + std::to_string(f);
  if (f >= 0 && static_cast<size_t>(f) < face_line.size() && face_line[f] > 0)
    s += " (line " + std::to_string(face_line[f]) + ")";
  return s;
}

namespace {

// Reading allocates as the data arrives; a header's announced count only pre-sizes up to this
// many entries, so that a corrupt count cannot exhaust memory before truncation is noticed.
constexpr size_t max_reserve = size_t{1} << 20;

[[noreturn]] void fail(const std::string& file, long line, const std::string& what) {
  std::string where = file;
  if (line > 0) where += ":" + std::to_string(line);
  throw InputError(where + ": " + what);
}

std::string quote_token(std::string_view token) {
  constexpr size_t shown = 40;  // a binary file read as text must not flood the terminal
  std::string s(token.substr(0, shown));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  if (token.size() > shown) s += "...";
  return "'" + s + "'";
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// Splits a text line into whitespace-separated tokens, dropping a '#' comment.
std::vector<std::string_view> tokens_of(std::string_view line) {
  if (const size_t hash = line.find('#'); hash != std::string_view::npos)
    line = line.substr(0, hash);
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

template <class Int>
std::optional<Int> parse_integer(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  Int value{};
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  if (token.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The double nearest to q. mpq_get_d truncates, so the rounding goes through MPFR; only a
// subnormal result can be rounded twice, which no sensible coordinate is.
double nearest_double(const mpq_class& q) {
  mpfr_t x;
  mpfr_init2(x, std::numeric_limits<double>::digits);
  mpfr_set_q(x, q.get_mpq_t(), MPFR_RNDN);
  const double d = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return d;
}

// A coordinate is a finite decimal, or "p/q": write_off emits the latter for rationals with
// no finite decimal expansion, and what it writes must read back exactly.
std::optional<InputNumber> parse_coordinate(std::string_view token) {
  if (auto n = parse_decimal(token)) return n;
  const size_t slash = token.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  std::string_view num = token.substr(0, slash);
  const std::string_view den = token.substr(slash + 1);
  bool negative = false;
  if (!num.empty() && (num.front() == '-' || num.front() == '+')) {
    negative = num.front() == '-';
    num.remove_prefix(1);
  }
  if (!all_digits(num) || !all_digits(den)) return std::nullopt;
  const mpz_class d(std::string(den), 10);
  if (d == 0) return std::nullopt;
  InputNumber out;
  out.exact = mpq_class(mpz_class(std::string(num), 10), d);
  out.exact.canonicalize();
  if (negative) out.exact = -out.exact;
  out.nearest = nearest_double(out.exact);
  if (!std::isfinite(out.nearest)) return std::nullopt;
  return out;
}

std::array<InputNumber, 3> parse_point(const std::vector<std::string_view>& tokens, size_t first,
                                       const std::string& file, long line, int vertex) {
  if (tokens.size() < first + 3)
    fail(file, line, "vertex " + std::to_string(vertex) + ": expected 3 coordinates, found " +
                         std::to_string(tokens.size() - first));
  std::array<InputNumber, 3> p;
  for (int k = 0; k < 3; ++k) {
    auto n = parse_coordinate(tokens[first + k]);
    if (!n)
      fail(file, line, "vertex " + std::to_string(vertex) + ": coordinate " +
                           quote_token(tokens[first + k]) + " is not a finite decimal number");
    p[k] = std::move(*n);
  }
  return p;
}

// Reads lines, counting them, with the trailing '\r' of DOS files removed.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& file) : in_(in), file_(file) {}
  bool next(std::string& line) {
    if (!std::getline(in_, line)) {
      if (in_.bad()) fail(file_, 0, "cannot read the file (I/O error)");
      return false;
    }
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  // The next line holding anything besides whitespace and comments.
  bool next_tokens(std::string& line, std::vector<std::string_view>& tokens) {
    while (next(line)) {
      tokens = tokens_of(line);
      if (!tokens.empty()) return true;
    }
    return false;
  }
  long number() const { return number_; }

 private:
  std::istream& in_;
  const std::string& file_;
  long number_ = 0;
};

void check_face_range(const RawMesh& mesh, int index_base) {
  const long nv = static_cast<long>(mesh.points.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int id : mesh.faces[f])
      if (id < 0 || id >= nv)
        fail(mesh.file, mesh.face_line[f],
             "face " + std::to_string(f) + ": vertex index " + std::to_string(id + index_base) +
                 " is out of range (the file has " + std::to_string(nv) + " vertices)");
}

}  // namespace

RawMesh read_off(std::istream& in, const std::string& name) {
  RawMesh mesh;
  mesh.file = name;
  LineReader reader(in, name);
  std::string line;
  std::vector<std::string_view> tokens;

  if (!reader.next_tokens(line, tokens)) fail(name, 0, "the file is empty (expected an OFF header)");
  const std::string_view keyword = tokens[0];
  // Colours (C) and normals (N) only add per-vertex values, which are ignored; the other
  // prefixes change the record layout (texture coordinates, homogeneous or n-D points).
  if (keyword != "OFF" && keyword != "COFF" && keyword != "NOFF" && keyword != "CNOFF") {
    if (keyword.size() > 3 && keyword.substr(keyword.size() - 3) == "OFF")
      fail(name, reader.number(), "the OFF variant " + quote_token(keyword) + " is not supported");
    fail(name, reader.number(), "the file does not start with an OFF header (found " +
                                    quote_token(keyword) + ")");
  }
  if (tokens.size() > 1 && tokens[1] == "BINARY")
    fail(name, reader.number(), "binary OFF is not supported");
  std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
  if (counts.empty()) {
    if (!reader.next_tokens(line, tokens))
      fail(name, reader.number(), "the file ends before the vertex and face counts");
    counts = tokens;
  }
  if (counts.size() < 2)
    fail(name, reader.number(), "expected the vertex, face and edge counts, found " +
                                    std::to_string(counts.size()) + " value");
  std::optional<int> nv = parse_integer<int>(counts[0]);
  std::optional<int> nf = parse_integer<int>(counts[1]);
  if (!nv || *nv < 0 || !nf || *nf < 0)
    fail(name, reader.number(), "the counts " + quote_token(counts[0]) + " " + quote_token(counts[1]) +
                                    " are not non-negative integers");
  if (counts.size() > 2 && !parse_integer<long>(counts[2]))
    fail(name, reader.number(), "the edge count " + quote_token(counts[2]) + " is not an integer");

  mesh.points.reserve(std::min<size_t>(*nv, max_reserve));
  mesh.point_line.reserve(std::min<size_t>(*nv, max_reserve));
  for (int v = 0; v < *nv; ++v) {
    if (!reader.next_tokens(line, tokens))
      fail(name, reader.number(), "the file ends after " + std::to_string(v) +
                                      " vertices, but the header announced " +
                                      std::to_string(*nv));
    mesh.points.push_back(parse_point(tokens, 0, name, reader.number(), v));
    mesh.point_line.push_back(reader.number());
  }
  mesh.faces.reserve(std::min<size_t>(*nf, max_reserve));
  mesh.face_line.reserve(std::min<size_t>(*nf, max_reserve));
  for (int f = 0; f < *nf; ++f) {
    if (!reader.next_tokens(line, tokens))
      fail(name, reader.number(), "the file ends after " + std::to_string(f) +
                                      " faces, but the header announced " + std::to_string(*nf));
    const std::string face = "face " + std::to_string(f) + ": ";
    const std::optional<int> n = parse_integer<int>(tokens[0]);
    if (!n || *n < 0)
      fail(name, reader.number(), face + "the vertex count " + quote_token(tokens[0]) +
                                      " is not a non-negative integer");
    if (tokens.size() < static_cast<size_t>(*n) + 1)
      fail(name, reader.number(), face + "announces " + std::to_string(*n) +
                                      " vertices but lists " + std::to_string(tokens.size() - 1));
    std::vector<int> ids;
    ids.reserve(*n);
    for (int k = 1; k <= *n; ++k) {
      const std::optional<int> id = parse_integer<int>(tokens[k]);
      if (!id) fail(name, reader.number(), face + "vertex index " + quote_token(tokens[k]) + " is not an integer");
      ids.push_back(*id);
    }
    mesh.faces.push_back(std::move(ids));
    mesh.face_line.push_back(reader.number());
  }
  check_face_range(mesh, 0);
  return mesh;
}

RawMesh read_obj(std::istream& in, const std::string& name) {
  RawMesh mesh;
  mesh.file = name;
  LineReader reader(in, name);
  std::string line;
  // Statements that carry nothing the tiling uses: texture and normal data, grouping,
  // materials, and free-form geometry.
  static const std::vector<std::string_view> ignored = {
      "vt", "vn", "vp", "g", "o", "s", "usemtl", "mtllib", "l", "p", "mg", "cstype", "deg",
      "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end",
      "con", "call", "csh", "maplib", "usemap", "lod", "shadow_obj", "trace_obj", "ctech",
      "stech", "bevel", "c_interp", "d_interp"};
  while (reader.next(line)) {
    const long line_no = reader.number();
    // A trailing backslash continues the statement on the next line.
    while (!line.empty() && line.back() == '\\') {
      line.pop_back();
      std::string more;
      if (!reader.next(more)) break;
      line += ' ';
      line += more;
    }
    const std::vector<std::string_view> tokens = tokens_of(line);
    if (tokens.empty()) continue;
    const std::string_view keyword = tokens[0];
    if (keyword == "v") {
      const int v = static_cast<int>(mesh.points.size());
      mesh.points.push_back(parse_point(tokens, 1, name, line_no, v));
      mesh.point_line.push_back(line_no);
    } else if (keyword == "f") {
      const int f = static_cast<int>(mesh.faces.size());
      const std::string face = "face " + std::to_string(f) + ": ";
      std::vector<int> ids;
      ids.reserve(tokens.size() - 1);
      for (size_t k = 1; k < tokens.size(); ++k) {
        // "i", "i/j", "i//k" and "i/j/k" all start with the position index.
        const std::string_view text = tokens[k].substr(0, tokens[k].find('/'));
        const std::optional<int> index = parse_integer<int>(text);
        if (!index)
          fail(name, line_no, face + "vertex index " + quote_token(tokens[k]) + " is not an integer");
        if (*index == 0)
          fail(name, line_no, face + "vertex index 0 is invalid (OBJ indices start at 1)");
        if (*index > 0) {
          ids.push_back(*index - 1);
        } else {
          const long id = static_cast<long>(mesh.points.size()) + *index;
          if (id < 0)
            fail(name, line_no, face + "relative vertex index " + std::to_string(*index) +
                                    " is out of range (only " +
                                    std::to_string(mesh.points.size()) +
                                    " vertices precede it)");
          ids.push_back(static_cast<int>(id));
        }
      }
      mesh.faces.push_back(std::move(ids));
      mesh.face_line.push_back(line_no);
    } else if (std::find(ignored.begin(), ignored.end(), keyword) == ignored.end()) {
      fail(name, line_no, "unknown OBJ statement " + quote_token(keyword));
    }
  }
  // Positive indices may refer forward, so their range is known only at the end.
  check_face_range(mesh, 1);
  return mesh;
}

namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<PlyType> ply_type(std::string_view s) {
  if (s == "char" || s == "int8") return PlyType::int8;
  if (s == "uchar" || s == "uint8") return PlyType::uint8;
  if (s == "short" || s == "int16") return PlyType::int16;
  if (s == "ushort" || s == "uint16") return PlyType::uint16;
  if (s == "int" || s == "int32") return PlyType::int32;
  if (s == "uint" || s == "uint32") return PlyType::uint32;
  if (s == "float" || s == "float32") return PlyType::float32;
  if (s == "double" || s == "float64") return PlyType::float64;
  return std::nullopt;
}

size_t ply_size(PlyType t) {
  switch (t) {
    case PlyType::int8: case PlyType::uint8: return 1;
    case PlyType::int16: case PlyType::uint16: return 2;
    case PlyType::int32: case PlyType::uint32: case PlyType::float32: return 4;
    case PlyType::float64: return 8;
  }
  return 0;
}

bool ply_is_float(PlyType t) { return t == PlyType::float32 || t == PlyType::float64; }

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;
  bool is_list = false;
  PlyType count_type = PlyType::uint8;
};

struct PlyElement {
  std::string name;
  long count = 0;
  long header_line = 0;
  std::vector<PlyProperty> properties;
};

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

// The data section of a PLY file with a cursor. Text data is read token by token (records
// may wrap lines); binary data value by value in the file's byte order.
class PlyData {
 public:
  PlyData(std::string bytes, PlyFormat format, long first_line)
      : bytes_(std::move(bytes)), binary_(format != PlyFormat::ascii),
        big_endian_(format == PlyFormat::binary_big_endian), line_(first_line) {}

  bool binary() const { return binary_; }
  // Where the cursor is, for messages: a line in text files, a byte offset in binary ones.
  long line() const { return binary_ ? 0 : line_; }
  std::string position() const {
    return binary_ ? " (data byte " + std::to_string(pos_) + ")" : "";
  }
  // Moves to the start of the next record, so that line() is the record's line.
  void begin_record() {
    if (!binary_) skip_space();
  }

  // Text files: the next token; nullopt at the end of the data.
  std::optional<std::string_view> token() {
    skip_space();
    const size_t start = pos_;
    while (pos_ < bytes_.size() && !is_space(bytes_[pos_])) ++pos_;
    if (pos_ == start) return std::nullopt;
    return std::string_view(bytes_.data() + start, pos_ - start);
  }

  // Binary files: the next value, integers kept as integers so that they convert exactly;
  // nullopt when the data ends before it.
  struct Value {
    bool floating = false;
    double d = 0;
    long long i = 0;
  };
  std::optional<Value> value(PlyType type) {
    const size_t size = ply_size(type);
    if (bytes_.size() - pos_ < size) return std::nullopt;
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, size);
    pos_ += size;
    if (big_endian_) std::reverse(b, b + size);
    // Assembled by shifts from little-endian bytes, so the host's byte order does not matter.
    std::uint64_t u = 0;
    for (size_t k = size; k-- > 0;) u = (u << 8) | b[k];
    Value v;
    switch (type) {
      case PlyType::int8: v.i = static_cast<std::int8_t>(u); break;
      case PlyType::uint8: v.i = static_cast<std::uint8_t>(u); break;
      case PlyType::int16: v.i = static_cast<std::int16_t>(u); break;
      case PlyType::uint16: v.i = static_cast<std::uint16_t>(u); break;
      case PlyType::int32: v.i = static_cast<std::int32_t>(u); break;
      case PlyType::uint32: v.i = static_cast<std::uint32_t>(u); break;
      case PlyType::float32: {
        float f;
        const auto bits = static_cast<std::uint32_t>(u);
        std::memcpy(&f, &bits, 4);
        v.floating = true;
        v.d = f;
        break;
      }
      case PlyType::float64: {
        double d;
        std::memcpy(&d, &u, 8);
        v.floating = true;
        v.d = d;
        break;
      }
    }
    return v;
  }

 private:
  void skip_space() {
    while (pos_ < bytes_.size() && is_space(bytes_[pos_])) {
      if (bytes_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }

  std::string bytes_;
  bool binary_;
  bool big_endian_;
  size_t pos_ = 0;
  long line_;
};

static_assert(sizeof(float) == 4 && sizeof(double) == 8 &&
                  std::numeric_limits<float>::is_iec559 && std::numeric_limits<double>::is_iec559,
              "binary PLY floats are IEEE 754");

}  // namespace

namespace {

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  long last_line = 0;
};

PlyHeader read_ply_header(LineReader& reader, const std::string& name) {
  std::string line;
  if (!reader.next(line) || line != "ply")
    fail(name, 1, "the file does not start with the PLY magic line 'ply'");
  PlyHeader header;
  bool has_format = false;
  while (reader.next(line)) {
    const long line_no = reader.number();
    const std::vector<std::string_view> tokens = tokens_of(line);
    if (tokens.empty()) continue;
    const std::string_view keyword = tokens[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      if (!has_format) fail(name, line_no, "the PLY header has no 'format' line");
      header.last_line = line_no;
      return header;
    }
    if (keyword == "format") {
      if (tokens.size() != 3 || tokens[2] != "1.0")
        fail(name, line_no, "the format line must read 'format <type> 1.0'");
      if (tokens[1] == "ascii") header.format = PlyFormat::ascii;
      else if (tokens[1] == "binary_little_endian") header.format = PlyFormat::binary_little_endian;
      else if (tokens[1] == "binary_big_endian") header.format = PlyFormat::binary_big_endian;
      else fail(name, line_no, "unknown PLY format " + quote_token(tokens[1]));
      has_format = true;
    } else if (keyword == "element") {
      if (tokens.size() != 3)
        fail(name, line_no, "the element line must read 'element <name> <count>'");
      const std::optional<long> count = parse_integer<long>(tokens[2]);
      if (!count || *count < 0 || *count > INT_MAX)
        fail(name, line_no, "element " + quote_token(tokens[1]) + ": the count " + quote_token(tokens[2]) +
                                " is not a non-negative integer that fits a vertex id");
      header.elements.push_back({std::string(tokens[1]), *count, line_no, {}});
    } else if (keyword == "property") {
      if (header.elements.empty())
        fail(name, line_no, "a property line precedes every element line");
      PlyProperty p;
      if (tokens.size() == 5 && tokens[1] == "list") {
        const std::optional<PlyType> count_type = ply_type(tokens[2]);
        const std::optional<PlyType> item_type = ply_type(tokens[3]);
        if (!count_type || !item_type)
          fail(name, line_no, "the list property " + quote_token(tokens[4]) + " has an unknown type");
        if (ply_is_float(*count_type))
          fail(name, line_no, "the list property " + quote_token(tokens[4]) +
                                  " has a floating-point count type");
        p = {std::string(tokens[4]), *item_type, true, *count_type};
      } else if (tokens.size() == 3) {
        const std::optional<PlyType> type = ply_type(tokens[1]);
        if (!type)
          fail(name, line_no, "the property " + quote_token(tokens[2]) + " has an unknown type " +
                                  quote_token(tokens[1]));
        p = {std::string(tokens[2]), *type, false, PlyType::uint8};
      } else {
        fail(name, line_no, "malformed property line");
      }
      header.elements.back().properties.push_back(p);
    } else {
      fail(name, line_no, "unknown PLY header keyword " + quote_token(keyword));
    }
  }
  fail(name, reader.number(), "the PLY header has no 'end_header' line");
}

}  // namespace

RawMesh read_ply(std::istream& in, const std::string& name) {
  RawMesh mesh;
  mesh.file = name;
  LineReader reader(in, name);
  const PlyHeader header = read_ply_header(reader, name);

  // Which property of which element carries the geometry; -1 when it is skipped.
  std::vector<std::vector<int>> role(header.elements.size());
  constexpr int indices_role = 3;
  int vertex_element = -1, face_element = -1;
  for (size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    role[e].assign(element.properties.size(), -1);
    if (element.name == "vertex" && vertex_element < 0) {
      vertex_element = static_cast<int>(e);
      for (int c = 0; c < 3; ++c) {
        const std::string axis(1, static_cast<char>('x' + c));
        const auto it = std::find_if(element.properties.begin(), element.properties.end(),
                                     [&](const PlyProperty& p) { return p.name == axis && !p.is_list; });
        if (it == element.properties.end())
          fail(name, element.header_line, "the vertex element has no scalar property '" + axis + "'");
        role[e][it - element.properties.begin()] = c;
      }
    } else if (element.name == "face" && face_element < 0) {
      face_element = static_cast<int>(e);
      const auto it = std::find_if(element.properties.begin(), element.properties.end(),
                                   [](const PlyProperty& p) {
                                     return p.is_list && !ply_is_float(p.type) &&
                                            (p.name == "vertex_indices" || p.name == "vertex_index");
                                   });
      if (it == element.properties.end())
        fail(name, element.header_line,
             "the face element has no integer list property 'vertex_indices'");
      role[e][it - element.properties.begin()] = indices_role;
    }
  }
  if (vertex_element < 0) fail(name, header.last_line, "the PLY header declares no 'vertex' element");
  if (face_element < 0) fail(name, header.last_line, "the PLY header declares no 'face' element");

  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) fail(name, 0, "cannot read the file (I/O error)");
  PlyData data(std::move(bytes), header.format, header.last_line + 1);

  for (size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    const bool is_vertex = static_cast<int>(e) == vertex_element;
    const bool is_face = static_cast<int>(e) == face_element;
    const size_t expected = std::min<size_t>(element.count, max_reserve);
    if (is_vertex) {
      mesh.points.reserve(expected);
      mesh.point_line.reserve(expected);
    } else if (is_face) {
      mesh.faces.reserve(expected);
      mesh.face_line.reserve(expected);
    }
    for (long r = 0; r < element.count; ++r) {
      data.begin_record();
      const long record_line = data.line();
      const std::string record = element.name + " " + std::to_string(r);
      const auto truncated = [&]() {
        fail(name, record_line, "the data ends inside " + record + data.position() +
                                    ", but the header announced " + std::to_string(element.count) +
                                    " " + element.name + " records");
      };
      // Text: a token that must be an integer (list counts, vertex indices).
      const auto text_integer = [&](const char* what) {
        const std::optional<std::string_view> t = data.token();
        if (!t) truncated();
        const std::optional<long long> i = parse_integer<long long>(*t);
        if (!i) fail(name, data.line(), record + ": " + what + " " + quote_token(*t) + " is not an integer");
        return *i;
      };
      const auto binary_value = [&](PlyType type) {
        const std::optional<PlyData::Value> v = data.value(type);
        if (!v) truncated();
        return *v;
      };
      std::array<InputNumber, 3> point;
      std::vector<int> ids;
      for (size_t k = 0; k < element.properties.size(); ++k) {
        const PlyProperty& p = element.properties[k];
        const int what = role[e][k];
        if (p.is_list) {
          const long long n = data.binary() ? binary_value(p.count_type).i : text_integer("list length");
          if (n < 0)
            fail(name, data.line(), record + ": the list " + quote_token(p.name) + " has negative length " +
                                        std::to_string(n) + data.position());
          for (long long j = 0; j < n; ++j) {
            long long id = 0;
            if (data.binary()) id = binary_value(p.type).i;
            else if (what == indices_role) id = text_integer("vertex index");
            else if (!data.token()) truncated();
            if (what != indices_role) continue;
            if (id < INT_MIN || id > INT_MAX)
              fail(name, data.line(), record + ": vertex index " + std::to_string(id) +
                                          " is out of range" + data.position());
            ids.push_back(static_cast<int>(id));
          }
          continue;
        }
        if (!data.binary()) {
          const std::optional<std::string_view> t = data.token();
          if (!t) truncated();
          if (what < 0) continue;
          std::optional<InputNumber> n = parse_coordinate(*t);
          if (!n)
            fail(name, data.line(), record + ": coordinate " + quote_token(*t) +
                                        " is not a finite decimal number");
          point[what] = std::move(*n);
          continue;
        }
        const PlyData::Value v = binary_value(p.type);
        if (what < 0) continue;
        if (!v.floating) {
          point[what].exact = mpq_class(static_cast<long>(v.i));
          point[what].nearest = static_cast<double>(v.i);
        } else if (std::isfinite(v.d)) {
          point[what] = InputNumber::from_double(v.d);
        } else {
          fail(name, 0, record + ": coordinate '" + (std::isnan(v.d) ? "nan" : "inf") +
                            "' is not a finite number" + data.position());
        }
      }
      if (is_vertex) {
        mesh.points.push_back(std::move(point));
        mesh.point_line.push_back(record_line);
      } else if (is_face) {
        mesh.faces.push_back(std::move(ids));
        mesh.face_line.push_back(record_line);
      }
    }
  }
  // The vertex element may follow the face element, so ranges are checked at the end.
  check_face_range(mesh, 0);
  return mesh;
}

// ------------------------------------------------------------------------------------------
// STL: a list of triangles ("facets"), each with its own three corners and a normal that is
// ignored (the corners' order gives the orientation). Corners with exactly equal coordinates
// are one vertex: the first corner at a point gives it its id and line; nearly equal ones
// stay apart (merging them is --repair's, repair.h). Faces are the facets in file order, so
// face k is facet k.

namespace {

// Vertex ids by exact coordinates, in the order the points first occur.
class StlVertices {
 public:
  explicit StlVertices(RawMesh& mesh) : mesh_(mesh) {}
  int id(std::array<InputNumber, 3> p, long line) {
    const std::array<mpq_class, 3> key{p[0].exact, p[1].exact, p[2].exact};
    const auto [it, fresh] = ids_.emplace(key, static_cast<int>(mesh_.points.size()));
    if (fresh) {
      mesh_.points.push_back(std::move(p));
      mesh_.point_line.push_back(line);
    }
    return it->second;
  }

 private:
  RawMesh& mesh_;
  std::map<std::array<mpq_class, 3>, int> ids_;
};

RawMesh read_ascii_stl(std::istream& in, const std::string& name) {
  RawMesh mesh;
  mesh.file = name;
  StlVertices vertices(mesh);
  LineReader reader(in, name);
  std::string line;
  std::vector<std::string_view> tokens;
  // The grammar as the keyword expected next: "solid", then per facet "facet normal", "outer
  // loop", three "vertex" and "endloop", "endfacet"; then "endsolid" (another solid may follow).
  enum class Expect { solid, facet_or_end, outer_loop, vertex, endfacet } expect = Expect::solid;
  std::vector<int> corners;
  long facet_line = 0;
  bool ended = false;
  auto facet = [&] { return "facet " + std::to_string(mesh.faces.size()) + ": "; };
  while (reader.next(line)) {
    tokens = tokens_of(line);
    if (tokens.empty()) continue;
    const std::string_view keyword = tokens[0];
    const long line_no = reader.number();
    switch (expect) {
      case Expect::solid:
        if (keyword != "solid") fail(name, line_no, "expected 'solid', found " + quote_token(keyword));
        expect = Expect::facet_or_end;
        ended = false;
        break;
      case Expect::facet_or_end:
        if (keyword == "endsolid") {
          expect = Expect::solid;
          ended = true;
          break;
        }
        if (keyword != "facet")
          fail(name, line_no, facet() + "expected 'facet normal' or 'endsolid', found " + quote_token(keyword));
        facet_line = line_no;
        corners.clear();
        expect = Expect::outer_loop;
        break;
      case Expect::outer_loop:
        if (keyword != "outer" || tokens.size() < 2 || tokens[1] != "loop")
          fail(name, line_no, facet() + "expected 'outer loop', found " + quote_token(keyword));
        expect = Expect::vertex;
        break;
      case Expect::vertex:
        if (keyword == "endloop") {
          if (corners.size() != 3)
            fail(name, line_no, facet() + "has " + std::to_string(corners.size()) + " vertices; STL facets have 3");
          expect = Expect::endfacet;
          break;
        }
        if (keyword != "vertex") fail(name, line_no, facet() + "expected 'vertex', found " + quote_token(keyword));
        if (corners.size() == 3) fail(name, line_no, facet() + "has more than 3 vertices; STL facets have 3");
        corners.push_back(vertices.id(parse_point(tokens, 1, name, line_no, static_cast<int>(mesh.points.size())), line_no));
        break;
      case Expect::endfacet:
        if (keyword != "endfacet") fail(name, line_no, facet() + "expected 'endfacet', found " + quote_token(keyword));
        mesh.faces.push_back(corners);
        mesh.face_line.push_back(facet_line);
        expect = Expect::facet_or_end;
        break;
    }
  }
  if (expect == Expect::solid && !ended) fail(name, 0, "the file is empty (expected 'solid')");
  if (expect != Expect::solid)
    fail(name, reader.number(), "the file ends inside " +
                                    (expect == Expect::facet_or_end ? std::string("the solid (no 'endsolid')")
                                                                    : "facet " + std::to_string(mesh.faces.size())));
  return mesh;
}

// Binary STL: an 80-byte header, the facet count (uint32, little endian), then per facet
// 12 float32 (normal, three corners) and a 2-byte attribute count, 50 bytes in all.
constexpr size_t kStlHeader = 84, kStlFacet = 50;

std::uint32_t little_endian_u32(const unsigned char* b) {
  return static_cast<std::uint32_t>(b[0]) | static_cast<std::uint32_t>(b[1]) << 8 |
         static_cast<std::uint32_t>(b[2]) << 16 | static_cast<std::uint32_t>(b[3]) << 24;
}

RawMesh read_binary_stl(const std::string& bytes, const std::string& name) {
  RawMesh mesh;
  mesh.file = name;
  if (bytes.size() < kStlHeader)
    fail(name, 0, "the binary STL file has " + std::to_string(bytes.size()) +
                      " bytes, fewer than its 84-byte header (and it does not start with 'solid')");
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint32_t count = little_endian_u32(data + 80);
  const std::uint64_t expected = kStlHeader + static_cast<std::uint64_t>(kStlFacet) * count;
  if (bytes.size() != expected)
    fail(name, 0, "the binary STL header announces " + std::to_string(count) + " facets (" +
                      std::to_string(expected) + " bytes), but the file has " + std::to_string(bytes.size()) +
                      " bytes" + (bytes.size() < expected ? ": it is truncated" : ""));
  StlVertices vertices(mesh);
  mesh.faces.reserve(std::min<size_t>(count, max_reserve));
  for (std::uint32_t f = 0; f < count; ++f) {
    const unsigned char* record = data + kStlHeader + static_cast<size_t>(kStlFacet) * f;
    std::vector<int> corners;
    for (int c = 0; c < 3; ++c) {
      std::array<InputNumber, 3> p;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t bits = little_endian_u32(record + 12 + 12 * c + 4 * k);
        float value;
        std::memcpy(&value, &bits, 4);
        if (!std::isfinite(value))
          fail(name, 0, "facet " + std::to_string(f) + ": vertex " + std::to_string(c) + " has a coordinate '" +
                            (std::isnan(value) ? "nan" : "inf") + "' that is not a finite number (data byte " +
                            std::to_string(kStlHeader + static_cast<size_t>(kStlFacet) * f + 12 + 12 * c + 4 * k) + ")");
        p[k] = InputNumber::from_double(value);
      }
      corners.push_back(vertices.id(std::move(p), 0));
    }
    mesh.faces.push_back(std::move(corners));
    mesh.face_line.push_back(0);
  }
  return mesh;
}

}  // namespace

RawMesh read_stl(std::istream& in, const std::string& name) {
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) fail(name, 0, "cannot read the file (I/O error)");
  // Binary files may also begin with "solid"; a size that matches the binary layout decides.
  if (bytes.size() >= kStlHeader) {
    const std::uint32_t count = little_endian_u32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80);
    if (bytes.size() == kStlHeader + static_cast<std::uint64_t>(kStlFacet) * count) return read_binary_stl(bytes, name);
  }
  size_t first = 0;
  while (first < bytes.size() && is_space(bytes[first])) ++first;
  if (bytes.compare(first, 5, "solid") == 0) {
    std::istringstream text(bytes);
    return read_ascii_stl(text, name);
  }
  return read_binary_stl(bytes, name);
}

RawMesh read_mesh(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  RawMesh (*reader)(std::istream&, const std::string&) = nullptr;
  if (extension == ".off") reader = read_off;
  else if (extension == ".obj") reader = read_obj;
  else if (extension == ".ply") reader = read_ply;
  else if (extension == ".stl") reader = read_stl;
  else
    throw InputError(path + ": unknown mesh format " +
                     (extension.empty() ? std::string("(no file extension)") : quote_token(extension)) +
                     "; expected .off, .obj, .ply or .stl");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file: " + std::strerror(errno));
  return reader(in, path);
}

void write_off(const RawMesh& mesh, std::ostream& out) {
  out << "OFF\n" << mesh.points.size() << ' ' << mesh.faces.size() << " 0\n";
  for (const auto& p : mesh.points)
    out << exact_text(p[0].exact) << ' ' << exact_text(p[1].exact) << ' ' << exact_text(p[2].exact) << '\n';
  for (const auto& f : mesh.faces) {
    out << f.size();
    for (int v : f) out << ' ' << v;
    out << '\n';
  }
}

void write_off_file(const RawMesh& mesh, const std::string& path) {
  try {
    write_file_atomically(path, [&mesh](std::ostream& out) { write_off(mesh, out); });
  } catch (const FileWriteError& e) {
    throw InputError(path + ": cannot write the file: " + e.reason);  // a path the user gave
  }
}

}  // namespace straightstrip
