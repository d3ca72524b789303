// The driver of a fuzz target built without libFuzzer (tests/fuzz/README.md).
//
//   fuzz_X FILE|DIR...                       replays each file (a folder: its files, sorted)
//   fuzz_X --mutate SECONDS --seed N DIR...  mutates the files for that long, as a plain fuzzer
//
// Replay is what ctest runs: the seed corpus and every input that ever failed. The mutations
// (byte edits, deletions, inserted numbers and newlines, truncation, splices) find less than
// libFuzzer's coverage-guided search, but need no clang. A finding aborts, and the input is
// written to ./fuzz-finding.
#include "fuzz_target.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace {

std::vector<std::string> input_files(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  for (const std::string& a : args) {
    if (std::filesystem::is_directory(a)) {
      std::vector<std::string> in_dir;
      for (const auto& e : std::filesystem::directory_iterator(a))
        if (e.is_regular_file()) in_dir.push_back(e.path().string());
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else {
      files.push_back(a);
    }
  }
  return files;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "cannot read " << path << "\n";
    std::exit(2);
  }
  return {std::istreambuf_iterator<char>(in), {}};
}

// The input being run, written to ./fuzz-finding by the handler of a fatal signal (an abort,
// a sanitizer's report, a segmentation fault, the hang alarm) with async-signal-safe calls only.
const std::string* g_current = nullptr;

extern "C" void write_finding(int signal) {
  if (g_current) {
    const int fd = ::open("fuzz-finding", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      [[maybe_unused]] const ssize_t written = ::write(fd, g_current->data(), g_current->size());
      ::close(fd);
    }
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

// An input running longer than this is a hang (SIGALRM, handled as a finding), as with
// bench/fuzz.sh's libFuzzer -timeout.
constexpr unsigned kHangSeconds = 10;

void run(const std::string& input) {
  g_current = &input;
  ::alarm(kHangSeconds);
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
  ::alarm(0);
  g_current = nullptr;
}

// One random edit of the kinds a careless exporter or a damaged file makes.
std::string mutate(std::string s, const std::vector<std::string>& pool, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
  static const std::vector<std::string> tokens = {"0", "-1", "1e308", "-8e11", "1e-320", "2147483648", "nan", "\n",
                                                  " ", "#", "/", "4294967295", "0.5", "-0", "1/3", "99999999999"};
  const std::size_t edits = 1 + pick(4);
  for (std::size_t e = 0; e < edits; ++e) {
    switch (pick(6)) {
      case 0: if (!s.empty()) s[pick(s.size())] = static_cast<char>(rng()); break;
      case 1: if (!s.empty()) { const std::size_t at = pick(s.size()); s.erase(at, 1 + pick(8)); } break;
      case 2: s.insert(pick(s.size() + 1), tokens[pick(tokens.size())]); break;
      case 3: s.resize(pick(s.size() + 1)); break;
      case 4: {  // a piece of another input
        const std::string& other = pool[pick(pool.size())];
        const std::size_t from = pick(other.size() + 1);
        s.insert(pick(s.size() + 1), other.substr(from, pick(64)));
        break;
      }
      default: {  // a digit run changed
        const std::size_t at = pick(s.size() + 1);
        s.insert(at, std::to_string(static_cast<long long>(rng() >> pick(64))));
      }
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  double seconds = 0;
  std::uint64_t seed = 1;
  for (std::size_t i = 0; i + 1 < args.size();) {
    if (args[i] == "--mutate") seconds = std::stod(args[i + 1]);
    else if (args[i] == "--seed") seed = std::stoull(args[i + 1]);
    else { ++i; continue; }
    args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
  }
  for (int sig : {SIGABRT, SIGSEGV, SIGFPE, SIGBUS, SIGILL, SIGALRM}) std::signal(sig, write_finding);
  std::vector<std::string> pool;
  for (const std::string& f : input_files(args)) pool.push_back(read_file(f));
  if (pool.empty()) {
    std::cerr << "no inputs\n";
    return 2;
  }
  long runs = 0;
  for (const std::string& input : pool) run(input), ++runs;
  if (seconds > 0) {
    std::mt19937_64 rng(seed);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      run(mutate(pool[rng() % pool.size()], pool, rng));
      ++runs;
    }
  }
  std::cout << "runs " << runs << " (" << pool.size() << " files), 0 findings\n";
  return 0;
}
