// The sides of a tiling (thesis 3.2-3.4) one after the other, or in two processes joined
// through their checkpoints (checkpoint.h).
#include "tiling/side_runner.h"

#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"
#include "tiling/checkpoint.h"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <iostream>
#include <utility>
#include <vector>

namespace straightstrip {
namespace {

template <Kernel K>
std::array<TilingSide<K>, 2> run_sequentially(SideJob<K>& plus, SideJob<K>& minus) {
  plus.run(plus.state);
  minus.run(minus.state);
  return {std::move(plus.state), std::move(minus.state)};
}

// Waits for every child; the first to fail decides the status (its message is on stderr
// already), and the others are stopped: there will be no tiling (their checkpoints keep what
// they did). 0 when all finished.
int wait_for(std::vector<std::pair<pid_t, int>>& children) {
  int failed = 0;
  for (size_t running = children.size(); running > 0; --running) {
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0) break;
    const auto child = std::find_if(children.begin(), children.end(), [pid](const auto& c) { return c.first == pid; });
    const int side = child == children.end() ? 0 : child->second;
    if (child != children.end()) child->first = -1;
    int code = 0;
    if (!WIFEXITED(status)) {
      if (failed) continue;  // stopped by us
      std::cerr << "straightstrip: error: the process for side " << side << " did not finish (killed?)\n";
      code = 3;
    } else {
      code = WEXITSTATUS(status);
    }
    if (code != 0 && !failed) {
      failed = code;
      for (const auto& c : children)
        if (c.first > 0) kill(c.first, SIGTERM);
    }
  }
  return failed;
}

template <Kernel K>
std::array<TilingSide<K>, 2> run_in_processes(SideJob<K>& plus, SideJob<K>& minus,
                                              const std::function<int(std::exception_ptr)>& report_failure) {
  std::cout << std::flush;  // or a child would write out the parent's buffered text again
  std::cerr << std::flush;
  std::vector<std::pair<pid_t, int>> children;
  for (SideJob<K>* job : {&plus, &minus}) {
    if (job->state.finished) continue;
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot start a process for side " + std::to_string(job->state.side));
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // a side outlives no stopped run
      int status = 0;
      try {
        job->run(job->state);
      } catch (...) {
        status = report_failure ? report_failure(std::current_exception()) : 3;
      }
      std::cerr << std::flush;
      _exit(status);  // no destructors, no atexit: the parent owns the outputs
    }
    children.push_back({pid, job->state.side});
  }
  if (const int failed = wait_for(children)) throw SideProcessFailed(failed);
  std::array<TilingSide<K>, 2> sides;
  int i = 0;
  for (SideJob<K>* job : {&plus, &minus}) {
    auto stored = read_checkpoint<K>(job->checkpoint, job->fingerprint);
    if (!stored || !stored->finished)
      throw std::runtime_error("side " + std::to_string(job->state.side) + "'s process left no finished checkpoint");
    sides[i++] = std::move(*stored);
  }
  return sides;
}

}  // namespace

template <Kernel K>
std::array<TilingSide<K>, 2> run_sides(SideJob<K> plus, SideJob<K> minus, Parallelism parallelism,
                                       const std::function<int(std::exception_ptr)>& report_failure) {
  if (parallelism == Parallelism::sequential) return run_sequentially(plus, minus);
  return run_in_processes(plus, minus, report_failure);
}

template std::array<TilingSide<DoubleKernel>, 2> run_sides<DoubleKernel>(
    SideJob<DoubleKernel>, SideJob<DoubleKernel>, Parallelism, const std::function<int(std::exception_ptr)>&);
template std::array<TilingSide<ExactKernel>, 2> run_sides<ExactKernel>(
    SideJob<ExactKernel>, SideJob<ExactKernel>, Parallelism, const std::function<int(std::exception_ptr)>&);

}  // namespace straightstrip
