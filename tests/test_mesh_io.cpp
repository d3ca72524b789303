// Tests for the mesh readers and the exact OFF writer (src/mesh/raw_mesh.cpp).
//
// The central property: one mesh written as OFF, OBJ, ASCII PLY and binary PLY (both byte
// orders) reads back as the same exact RawMesh, and write_off → read_off is the identity on
// the exact rationals.
#include "mesh/raw_mesh.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace straightstrip;
namespace fs = std::filesystem;

namespace {

// A fresh directory per test case, removed afterwards.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "straightstrip_io_XXXXXX").string();
    REQUIRE(mkdtemp(pattern.data()) != nullptr);
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE(out.good());
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError was thrown");
  return "";
}

bool same_geometry(const RawMesh& a, const RawMesh& b) {
  if (a.points.size() != b.points.size() || a.faces != b.faces) return false;
  for (size_t v = 0; v < a.points.size(); ++v)
    for (int k = 0; k < 3; ++k)
      if (a.points[v][k].exact != b.points[v][k].exact ||
          a.points[v][k].nearest != b.points[v][k].nearest)
        return false;
  return true;
}

// Four vertices and two faces (one a quad, to check that polygons are kept as read), with
// dyadic coordinates so that binary floats hold them exactly.
const double reference_xyz[4][3] = {{0, 0, 0}, {1.5, 0, -0.25}, {1.5, 2, 0.125}, {-3, 2, 1024}};
const std::vector<std::vector<int>> reference_faces = {{0, 1, 2}, {0, 2, 3, 1}};

RawMesh reference_mesh() {
  RawMesh m;
  for (const auto& p : reference_xyz)
    m.points.push_back({InputNumber::from_double(p[0]), InputNumber::from_double(p[1]),
                        InputNumber::from_double(p[2])});
  m.faces = reference_faces;
  return m;
}

template <class T>
void put(std::string& out, T value, bool big_endian) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if ((std::endian::native == std::endian::big) != big_endian)
    std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

// The reference mesh as binary PLY with properties the reader must skip: a uchar colour and
// a list in the vertex element, an int flag after the index list, and an element of its own.
std::string binary_ply(bool big_endian) {
  std::string s = std::string("ply\nformat ") +
                  (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\n"
                  "comment written by test_mesh_io\n"
                  "element vertex 4\n"
                  "property double x\n"
                  "property uchar red\n"
                  "property float y\n"
                  "property list uchar short extra\n"
                  "property double z\n"
                  "element face 2\n"
                  "property list uchar uint vertex_indices\n"
                  "property int flags\n"
                  "element material 1\n"
                  "property ushort id\n"
                  "end_header\n";
  for (const auto& p : reference_xyz) {
    put<double>(s, p[0], big_endian);
    put<std::uint8_t>(s, 200, big_endian);
    put<float>(s, static_cast<float>(p[1]), big_endian);
    put<std::uint8_t>(s, 2, big_endian);
    put<std::int16_t>(s, -5, big_endian);
    put<std::int16_t>(s, 7, big_endian);
    put<double>(s, p[2], big_endian);
  }
  for (const auto& f : reference_faces) {
    put<std::uint8_t>(s, static_cast<std::uint8_t>(f.size()), big_endian);
    for (int v : f) put<std::uint32_t>(s, static_cast<std::uint32_t>(v), big_endian);
    put<std::int32_t>(s, -1, big_endian);
  }
  put<std::uint16_t>(s, 9, big_endian);
  return s;
}

}  // namespace

TEST_CASE("coordinates are read as the exact rationals the text denotes", "[io]") {
  std::istringstream in("OFF\n3 1 0\n0.1 -2.5e-3 7\n1e2 .5 0.3\n0 0 1\n3 0 1 2\n");
  const RawMesh m = read_off(in, "t.off");
  REQUIRE(m.points.size() == 3);
  CHECK(m.points[0][0].exact == mpq_class(1, 10));
  CHECK(m.points[0][0].nearest == 0.1);
  CHECK(m.points[0][1].exact == mpq_class(-1, 400));
  CHECK(m.points[0][2].exact == 7);
  CHECK(m.points[1][0].exact == 100);
  CHECK(m.points[1][1].exact == mpq_class(1, 2));
  // 0.1 + 0.2 == 0.3 holds for the rationals, unlike for the doubles.
  CHECK(m.points[0][0].exact + mpq_class(2, 10) == m.points[1][2].exact);
  CHECK(m.faces == std::vector<std::vector<int>>{{0, 1, 2}});
  CHECK(m.point_line == std::vector<long>{3, 4, 5});
  CHECK(m.face_line == std::vector<long>{6});
}

