#pragma once
// Shared helpers of the libFuzzer targets under tests/fuzz (see tests/fuzz/README.md).
// The contract every target checks: any input gives either a LoadError (a clear error naming file,
// line and field) or a valid object; never a crash, a hang, another exception type, or a NaN.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace ptnav::fuzz {

// Reports a broken contract and aborts, so libFuzzer (or the replay driver) records the input.
[[noreturn]] inline void contract_broken(const std::string& what) {
  std::fprintf(stderr, "fuzz contract broken: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace ptnav::fuzz
