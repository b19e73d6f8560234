#pragma once
// Helpers shared by all ptnav tests.
#include <cstdio>
#include <string>

namespace ptnav::testing {

// While alive, warnings/errors logged through spdlog do not fail the running test.
class AllowLogWarnings {
 public:
  AllowLogWarnings();
  ~AllowLogWarnings();
  AllowLogWarnings(const AllowLogWarnings&) = delete;
  AllowLogWarnings& operator=(const AllowLogWarnings&) = delete;
};

// Number of warnings/errors logged in the current test outside AllowLogWarnings scopes.
int logged_warnings();

// Result of running a shell command: exit status and combined output.
struct CommandResult {
  int status{-1};      // exit status of the process (0 = success)
  std::string output;  // stdout and stderr, interleaved
};

// Runs `command` through /bin/sh, capturing stdout+stderr.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) r.output.append(buf, n);
  const int raw = pclose(pipe);
  r.status = (raw >= 0 && (raw & 0x7f) == 0) ? ((raw >> 8) & 0xff) : -1;
  return r;
}

}  // namespace ptnav::testing
