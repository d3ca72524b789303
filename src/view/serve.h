// `straightstrip serve`: the viewer page with editing on, over a local HTTP server bound to
// 127.0.0.1 (docs/serve_api.md). The user picks p and v on the mesh and sees S at once (the
// walk, thesis 3.1), then runs the tiling (thesis 3.2-3.4) with its progress and can cancel it.
#pragma once

#include <ostream>
#include <string>

namespace straightstrip::view {

struct ServeOptions {
  std::string mesh;
  int port = 8080;  // 0: a free port, printed
  bool triangulate = false;
};

// Loads and validates the mesh (throws InputError), then serves until the process is stopped,
// writing the address to `out` once it listens. Returns 2 when the port cannot be bound.
int serve(const ServeOptions& options, std::ostream& out, std::ostream& err);

}  // namespace straightstrip::view
