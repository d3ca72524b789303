// The viewer page (thesis 3.1-3.4 drawn: the mesh, S, the curves and their strips; docs/serve_api.md):
// one self-contained HTML file holding three.js, the page's script, the mesh and a tiling,
// bound or curve file, so that it opens from disk with no server and no network. `serve`
// hands out the same page with editing on.
#pragma once

#include "mesh/raw_mesh.h"
#include "mesh/topology.h"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace straightstrip::view {

// The mesh as the page draws it: its triangles as validated (after --triangulate, the fans),
// so that the ids in a tiling file name the page's faces.
struct PageMesh {
  std::string file;
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<int, 3>> faces;
};
PageMesh page_mesh(const RawMesh& raw, const Topology& topology);

// Throws InputError unless `doc` is a tiling, curve or bound file (docs/format.md) made on a
// mesh of `mesh`'s vertex and face counts; `file` names it in the message.
void check_document_fits(const nlohmann::json& doc, const PageMesh& mesh, const std::string& file);

// The page: `document` drawn over the mesh (null: the mesh alone); with `editing`, the
// controls that talk to `serve`'s API.
std::string view_page(const PageMesh& mesh, const nlohmann::json& document, bool editing);

// RFC 4648 base64, for the data: URLs the page imports three.js from.
std::string base64(const std::string& bytes);

}  // namespace straightstrip::view