TEST_CASE("elements are named with their file line when it is known", "[io]") {
  RawMesh m;
  m.point_line = {0, 15};
  m.face_line = {40};
  CHECK(m.vertex_name(1) == "vertex 1 (line 15)");
  CHECK(m.vertex_name(0) == "vertex 0");
  CHECK(m.vertex_name(12) == "vertex 12");  // generated meshes have no lines
  CHECK(m.face_name(0) == "face 0 (line 40)");
  CHECK(m.face_name(3) == "face 3");
}

TEST_CASE("OFF variants: colours, normals, comments, counts on the header line, CRLF", "[io]") {
  const RawMesh expected = reference_mesh();
  std::istringstream coff(
      "# leading comment\r\n\r\nCOFF 4 2 0\r\n"
      "0 0 0 255 0 0 255\r\n1.5 0 -0.25 0 255 0 255 # a comment\r\n"
      "1.5 2 0.125 1 1 1 1\r\n\r\n-3 2 1024 0 0 0 0\r\n"
      "3 0 1 2 255 0 0\r\n4 0 2 3 1\r\n");
  const RawMesh a = read_off(coff, "c.off");
  CHECK(same_geometry(a, expected));
  CHECK(a.point_line == std::vector<long>{4, 5, 6, 8});
  CHECK(a.face_line == std::vector<long>{9, 10});

  std::istringstream noff("NOFF\n4 2\n0 0 0 0 0 1\n1.5 0 -0.25 0 0 1\n1.5 2 0.125 0 0 1\n"
                          "-3 2 1024 0 0 1\n3 0 1 2\n4 0 2 3 1\n");
  CHECK(same_geometry(read_off(noff, "n.off"), expected));
}

TEST_CASE("OBJ: index forms, relative indices and ignored statements", "[io]") {
  std::istringstream in(
      "# exported\nmtllib m.mtl\no thing\ng group\ns off\n"
      "v 0 0 0\nv 1.5 0 -0.25 1.0\nvt 0 0\nvn 0 0 1\nv 1.5 2 0.125\n"
      "usemtl red\nf 1/1 2/1/1 3//1\nv -3 2 1024\n"
      "l 1 2\nf -4 -2 \\\n -1 2\n");
  const RawMesh m = read_obj(in, "t.obj");
  CHECK(same_geometry(m, reference_mesh()));
  CHECK(m.point_line == std::vector<long>{6, 7, 10, 13});
  CHECK(m.face_line == std::vector<long>{12, 15});
}

TEST_CASE("OBJ: index 0, an index past the vertices and unknown statements are refused", "[io]") {
  std::istringstream zero("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  CHECK_THAT(message_of([&] { read_obj(zero, "z.obj"); }),
             Catch::Contains("z.obj:4: face 0: vertex index 0 is invalid"));
  std::istringstream past("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 3 2 4\n");
  CHECK_THAT(message_of([&] { read_obj(past, "p.obj"); }),
             Catch::Contains("p.obj:5: face 1: vertex index 4 is out of range"));
  std::istringstream relative("v 0 0 0\nf -1 -2 -3\nv 1 0 0\n");
  CHECK_THAT(message_of([&] { read_obj(relative, "r.obj"); }),
             Catch::Contains("r.obj:2: face 0: relative vertex index -2"));
  std::istringstream unknown("v 0 0 0\nbogus 1 2\n");
  CHECK_THAT(message_of([&] { read_obj(unknown, "u.obj"); }),
             Catch::Contains("u.obj:2: unknown OBJ statement 'bogus'"));
}

