// Stock nesting: the material pieces (pieces.h; thesis Fig. 1.1b, docs/algorithm.md §6: a
// panel of δ · inner length per strip) cut from planks or coils of one length L, a saw kerf k
// lost at every cut between two pieces: one-dimensional bin packing, a plank holding pieces
// l_1..l_n when Σ l_i + (n − 1)·k ≤ L, i.e. items l_i + k in bins of L + k.
//
// The lower bound is Martello and Toth's L2 (Knapsack Problems, 1990, §8.3.1): for each
// threshold K ≤ (L + k)/2, the pieces longer than L + k − K each need a plank of their own,
// those longer than half a plank too, and the pieces of at least K fill the room the latter
// leave before needing more; it is at least the length bound.
//
// First-fit decreasing gives a packing within 11/9·OPT + 6/9 planks (G. Dósa, ESCAPE 2007,
// the tight bound of first fit decreasing); an exact
// search then looks for one with fewer, down to the lower bound (the length bound is
// ⌈Σ (l_i + k) / (L + k)⌉, with k = 0 ⌈Σ l_i / L⌉): bin completion (the longest piece left opens a plank, completed by
// each set of the others that fits and leaves no room for one more, pieces of equal length
// tried once), pruned by the waste the planks may leave in all. Within its node budget it
// proves the count optimal; past it the first-fit decreasing guarantee stands and the gap to
// the bound is reported. Lengths are rounded to a billionth of L, pieces up and planks down, so
// every packing reported fits.
#pragma once

#include <string>
#include <vector>

namespace straightstrip {

struct Nesting {
  std::vector<std::vector<int>> planks;  // indices of the lengths, in cutting order
  long length_bound = 0;                 // ⌈Σ (l + k) / (L + k)⌉
  long lower_bound = 0;                  // Martello and Toth's L2, at least length_bound
  long first_fit_decreasing = 0;         // planks first-fit decreasing used
  bool optimal = false;                  // planks.size() is proved the fewest
  long nodes = 0;                        // search nodes visited
};

// Throws std::invalid_argument when a length exceeds `stock` (the caller names the piece) or
// a value is not positive (kerf may be 0).
Nesting nest_stock(const std::vector<double>& lengths, double stock, double kerf, long node_budget = 5'000'000);

// The first-fit decreasing packing alone (for comparison and the tests).
std::vector<std::vector<int>> first_fit_decreasing(const std::vector<double>& lengths, double stock, double kerf);

}  // namespace straightstrip
