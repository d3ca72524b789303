// Checkpoints of a tiling run (tiling.h's TilingSide): one side's curves, strips, statistics
// and degeneracy records, written after every strip, so that a run longer than a working
// session (the exact kernel on a 5K-face curved mesh: hours) can stop and go on, and so that
// the two sides can be computed in two processes and joined.
//
// The curves are written exactly: under the exact kernel each coordinate is the expression
// DAG that computed it (exact_real.h's ExactRealTable), under the double kernel the double's
// bits (C99 hexadecimal). A side resumed from a checkpoint therefore goes on from the same
// expressions, and a run that stopped and went on writes the same tiling as one that did not
// (tests/test_tiling.cpp checks it, tree by tree). One thing differs: subexpressions a curve
// shared with the mesh's own numbers (an unfolding's coefficients) come back as copies, so a
// test of identity (K::same) between the two answers "not known" where it answered "same",
// and the exact sign behind it decides instead (more slowly, or, for a zero too deep to prove,
// by refusing). No such test compares a curve's point with a mesh number: the tests run here
// (a resumed exact side against an unbroken one) find the same tiling. The strips' doubles are
// written to the bit as well.
//
// A checkpoint belongs to one computation, named by a fingerprint the caller makes (the
// CLI: the mesh file's bytes, every option that changes the result, and the program's own
// bytes); a checkpoint with another fingerprint is refused, not resumed.
#pragma once

#include "tiling/tiling.h"

#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>

namespace straightstrip {

// A checkpoint file that cannot be used: unreadable, malformed (the message names the line),
// or of another computation.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `side` to `path` (atomically: a reader sees the old file or the new one).
template <Kernel K>
void write_checkpoint(const std::string& path, const std::string& fingerprint, const TilingSide<K>& side);

// The side stored at `path`, or nullopt when there is no such file. Throws CheckpointError
// for a file that is malformed or whose fingerprint or kernel differs.
template <Kernel K>
std::optional<TilingSide<K>> read_checkpoint(const std::string& path, const std::string& fingerprint);

// The side a checkpoint's text holds; `name` is the file for messages. Throws CheckpointError as
// above (the fuzz target reads through this).
template <Kernel K>
TilingSide<K> read_checkpoint(std::istream& in, const std::string& name, const std::string& fingerprint);

}  // namespace straightstrip
