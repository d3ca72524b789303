// The viewer page's files (docs/serve_api.md): three.js and its orbit controls, pinned in
// src/view/web/package.json and installed by .ci/install-deps, and the page's own HTML and
// script, compiled into the binary by src/view/embed_assets.cmake.
#pragma once

#include <map>
#include <string>

namespace straightstrip::view {

// "three", "orbit_controls", "page.html", "viewer.js"; throws std::logic_error for another.
const std::string& web_asset(const std::string& name);

}  // namespace straightstrip::view
