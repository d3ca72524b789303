// Fuzz target: the checkpoint reader under both kernels (src/tiling/checkpoint.h; the format in
// docs/format.md §5). Every input ends in a side or a CheckpointError.
//
// The fingerprint is taken from the input's own second line, so that inputs get past the
// check that they belong to this computation and into the sections behind it.
#include "fuzz_target.h"

#include "kernel/double_kernel.h"
#include "kernel/exact_kernel.h"

#include <sstream>

namespace ss = straightstrip;

namespace {

std::string fingerprint_line(const std::string& bytes) {
  const std::string key = "\nfingerprint ";
  const size_t at = bytes.find(key);
  if (at == std::string::npos) return "";
  const size_t start = at + key.size();
  return bytes.substr(start, bytes.find('\n', start) - start);
}

template <ss::Kernel K>
void read(const std::string& bytes, const std::string& fingerprint) {
  std::istringstream in(bytes);
  ss::read_checkpoint<K>(in, "fuzz.ckpt", fingerprint);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes = ss::fuzz::as_text(data, size);
  const std::string fingerprint = fingerprint_line(bytes);
  ss::fuzz::expect_clean_refusal("double", [&] { read<ss::DoubleKernel>(bytes, fingerprint); });
  ss::fuzz::expect_clean_refusal("exact", [&] { read<ss::ExactKernel>(bytes, fingerprint); });
  return 0;
}