TEST_CASE("the same mesh as OFF, OBJ, ASCII PLY and binary PLY reads identically", "[io]") {
  TempDir dir;
  const RawMesh expected = reference_mesh();
  write_text(dir.file("m.off"),
             "OFF\n4 2 0\n0 0 0\n1.5 0 -0.25\n1.5 2 0.125\n-3 2 1024\n3 0 1 2\n4 0 2 3 1\n");
  write_text(dir.file("m.obj"),
             "v 0 0 0\nv 1.5 0 -0.25\nv 1.5 2 0.125\nv -3 2 1024\nf 1 2 3\nf 1 3 4 2\n");
  // ASCII PLY with the face element first (so indices refer forward) and records that wrap.
  write_text(dir.file("m.ply"),
             "ply\r\nformat ascii 1.0\r\nelement face 2\r\nproperty list uchar int vertex_index\r\n"
             "element vertex 4\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\n"
             "property uchar red\r\nend_header\r\n"
             "3 0 1 2\r\n4 0 2\r\n3 1\r\n0 0 0 1\r\n1.5 0 -0.25 2\r\n1.5 2 0.125 3\r\n-3 2 1024 4\r\n");
  write_text(dir.file("le.PLY"), binary_ply(false));
  write_text(dir.file("be.ply"), binary_ply(true));
  for (const char* name : {"m.off", "m.obj", "m.ply", "le.PLY", "be.ply"}) {
    INFO(name);
    const RawMesh m = read_mesh(dir.file(name));
    CHECK(m.file == dir.file(name));
    CHECK(same_geometry(m, expected));
  }
  // Binary files have no lines; ASCII PLY records are numbered from the header's end.
  CHECK(read_mesh(dir.file("le.PLY")).point_line == std::vector<long>{0, 0, 0, 0});
  CHECK(read_mesh(dir.file("m.ply")).face_line == std::vector<long>{11, 12});
  CHECK(read_mesh(dir.file("m.ply")).point_line == std::vector<long>{14, 15, 16, 17});
}

TEST_CASE("binary PLY floats become the exact rationals they are", "[io]") {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty int z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  const float values[3][2] = {{0.1f, 0}, {1, 0}, {0, 1}};
  for (const auto& v : values) {
    put<float>(s, v[0], false);
    put<float>(s, v[1], false);
    put<std::int32_t>(s, -7, false);
  }
  put<std::uint8_t>(s, 3, false);
  for (int i = 0; i < 3; ++i) put<std::int32_t>(s, i, false);
  std::istringstream in(s);
  const RawMesh m = read_ply(in, "f.ply");
  // 0.1f is 13421773 / 2^27, not 1/10.
  CHECK(m.points[0][0].exact == mpq_class(13421773, 134217728));
  CHECK(m.points[0][0].exact != mpq_class(1, 10));
  CHECK(m.points[0][0].nearest == static_cast<double>(0.1f));
  CHECK(m.points[2][2].exact == -7);

  std::string nan_file = s;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan_file.data() + nan_file.find("end_header\n") + 11 + 12 + 4, &nan, 4);
  std::istringstream nan_in(nan_file);
  CHECK_THAT(message_of([&] { read_ply(nan_in, "n.ply"); }),
             Catch::Contains("n.ply: vertex 1: coordinate 'nan' is not a finite number"));
}

