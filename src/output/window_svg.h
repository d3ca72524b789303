// An SVG picture of the windows around one face, in the manner of thesis Fig. 3.2 (thesis
// 3.2): the faces near a centre face are unfolded into one plane, and drawn over them are
// the windows of window propagation (vertex-less regions with dashed outlines: linear
// windows pale blue, vertex windows pale orange), the source curve S (blue), the upper
// bound U (red: straight pieces and chords of arcs, completion pieces dashed) and U's convex
// corners (red dots, with the two lines bounding each corner's admissible cone).
//
// It is a picture, not geometry: everything is converted to double. The unfolding is the
// isometric hinge unfolding of a breadth-first set of faces around the centre face; a face
// reached twice keeps its first unfolding, so across a cut (a vertex whose star is not flat)
// neighbouring faces need not meet in the picture.
#pragma once

#include "kernel/kernel.h"
#include "mesh/mesh.h"
#include "mesh/surface_point.h"
#include "upper_bound/upper_bound.h"
#include "windows/windows.h"

#include <string>

namespace straightstrip {

struct WindowSvgOptions {
  // -1: the face of the first convex corner, else the face of the source's middle point.
  int centre_face = -1;
  // Faces within this many edge-steps of the centre are unfolded.
  int rings = 6;
  double width_px = 900;
};

// Writes the picture to `path` atomically (atomic_file.h); throws
// std::runtime_error naming the path when it cannot.
template <Kernel K>
void write_windows_svg(const std::string& path, const Mesh<K>& mesh, const WindowPropagation<K>& windows,
                       const Polyline<K>& source, const UpperBound<K>& bound, const WindowSvgOptions& options);

extern template void write_windows_svg<DoubleKernel>(const std::string&, const Mesh<DoubleKernel>&,
                                                     const WindowPropagation<DoubleKernel>&,
                                                     const Polyline<DoubleKernel>&, const UpperBound<DoubleKernel>&,
                                                     const WindowSvgOptions&);
extern template void write_windows_svg<ExactKernel>(const std::string&, const Mesh<ExactKernel>&,
                                                    const WindowPropagation<ExactKernel>&,
                                                    const Polyline<ExactKernel>&, const UpperBound<ExactKernel>&,
                                                    const WindowSvgOptions&);

}  // namespace straightstrip
