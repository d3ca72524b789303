// An SVG of every strip's width profile drawn over its δ-wide material rectangle, in the
// manner of thesis Fig. 1.1(b) ("two resulting strip widths plotted over-top of rectangular
// material pieces showing that the δ width constraint is satisfied"); docs/algorithm.md §6: the
// width profile of each strip is, for arclength s along its inner curve, w(s) = distance
// across the strip; max w ≤ δ is the width guarantee.
//
// One row per strip, stacked top to bottom: a light rectangle of length inner_length and
// height δ (the material piece), and over it the polyline w(s) measured up from the
// rectangle's bottom edge (w = δ touches the top edge), blue where w ≤ δ and red where
// w > δ beyond rounding (kRounding in the .cpp). All rows share one horizontal scale (the
// longest strip fits the picture); the vertical scale is the same unless rows would be too
// thin, in which case it is exaggerated uniformly and a caption line says by how much. It
// is a picture only: nothing here is checked, the checker owns the guarantee.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace straightstrip {

struct StripProfile {
  int inner = -1;           // curve id of the strip's inner curve
  int outer = -1;           // curve id of the outer curve, -1 when the strip is bounded by the mesh boundary
  double inner_length = 0;  // length of the inner curve
  double usage = 0;         // area / (width * inner_length)
  std::vector<std::array<double, 2>> profile;  // (s, w(s)) samples, s in [0, inner_length], sorted by s; may be empty
};

// Writes the SVG atomically (atomic_file.h); throws std::runtime_error naming the path on
// failure (FileWriteError), also when `width` is not positive.
void write_width_profiles_svg(const std::string& path, const std::vector<StripProfile>& strips, double width,
                              const std::string& title, double width_px = 1000);

}  // namespace straightstrip
