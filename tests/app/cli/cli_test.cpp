// Tests the ptnav executable's command line (app/cli/cli.hpp): help, version, exit codes, errors.
#include <cstdlib>

#include <gtest/gtest.h>

#include "tests/test_support.hpp"

namespace ptnav::testing {
namespace {

std::string bin() {
  const char* b = std::getenv("PTNAV_BIN");
  return b ? b : "build/release/app/ptnav";
}

TEST(Cli, HelpListsTheSubcommands) {
  const CommandResult r = run_command(bin() + " --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("scenario"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("config"), std::string::npos) << r.output;
}

TEST(Cli, VersionNamesTheEngine) {
  const CommandResult r = run_command(bin() + " --version");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("ptnav 0."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Bullet"), std::string::npos) << r.output;
}

TEST(Cli, BadScenarioExitsTwoNamingFileLineAndField) {
  const std::string path = "/tmp/ptnav_cli_bad.yaml";
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs("name: x\nobstacles:\n  - box: {center: [0, 0, 0], size: [1, 1, -1]}\n", f);
  std::fclose(f);
  const CommandResult r = run_command(bin() + " scenario check " + path);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(path + ":3: obstacles[0].box.size: must be positive"), std::string::npos) << r.output;
}

TEST(Cli, BadConfigAndBadSetExitTwo) {
  EXPECT_EQ(run_command(bin() + " --config /nonexistent.yaml config show").status, 2);
  const CommandResult r = run_command(bin() + " --set reactive.pt.kr=1 config show");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("reactive.pt.kr: unknown key"), std::string::npos) << r.output;
}

TEST(Cli, UnknownSubcommandIsAUsageError) {
  EXPECT_EQ(run_command(bin() + " fly").status, 2);
}

TEST(Cli, BuiltInScenariosCheck) {
  const CommandResult r = run_command(bin() + " scenario list");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("indoor"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ptnav::testing
