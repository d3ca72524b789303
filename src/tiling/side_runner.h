// The two sides of a tiling (thesis 3.2-3.4, grown outward from S on each side in turn) are
// independent given S, so they can be computed apart: one after the other in this process,
// at once in two threads of this process (the double kernel), or at once in two processes that
// hand their finished sides back through checkpoint files (checkpoint.h). How they ran changes
// nothing in the tiling join_sides makes of them.
#pragma once

#include "tiling/tiling.h"

#include <array>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>

namespace straightstrip {

enum class Parallelism {
  sequential,  // +1, then −1, here
  threads,     // each unfinished side in a thread of its own, sharing the mesh (double kernel only:
               // the exact kernel's numbers share refinements and radicals between all their copies)
  processes,   // each unfinished side in a child process of its own
};

// The mesh's values computed on first use (unfold factors, corner angles, vertex kinds),
// computed all at once, so that threads sharing the mesh only read it.
template <Kernel K>
void compute_lazy_values(const Mesh<K>& mesh);

template <Kernel K>
struct SideJob {
  TilingSide<K> state;  // where the side starts: new (only `side` set) or resumed from a checkpoint
  // Takes the side on to its end (tile_side, with the caller's progress line and checkpoints).
  std::function<void(TilingSide<K>&)> run;
  // Parallelism::processes: the checkpoint `run` leaves the finished side in, and its
  // fingerprint. The child's memory is its own: the side comes back only through this file.
  std::string checkpoint, fingerprint;
};

// A side's process failed; it wrote why on stderr and ended with `status`, and the other
// side's process was stopped.
class SideProcessFailed : public std::runtime_error {
 public:
  explicit SideProcessFailed(int exit_status)
      : std::runtime_error("a side's process failed (status " + std::to_string(exit_status) + ")"), status(exit_status) {}
  int status;
};

// The two sides, +1 then −1, each run to its end. Under Parallelism::processes a side that
// fails in its process is reported there by `report_failure` (its message on stderr; it returns
// the exit status), and run_sides throws SideProcessFailed with the first such status. Under
// Parallelism::threads both sides run to their ends and the first side's failure (+1 before
// −1) is thrown again here; `mesh` is the one both sides' jobs tile.
template <Kernel K>
std::array<TilingSide<K>, 2> run_sides(const Mesh<K>& mesh, SideJob<K> plus, SideJob<K> minus, Parallelism parallelism,
                                       const std::function<int(std::exception_ptr)>& report_failure);

}  // namespace straightstrip
