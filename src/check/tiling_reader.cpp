// Reading a tiling file (docs/format.md, version 1) for the verifier.
//
// Everything needed to interpret the file is validated here and refused with an InputError
// that names the JSON path ("curves[3].segments[0][7]: edge (4, 9) is not an edge of the
// mesh"): missing fields, wrong types, ids out of range, a mesh of another size. What can be
// interpreted but breaks docs/format.md's rules (t outside (0, 1), xyz off the point, ends off the
// boundary, ...) is left to the structure check, which reports it as a failure instead.
#include "check/check_internal.h"
#include "mesh/mesh_checksum.h"

#include <cstdio>
#include <map>
#include <sstream>

namespace straightstrip::check_detail {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(path.empty() ? what : path + ": " + what);
}

const json& member(const json& object, const std::string& path, const char* name) {
  const auto it = object.find(name);
  if (it == object.end()) fail(path, std::string("missing field \"") + name + "\"");
  return *it;
}

std::string child(const std::string& path, const char* name) {
  return path.empty() ? std::string(name) : path + "." + name;
}
std::string index(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

double number(const json& j, const std::string& path) {
  if (!j.is_number()) fail(path, "expected a number, found " + j.dump());
  const double d = j.get<double>();
  if (!std::isfinite(d)) fail(path, "expected a finite number");
  return d;
}

long integer(const json& j, const std::string& path) {
  if (!j.is_number_integer()) fail(path, "expected an integer, found " + j.dump());
  return j.get<long>();
}

const json& array(const json& j, const std::string& path) {
  if (!j.is_array()) fail(path, "expected an array, found " + j.dump().substr(0, 40));
  return j;
}

const json& object(const json& j, const std::string& path) {
  if (!j.is_object()) fail(path, "expected an object");
  return j;
}

int vertex_id(const CheckMesh& mesh, const json& j, const std::string& path) {
  const long v = integer(j, path);
  if (v < 0 || v >= mesh.num_vertices())
    fail(path, "vertex " + std::to_string(v) + " is out of range (the mesh has " +
                   std::to_string(mesh.num_vertices()) + " vertices)");
  return static_cast<int>(v);
}

V3 triple(const json& j, const std::string& path) {
  array(j, path);
  if (j.size() != 3) fail(path, "expected three numbers");
  return {number(j[0], index(path, 0)), number(j[1], index(path, 1)), number(j[2], index(path, 2))};
}

TPoint read_point(const CheckMesh& mesh, const json& j, const std::string& path) {
  object(j, path);
  TPoint p;
  const int kinds = static_cast<int>(j.contains("vertex")) + static_cast<int>(j.contains("edge")) +
                    static_cast<int>(j.contains("face"));
  if (kinds != 1) fail(path, "a point has exactly one of \"vertex\", \"edge\", \"face\"");
  if (j.contains("vertex")) {
    p.kind = TPoint::Kind::vertex;
    p.v = vertex_id(mesh, j["vertex"], child(path, "vertex"));
    p.pos = mesh.P[p.v];
    for (int h : mesh.fan(p.v)) p.faces.push_back(CheckMesh::face_of(h));
    p.on_boundary = mesh.boundary_vertex[p.v] != 0;
  } else if (j.contains("edge")) {
    p.kind = TPoint::Kind::edge;
    const std::string ep = child(path, "edge");
    const json& e = array(j["edge"], ep);
    if (e.size() != 2) fail(ep, "expected two vertex ids");
    p.a = vertex_id(mesh, e[0], index(ep, 0));
    p.b = vertex_id(mesh, e[1], index(ep, 1));
    if (!mesh.is_edge(p.a, p.b))
      fail(path, "edge (" + std::to_string(p.a) + ", " + std::to_string(p.b) +
                     ") is not an edge of the mesh");
    p.t = number(member(j, path, "t"), child(path, "t"));
    p.pos = (1 - p.t) * mesh.P[p.a] + p.t * mesh.P[p.b];
    for (int h : {mesh.halfedge(p.a, p.b), mesh.halfedge(p.b, p.a)})
      if (h >= 0) p.faces.push_back(CheckMesh::face_of(h));
    p.on_boundary = mesh.is_boundary_edge(p.a, p.b);
  } else {
    p.kind = TPoint::Kind::face;
    const long f = integer(j["face"], child(path, "face"));
    if (f < 0 || f >= mesh.num_faces())
      fail(child(path, "face"), "face " + std::to_string(f) + " is out of range (the mesh has " +
                                    std::to_string(mesh.num_faces()) + " faces)");
    p.f = static_cast<int>(f);
    const V3 b = triple(member(j, path, "bary"), child(path, "bary"));
    p.bary = {b.x, b.y, b.z};
    p.faces = {p.f};
    p.pos = mesh.point(p.f, bary_in_face(mesh, p, p.f));
  }
  p.xyz = triple(member(j, path, "xyz"), child(path, "xyz"));
  return p;
}

}  // namespace