TEST_CASE("truncated and malformed files are refused with the file and line", "[io]") {
  std::istringstream few_vertices("OFF\n3 1 0\n0 0 0\n1 0 0\n");
  CHECK_THAT(message_of([&] { read_off(few_vertices, "a.off"); }),
             Catch::Contains("a.off:4: the file ends after 2 vertices, but the header announced 3"));
  std::istringstream bad_counts("OFF\n3 x 0\n");
  CHECK_THAT(message_of([&] { read_off(bad_counts, "b.off"); }), Catch::Contains("b.off:2:"));
  std::istringstream bad_index("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n");
  CHECK_THAT(message_of([&] { read_off(bad_index, "c.off"); }),
             Catch::Contains("c.off:6: face 0: vertex index '1.5' is not an integer"));
  std::istringstream short_face("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n");
  CHECK_THAT(message_of([&] { read_off(short_face, "d.off"); }),
             Catch::Contains("d.off:6: face 0: announces 4 vertices but lists 3"));
  std::istringstream range("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  CHECK_THAT(message_of([&] { read_off(range, "e.off"); }),
             Catch::Contains("e.off:6: face 0: vertex index 3 is out of range"));
  std::istringstream two_coordinates("OFF\n1 0 0\n0 0\n");
  CHECK_THAT(message_of([&] { read_off(two_coordinates, "f.off"); }),
             Catch::Contains("f.off:3: vertex 0: expected 3 coordinates, found 2"));
  std::istringstream no_header("3 1 0\n");
  CHECK_THAT(message_of([&] { read_off(no_header, "g.off"); }),
             Catch::Contains("g.off:1: the file does not start with an OFF header"));
  std::istringstream hex("OFF\n1 0 0\n0x1p3 0 0\n");
  CHECK_THAT(message_of([&] { read_off(hex, "h.off"); }),
             Catch::Contains("h.off:3: vertex 0: coordinate '0x1p3' is not a finite decimal number"));

  std::string ply = binary_ply(false);
  ply.resize(ply.size() - 12);  // ends inside face 1 (the material element is 2 bytes)
  std::istringstream cut(ply);
  CHECK_THAT(message_of([&] { read_ply(cut, "t.ply"); }),
             Catch::Contains("t.ply: the data ends inside face 1 (data byte"));
  std::istringstream ascii_cut(
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 1\n");
  CHECK_THAT(message_of([&] { read_ply(ascii_cut, "u.ply"); }),
             Catch::Contains("u.ply:11: the data ends inside vertex 1"));
  std::istringstream no_z("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                          "property float y\nend_header\n0 0\n");
  CHECK_THAT(message_of([&] { read_ply(no_z, "v.ply"); }),
             Catch::Contains("v.ply:3: the vertex element has no scalar property 'z'"));
}

TEST_CASE("write_off then read_off reproduces the exact rationals", "[io]") {
  RawMesh m;
  const std::vector<mpq_class> values = {
      mpq_class(1, 10), mpq_class(-7, 8), mpq_class(1, 3), mpq_class(-22, 7),
      mpq_class("123456789000000001/1000000000"), mpq_class(0), mpq_class(5),
      mpq_class(1, 1 << 30), mpq_class("1/1000000000000000000000000000000")};
  for (size_t i = 0; i + 2 < values.size(); i += 3) {
    std::array<InputNumber, 3> p;
    for (int k = 0; k < 3; ++k) {
      p[k].exact = values[i + k];
      p[k].nearest = values[i + k].get_d();
    }
    m.points.push_back(p);
  }
  m.faces = {{0, 1, 2}};
  std::ostringstream out;
  write_off(m, out);
  CHECK_THAT(out.str(), Catch::StartsWith("OFF\n3 1 0\n0.1 -0.875 1/3\n"));
  std::istringstream in(out.str());
  const RawMesh back = read_off(in, "back.off");
  REQUIRE(back.points.size() == m.points.size());
  for (size_t v = 0; v < m.points.size(); ++v)
    for (int k = 0; k < 3; ++k) CHECK(back.points[v][k].exact == m.points[v][k].exact);
  CHECK(back.faces == m.faces);
  // A rational read as "p/q" gets the correctly rounded double, like a decimal does.
  CHECK(back.points[0][2].nearest == 1.0 / 3.0);
  CHECK(back.points[1][0].nearest == -22.0 / 7.0);
}

TEST_CASE("write_off_file replaces the file atomically and leaves nothing on failure", "[io]") {
  TempDir dir;
  const RawMesh m = reference_mesh();
  const std::string path = dir.file("out.off");
  write_text(path, "old contents");
  write_off_file(m, path);
  CHECK_FALSE(fs::exists(path + ".tmp"));
  CHECK(same_geometry(read_mesh(path), m));

  const std::string missing = dir.file("no/such/dir/out.off");
  CHECK_THAT(message_of([&] { write_off_file(m, missing); }), Catch::Contains(missing));
  CHECK_FALSE(fs::exists(missing));
  CHECK_FALSE(fs::exists(missing + ".tmp"));
}

TEST_CASE("read_mesh dispatches on the extension and names unreadable paths", "[io]") {
  TempDir dir;
  write_text(dir.file("m.Obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  CHECK(read_mesh(dir.file("m.Obj")).faces.size() == 1);
  write_text(dir.file("m.stp"), "solid x\n");
  CHECK_THAT(message_of([&] { read_mesh(dir.file("m.stp")); }),
             Catch::Contains("unknown mesh format '.stp'") && Catch::Contains(".stl"));
  write_text(dir.file("m.STL"), "solid x\n");  // STL, case-insensitively, and read as such
  CHECK_THAT(message_of([&] { read_mesh(dir.file("m.STL")); }), Catch::Contains("ends inside the solid"));
  CHECK_THAT(message_of([&] { read_mesh(dir.file("missing.off")); }),
             Catch::Contains(dir.file("missing.off") + ": cannot open the file"));
  fs::create_directory(dir.file("dir.off"));
  CHECK_THAT(message_of([&] { read_mesh(dir.file("dir.off")); }),
             Catch::Contains(dir.file("dir.off") + ": is a directory"));
}
