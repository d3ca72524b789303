// How the workshop names strips (README, "Workshop"): thesis 3.2 grows the tiling outward from
// the source geodesic S on each side, so a strip is named by its side and its place in that
// order: side +1 → "A", side −1 → "B", counted from S outward (A1 is the strip along S on
// side +1). The parts of a severed strip (thesis 3.5; one per segment of its inner curve)
// are "A3.1", "A3.2", ... in the order of the segments.
#pragma once

#include <array>
#include <string>

namespace straightstrip {

// "A3" for side +1, order 3; "B2" for side −1, order 2 (order counts from 1).
std::string strip_label(int side, int order);
// "A3.2": part 2 (from 1) of strip A3; a strip of one part keeps its own label.
std::string part_label(const std::string& strip, int part, int parts);
// A colour per strip, far from its neighbours' (golden-ratio hue steps), as 0..255 RGB; the
// OBJ's materials and the PLY's face colours use the same one.
std::array<int, 3> strip_colour(int index);
std::string hex_colour(const std::array<int, 3>& rgb);

}  // namespace straightstrip
