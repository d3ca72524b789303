// What every fuzz target shares (tests/fuzz/README.md; docs/algorithm.md §0: bad input gets a
// clear refusal, never a crash, a hang or an internal error).
//
// A target is LLVMFuzzerTestOneInput: built with clang's libFuzzer (bench/fuzz.sh) it is
// fuzzed; built with replay_main.cpp it replays files (the ctest replay of the corpus and of
// every input that ever failed) or mutates them itself when no libFuzzer is at hand.
#pragma once

#include "kernel/kernel.h"
#include "mesh/raw_mesh.h"
#include "output/atomic_file.h"
#include "tiling/checkpoint.h"
#include "tiling/tiling.h"
#include "walk/walk.h"
#include "windows/windows.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace straightstrip::fuzz {

// A finding: the fuzzer (or the replay) stops on it, with the input saved by libFuzzer.
[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

// Runs `work`; the exceptions the command line reports as exit 1 or 2 (report_failure in
// src/cli/main.cpp, which this list follows) are clean refusals, any other is a finding (the
// command would exit 3, "internal error").
template <class Work>
void expect_clean_refusal(const char* target, Work&& work) {
  try {
    work();
  } catch (const InputError&) {
  } catch (const CheckpointError&) {
  } catch (const FileWriteError&) {
  } catch (const UndecidableSign&) {
  } catch (const TilingError&) {
  } catch (const WalkError&) {
  } catch (const UnsupportedVertex&) {
  } catch (const std::bad_alloc&) {
  } catch (const std::exception& e) {
    finding(std::string(target) + ": internal error (exit 3): " + e.what());
  }
}

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace straightstrip::fuzz
