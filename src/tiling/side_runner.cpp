// The sides of a tiling (thesis 3.2-3.4) one after the other, in two threads, or in two
// processes joined through their checkpoints (checkpoint.h).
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
#include <optional>
#include <system_error>
#include <thread>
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

template <Kernel K>
std::array<TilingSide<K>, 2> run_in_threads(const Mesh<K>& mesh, SideJob<K>& plus, SideJob<K>& minus) {
  compute_lazy_values(mesh);
  std::array<std::exception_ptr, 2> failure;
  auto run = [](SideJob<K>& job, std::exception_ptr& failed) {
    try {
      if (!job.state.finished) job.run(job.state);
    } catch (...) {
      failed = std::current_exception();
    }
  };
  {
    std::optional<std::jthread> minus_side;
    try {
      minus_side.emplace(run, std::ref(minus), std::ref(failure[1]));
    } catch (const std::system_error&) {  // no thread to be had: the sides one after the other
    }
    run(plus, failure[0]);
    if (!minus_side) run(minus, failure[1]);
  }
  for (const std::exception_ptr& failed : failure)
    if (failed) std::rethrow_exception(failed);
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
void compute_lazy_values(const Mesh<K>& mesh) {
  for (int h = 0; h < 3 * mesh.num_faces(); ++h) {
    mesh.corner(h);
    if (mesh.twin(h) >= 0) mesh.unfold_factor(h);
  }
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    mesh.total_turn(v);
    mesh.kind(v);
  }
}

template <Kernel K>
std::array<TilingSide<K>, 2> run_sides(const Mesh<K>& mesh, SideJob<K> plus, SideJob<K> minus, Parallelism parallelism,
                                       const std::function<int(std::exception_ptr)>& report_failure) {
  if (parallelism == Parallelism::sequential) return run_sequentially(plus, minus);
  if (parallelism == Parallelism::threads) {
    if constexpr (K::is_exact) throw std::logic_error("run_sides: the exact kernel's sides run in processes, not threads");
    else return run_in_threads(mesh, plus, minus);
  }
  return run_in_processes(plus, minus, report_failure);
}

template std::array<TilingSide<DoubleKernel>, 2> run_sides<DoubleKernel>(
    const Mesh<DoubleKernel>&, SideJob<DoubleKernel>, SideJob<DoubleKernel>, Parallelism,
    const std::function<int(std::exception_ptr)>&);
template std::array<TilingSide<ExactKernel>, 2> run_sides<ExactKernel>(
    const Mesh<ExactKernel>&, SideJob<ExactKernel>, SideJob<ExactKernel>, Parallelism,
    const std::function<int(std::exception_ptr)>&);
template void compute_lazy_values<DoubleKernel>(const Mesh<DoubleKernel>&);
template void compute_lazy_values<ExactKernel>(const Mesh<ExactKernel>&);

}  // namespace straightstrip
