// Memory by pipeline stage (the strips of thesis 3.2-3.4 and their stages: S's windows, the
// butterflies, the candidate search): the bytes the program holds, the most each stage saw,
// and a budget that stops a run at the allocation that would exceed it, naming the stage.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace straightstrip {

enum class MemoryStage { tiling, windows, butterflies, candidates };
constexpr std::array<std::string_view, 4> kMemoryStageNames{"tiling", "windows", "butterflies", "candidates"};

// While one lives, this thread's allocations are its stage's (the innermost one's, nested).
class InMemoryStage {
 public:
  explicit InMemoryStage(MemoryStage stage);
  ~InMemoryStage();
  InMemoryStage(const InMemoryStage&) = delete;
  InMemoryStage& operator=(const InMemoryStage&) = delete;

 private:
  MemoryStage outer_;
};

// Every operator new beyond `bytes` held at once throws std::bad_alloc (0: no budget). Counts
// the program's own allocations (C++ new/delete), not the GMP limbs of the exact kernel.
void set_memory_budget(std::size_t bytes);
std::size_t memory_budget();
// The most held at once while each stage was the current one, in bytes.
std::array<std::size_t, 4> memory_peaks();
// The stage whose allocation went over the budget, or null when none did.
const std::string_view* memory_exhausted_in();

}  // namespace straightstrip
