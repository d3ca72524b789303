// The material pieces of a tiling (thesis Fig. 1.1b, docs/algorithm.md §6): each strip's panel
// is the δ-wide rectangle laid along its inner curve, trimmed to the strip's width profile
// w(s) (§15). A severed strip (thesis 3.5) is cut as one part per segment of its inner curve.
// Everything is in mesh units, in the part's own frame: x along the inner curve from the
// part's start, y across it (0 on the inner curve, up to δ).
#pragma once

#include "output/sheets/workshop_tiling.h"

#include <array>
#include <string>
#include <vector>

namespace straightstrip {

// One alignment mark on a part: a mark at an arclength of a curve shared by two strips, drawn
// on both (alignment_marks.h); `partner` is the part and index of its other placement.
struct AlignmentMark {
  std::string name;  // "<curve name>:<k>", e.g. "A3:4"; the partner carries the same name
  double x = 0, y = 0;        // in the part's frame; y = 0 on the inner edge
  bool on_inner_edge = true;  // false: on the trim line (the strip's outer curve)
  int partner_part = -1, partner_mark = -1;
};

struct PiecePart {
  std::string label;  // "A3", or "A3.1" for part 1 of a severed strip
  int strip = -1;     // index into WorkshopTiling::strips
  int part = 0, parts = 1;
  double s0 = 0, s1 = 0;          // the part's arclength range along the inner curve
  double before = 0, after = 0;   // material beyond the inner curve's ends (end_allowance)
  std::vector<std::array<double, 2>> trim;  // (x, w): the trim line, empty without a profile
  std::vector<AlignmentMark> marks;
  double length() const { return s1 - s0; }
  double material_length() const { return before + (s1 - s0) + after; }
  double x_min() const { return -before; }
  double x_max() const { return s1 - s0 + after; }
};

// The parts of every strip, in the order of the strips and segments, with their trim lines
// (no marks: place_alignment_marks adds them).
std::vector<PiecePart> cut_pieces(const WorkshopTiling& tiling);

// How far the strip reaches beyond the ends of its inner curve: at each end, the outer
// curve's end point projected on the inner curve's end tangent (straight-line estimate; the
// boundary closes the strip there, obliquely). 0 for a strip bounded by the mesh boundary,
// whose boundary end is not estimated.
std::array<double, 2> end_allowance(const WorkshopTiling& tiling, int strip);

}  // namespace straightstrip