std::string xyz_text(V3 p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", p.x, p.y, p.z);
  return buf;
}

std::string point_path(int curve, int polyline, long point) {
  return "curves[" + std::to_string(curve) + "].segments[" + std::to_string(polyline) + "][" +
         std::to_string(point) + "]";
}

Tiling read_tiling(const CheckMesh& mesh, const json& root) {
  if (!root.is_object()) throw InputError("the tiling file is not a JSON object");
  Tiling tiling;
  const json& format = member(root, "", "format");
  if (!format.is_string() || format.get<std::string>() != "straightstrip.tiling.v1")
    fail("format", "expected \"straightstrip.tiling.v1\", found " + format.dump());

  if (root.contains("mesh")) {
    const json& m = object(root["mesh"], "mesh");
    if (m.contains("vertices") && integer(m["vertices"], "mesh.vertices") != mesh.num_vertices())
      fail("mesh.vertices", "the tiling was made for a mesh with " + m["vertices"].dump() +
                                " vertices; this mesh has " + std::to_string(mesh.num_vertices()));
    if (m.contains("faces") && integer(m["faces"], "mesh.faces") != mesh.num_faces())
      fail("mesh.faces", "the tiling was made for a mesh with " + m["faces"].dump() +
                             " faces; this mesh has " + std::to_string(mesh.num_faces()));
    // After the counts (the plainer message when they differ): the checksum names the mesh
    // itself, so that a tiling of an edited mesh of the same size is refused too.
    if (m.contains("checksum")) {
      const json& c = m["checksum"];
      if (!c.is_string() || !is_mesh_checksum(c.get<std::string>()))
        fail("mesh.checksum", "expected a string \"fnv1a64:\" and 16 hex digits, found " + c.dump().substr(0, 40));
      if (c.get<std::string>() != mesh.checksum)
        fail("mesh.checksum", "the tiling was made for the mesh with checksum " + c.get<std::string>() +
                                  "; this mesh has checksum " + mesh.checksum + " (another mesh, or this one edited)");
      tiling.has_checksum = true;
    }
    if (m.contains("area")) {
      tiling.has_mesh_area = true;
      tiling.mesh_area = number(m["area"], "mesh.area");
    }
  }

  const json& parameters = object(member(root, "", "parameters"), "parameters");
  const bool curve_file = member(parameters, "parameters", "width").is_null() && root.contains("strips") &&
                          root["strips"].is_array() && root["strips"].empty();
  if (curve_file) {
    tiling.has_width = false;
  } else {
    tiling.width = number(member(parameters, "parameters", "width"), "parameters.width");
    if (!(tiling.width > 0)) fail("parameters.width", "the width must be positive");
  }
  if (parameters.contains("severing") && !parameters["severing"].is_null()) {
    if (!parameters["severing"].is_boolean())
      fail("parameters.severing", "expected true or false");
    tiling.severing = parameters["severing"].get<bool>();
  }

  const json& curves = array(member(root, "", "curves"), "curves");
  std::map<long, int> by_id;
  for (size_t c = 0; c < curves.size(); ++c) {
    const std::string cp = index("curves", c);
    const json& jc = object(curves[c], cp);
    TCurve curve;
    curve.id = integer(member(jc, cp, "id"), child(cp, "id"));
    if (!by_id.emplace(curve.id, static_cast<int>(c)).second)
      fail(child(cp, "id"), "curve id " + std::to_string(curve.id) + " is used twice");
    const json& parent = member(jc, cp, "parent");
    if (!parent.is_null()) {
      curve.has_parent = true;
      curve.parent_id = integer(parent, child(cp, "parent"));
    }
    const long side = integer(member(jc, cp, "side"), child(cp, "side"));
    if (side < -1 || side > 1) fail(child(cp, "side"), "expected -1, 0 or +1");
    curve.side = static_cast<int>(side);
    const std::string sp = child(cp, "segments");
    const json& segments = array(member(jc, cp, "segments"), sp);
    for (size_t k = 0; k < segments.size(); ++k) {
      const std::string kp = index(sp, k);
      const json& js = array(segments[k], kp);
      TPolyline line;
      for (size_t i = 0; i < js.size(); ++i) line.points.push_back(read_point(mesh, js[i], index(kp, i)));
      line.arclength.assign(line.points.size(), 0);
      for (size_t i = 1; i < line.points.size(); ++i)
        line.arclength[i] = line.arclength[i - 1] + distance(line.points[i - 1].pos, line.points[i].pos);
      line.length = line.arclength.empty() ? 0 : line.arclength.back();
      curve.length += line.length;
      curve.polylines.push_back(std::move(line));
    }
    if (jc.contains("length") && !jc["length"].is_null()) {
      curve.has_length = true;
      curve.file_length = number(jc["length"], child(cp, "length"));
    }
    tiling.curves.push_back(std::move(curve));
  }
  for (size_t c = 0; c < tiling.curves.size(); ++c) {
    TCurve& curve = tiling.curves[c];
    if (!curve.has_parent) continue;
    const auto it = by_id.find(curve.parent_id);
    if (it == by_id.end())
      fail(child(index("curves", c), "parent"),
           "no curve has id " + std::to_string(curve.parent_id));
    curve.parent = it->second;
  }

  const json& strips = array(member(root, "", "strips"), "strips");
  for (size_t s = 0; s < strips.size(); ++s) {
    const std::string p = index("strips", s);
    const json& js = object(strips[s], p);
    TStrip strip;
    strip.inner_id = integer(member(js, p, "inner"), child(p, "inner"));
    const auto inner = by_id.find(strip.inner_id);
    if (inner == by_id.end())
      fail(child(p, "inner"), "no curve has id " + std::to_string(strip.inner_id));
    strip.inner = inner->second;
    const json& outer = member(js, p, "outer");
    if (!outer.is_null()) {
      strip.outer_id = integer(outer, child(p, "outer"));
      const auto it = by_id.find(strip.outer_id);
      if (it == by_id.end())
        fail(child(p, "outer"), "no curve has id " + std::to_string(strip.outer_id));
      strip.outer = it->second;
    }
    auto optional_number = [&](const char* name, bool& has, double& value) {
      if (js.contains(name) && !js[name].is_null()) {
        has = true;
        value = number(js[name], child(p, name));
      }
    };
    optional_number("area", strip.has_area, strip.area);
    optional_number("inner_length", strip.has_inner_length, strip.inner_length);
    optional_number("usage", strip.has_usage, strip.usage);
    if (js.contains("side") && !js["side"].is_null()) strip.side = static_cast<int>(integer(js["side"], child(p, "side")));
    tiling.strips.push_back(strip);
  }
  if (root.contains("complete") && !root["complete"].is_null()) {
    if (!root["complete"].is_boolean()) fail("complete", "expected true or false");
    tiling.partial = !root["complete"].get<bool>();
  }
  if (tiling.partial && root.contains("failure") && root["failure"].is_object()) {
    const json& f = root["failure"];
    if (f.contains("class") && f["class"].is_string()) tiling.failure = f["class"].get<std::string>();
    if (f.contains("message") && f["message"].is_string()) tiling.failure += ": " + f["message"].get<std::string>();
  }
  // A partial file has no material usage (its strips do not cover the mesh).
  if (tiling.has_width && !(tiling.partial && root.contains("material_usage") && root["material_usage"].is_null()))
    tiling.material_usage = number(member(root, "", "material_usage"), "material_usage");
  return tiling;
}

}  // namespace straightstrip::check_detail
