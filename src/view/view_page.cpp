// The viewer page: the page's HTML with three.js imported from data: URLs (an import map), so
// that one file carries everything, and the mesh and document deflated and base64-encoded
// for the script to inflate (a tenth of their text, and nothing for the HTML parser to read).
#include "view/view_page.h"

#include "view/web_assets.h"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <zlib.h>

namespace straightstrip::view {
namespace {

// Replaces the one occurrence of `marker` in `page`; a page without it is a bug of this file.
void fill(std::string& page, const std::string& marker, const std::string& text) {
  const size_t at = page.find(marker);
  if (at == std::string::npos) throw std::logic_error("page.html has no " + marker);
  page.replace(at, marker.size(), text);
}

// zlib's format (RFC 1950), which the page's DecompressionStream("deflate") reads.
std::string deflated(const std::string& bytes) {
  uLongf size = compressBound(bytes.size());
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size(),
                Z_DEFAULT_COMPRESSION) != Z_OK)
    throw std::runtime_error("zlib could not deflate the page's data");
  out.resize(size);
  return out;
}

// Single precision is all WebGL draws in: the mesh goes as little-endian float32 positions
// and int32 corners, deflated (a third of its decimal text before deflating, and nothing to
// parse).
template <class T, class Source>
std::string packed(const Source& rows) {
  std::string bytes;
  bytes.reserve(rows.size() * 3 * sizeof(T));
  for (const auto& row : rows) {
    for (const auto x : row) {
      const T v = static_cast<T>(x);
      char b[sizeof(T)];
      std::memcpy(b, &v, sizeof(T));
      bytes.append(b, sizeof(T));
    }
  }
  return base64(deflated(bytes));
}

std::string mesh_json_text(const PageMesh& mesh) {
  static_assert(std::endian::native == std::endian::little, "the page reads little-endian arrays");
  return "{\"file\":" + nlohmann::json(mesh.file).dump() + ",\"positions\":\"" + packed<float>(mesh.positions) +
         "\",\"faces\":\"" + packed<std::int32_t>(mesh.faces) + "\"}";
}

// The document's numbers to nine significant digits, beyond which the page, drawing in
// single precision, sees nothing: the text of a 100-curve tiling shrinks by about a third.
std::string shortened_numbers(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  bool in_string = false;
  char buffer[32];
  for (size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < json.size()) out += json[++i];
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    if (c != '-' && (c < '0' || c > '9')) {
      out += c;
      continue;
    }
    size_t end = i;
    while (end < json.size() && std::strchr("+-.eE0123456789", json[end])) ++end;
    const std::string token = json.substr(i, end - i);
    if (token.find_first_of(".eE") == std::string::npos || token.size() <= 11) {
      out += token;
    } else {
      std::snprintf(buffer, sizeof buffer, "%.9g", std::strtod(token.c_str(), nullptr));
      out += buffer;
    }
    i = end - 1;
  }
  return out;
}

}  // namespace

PageMesh page_mesh(const RawMesh& raw, const Topology& topology) {
  PageMesh out{raw.file, {}, topology.faces};
  out.positions.reserve(raw.points.size());
  for (const auto& p : raw.points) out.positions.push_back({p[0].nearest, p[1].nearest, p[2].nearest});
  return out;
}

void check_document_fits(const nlohmann::json& doc, const PageMesh& mesh, const std::string& file) {
  const std::string format = doc.is_object() && doc.contains("format") && doc["format"].is_string()
                                 ? doc["format"].get<std::string>()
                                 : std::string();
  if (format != "straightstrip.tiling.v1" && format != "straightstrip.bound.v1")
    throw InputError(file + ": not a tiling, curve or bound file (its \"format\" is not straightstrip.tiling.v1 "
                            "or straightstrip.bound.v1; docs/format.md)");
  const auto count = [&](const char* key) -> long {
    const auto& m = doc.contains("mesh") ? doc["mesh"] : nlohmann::json();
    return m.is_object() && m.contains(key) && m[key].is_number_integer() ? m[key].get<long>() : -1;
  };
  const long v = count("vertices"), f = count("faces");
  if (v != static_cast<long>(mesh.positions.size()) || f != static_cast<long>(mesh.faces.size()))
    throw InputError(file + " was made on a mesh of " + std::to_string(v) + " vertices and " + std::to_string(f) +
                     " faces; " + mesh.file + " has " + std::to_string(mesh.positions.size()) + " and " +
                     std::to_string(mesh.faces.size()));
}

std::string base64(const std::string& bytes) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<unsigned char>(bytes[i + 2]);
    out += digits[(n >> 18) & 63];
    out += digits[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? digits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

std::string view_page(const PageMesh& mesh, const nlohmann::json& document, bool editing) {
  const auto module_url = [](const std::string& name) {
    std::string url = "data:text/javascript;base64,";  // appended: GCC 12 warns falsely (-Wrestrict) on "..." + string
    url += base64(web_asset(name));
    return url;
  };
  const nlohmann::json imports = {
      {"imports",
       {{"three", module_url("three")}, {"three/addons/controls/OrbitControls.js", module_url("orbit_controls")}}}};
  // Filled from the page's end back, so that no inserted text is searched for a marker.
  std::string page = web_asset("page.html");
  fill(page, "<!--SS_VIEWER-->", "<script type=\"module\">\n" + web_asset("viewer.js") + "\n</script>");
  const std::string doc = shortened_numbers(document.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  fill(page, "<!--SS_DATA-->",
       "<script id=\"ss-data\" type=\"application/json\">{\"editing\":" + std::string(editing ? "true" : "false") +
           ",\"mesh\":" + mesh_json_text(mesh) + ",\"document\":\"" + base64(deflated(doc)) + "\"}</script>");
  fill(page, "<!--SS_IMPORT_MAP-->", "<script type=\"importmap\">" + imports.dump() + "</script>");
  return page;
}

}  // namespace straightstrip::view
