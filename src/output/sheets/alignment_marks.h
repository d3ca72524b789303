// Alignment marks (etch): every `every` length along each curve, a mark on the two pieces that
// meet at that curve on the surface, so that neighbouring pieces line up as the tiling lays
// them (thesis Fig. 1.1b: each panel lies along its inner curve; its neighbour's inner curve
// is its outer curve). On the piece whose inner curve it is, a mark sits on the inner edge at
// its own arclength; on the piece across it (the strip whose outer curve it is, or along S the
// other side's first strip), at the foot of the nearest point of that piece's inner curve,
// raised by the distance to it, so on the trim line. A mark that cannot be placed on both
// pieces (its foot beyond an end of the other's inner curve, or farther than δ) is left off
// both: every mark drawn has its partner.
#pragma once

#include "output/sheets/pieces.h"

#include <vector>

namespace straightstrip {

// Adds the marks to `parts` (cut_pieces(tiling)); `every` > 0 in mesh units. Returns the
// number of mark pairs placed.
long place_alignment_marks(const WorkshopTiling& tiling, std::vector<PiecePart>& parts, double every);

}  // namespace straightstrip
