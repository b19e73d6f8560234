// Tests the ptnav executable's command line (app/cli/cli.hpp): help, version, exit codes, errors.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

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

// The set-up's link (app/setup.sh link, also done by demo and test) makes `ptnav` work as the
// README writes it, from any directory: the binary finds its assets through the compiled-in source dir.
TEST(Cli, SetupPutsPtnavOnThePathAndItWorksFromAnyDirectory) {
  const std::string dir = "/tmp/ptnav_cli_path_" + std::to_string(::getpid());
  ASSERT_EQ(run_command("rm -rf " + dir + " && mkdir -p " + dir).status, 0);
  const CommandResult link = run_command("PTNAV_LINK=" + dir + "/ptnav bash app/setup.sh link");
  ASSERT_EQ(link.status, 0) << link.output;
  EXPECT_NE(link.output.find("ptnav is on the PATH: " + dir + "/ptnav -> "), std::string::npos) << link.output;
  const std::string path = "cd /tmp && PATH=" + dir + ":\"$PATH\" ";
  const CommandResult help = run_command(path + "ptnav --help");
  EXPECT_EQ(help.status, 0) << help.output;
  EXPECT_NE(help.output.find("scenario"), std::string::npos) << help.output;
  const CommandResult list = run_command(path + "ptnav scenario list");
  EXPECT_EQ(list.status, 0) << list.output;
  EXPECT_NE(list.output.find("indoor"), std::string::npos) << list.output;
  // The machine's own link, when the set-up made one.
  if (std::filesystem::exists("/usr/local/bin/ptnav")) {
    const CommandResult installed = run_command("cd /tmp && /usr/local/bin/ptnav --help");
    EXPECT_EQ(installed.status, 0) << installed.output;
  }
  std::filesystem::remove_all(dir);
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
