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
  EXPECT_NE(r.output.find(path + ":3: obstacles[0].box.size: must be in (0, 100] m, got -1"), std::string::npos) << r.output;
}

TEST(Cli, BadConfigAndBadSetExitTwo) {
  EXPECT_EQ(run_command(bin() + " --config /nonexistent.yaml config show").status, 2);
  const CommandResult r = run_command(bin() + " --set reactive.pt.kr=1 config show");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--set: reactive.pt.kr: unknown key (did you mean `reactive.pt.k_r`?)"), std::string::npos)
      << r.output;
}

// Writes a scenario file for the tests below and returns its path.
std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/ptnav_cli_" + name;
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return path;
}

TEST(Cli, ErrorsSuggestTheFix) {
  // A misspelt key is reported as unknown, with the nearest valid key, before anything "missing".
  const std::string centre = write_file("centre.yaml", "name: x\nobstacles:\n  - box: {centre: [1, 1, 0.5], size: [1, 1, 1]}\n");
  CommandResult r = run_command(bin() + " scenario check " + centre);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(centre + ":3: obstacles[0].box.centre: unknown key (did you mean `center`?)"), std::string::npos)
      << r.output;
  const std::string obstacle = write_file("obstacle.yaml", "name: x\nobstacle:\n  - box: {center: [1, 1, 0.5], size: [1, 1, 1]}\n");
  r = run_command(bin() + " scenario check " + obstacle);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(obstacle + ":2: obstacle: unknown key (did you mean `obstacles`?)"), std::string::npos) << r.output;
  // Built-in scenario names, and a missing file has no made-up line number.
  r = run_command(bin() + " scenario check indor");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("indor: no such file or built-in scenario (did you mean `indoor`?)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find(":0:"), std::string::npos) << r.output;
  r = run_command(bin() + " --config /nonexistent.yaml config show");
  EXPECT_NE(r.output.find("/nonexistent.yaml: no such file"), std::string::npos) << r.output;
  // A key given twice is an error naming both lines.
  const std::string dup = write_file("dup.yaml", "name: x\nbounds: {min: [0, 0], max: [5, 5]}\nname: y\n");
  r = run_command(bin() + " scenario check " + dup);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(dup + ":3: name: duplicate key (first given on line 1)"), std::string::npos) << r.output;
}

TEST(Cli, CheckRunsTheRulesPlanAndRunApply) {
  // `check` used to say "ok" for a missing mesh, a directory and a physically absurd amplitude.
  const std::string mesh = write_file("mesh.yaml", "name: x\nobstacles:\n  - mesh: {file: /tmp, position: [1, 1, 0]}\n");
  CommandResult r = run_command(bin() + " scenario check " + mesh);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(mesh + ":3: obstacles[0].mesh.file: '/tmp': is a directory, not a mesh file"), std::string::npos)
      << r.output;
  const std::string rough = write_file(
      "rough.yaml", "name: x\nterrain:\n  - rough: {min: [1, 1], max: [2, 2], amplitude: 1e30, wavelength: 1}\n");
  r = run_command(bin() + " scenario check " + rough);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(rough + ":3: terrain[0].rough.amplitude: must be in [0, 2] m, got 1e+30"), std::string::npos)
      << r.output;
  // Counts are pluralised.
  const std::string one = write_file("one.yaml", "name: x\ngoals: [[1, 1]]\n");
  r = run_command(bin() + " scenario check " + one);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("1 goal, 0 obstacles, 0 terrain features, 0 disturbances"), std::string::npos) << r.output;
}

TEST(Cli, RunRefusesAStartInsideABoxBeforeSpawning) {
  const std::string s = write_file("start_in_box.yaml",
                                   "name: x\nbounds: {min: [-5, -5], max: [5, 5]}\nrobot: {start: [0, 0, 0]}\n"
                                   "goals: [[4, 0]]\nobstacles:\n  - box: {center: [0, 0, 0.5], size: [1, 1, 1]}\n");
  const std::string report = "/tmp/ptnav_cli_start_in_box_report.json";
  std::remove(report.c_str());
  CommandResult r = run_command(bin() + " run " + s + " --headless --fast --backend kinematic --report " + report);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(s + ":3: robot.start: the start is in collision with obstacles[0] (the box on line 6)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(report)) << "a run that was refused wrote a report";
  // `plan` refuses it the same way.
  r = run_command(bin() + " plan " + s);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("obstacles[0] (the box on line 6)"), std::string::npos) << r.output;
}

TEST(Cli, ViewOfAMissingFileIsBadInput) {
  const CommandResult r = run_command(bin() + " view /tmp/ptnav_no_such_recording.rrd --seconds 0");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no such file"), std::string::npos) << r.output;
}

TEST(Cli, DashMeansStdout) {
  CommandResult r = run_command("(" + bin() + " plan indoor --json - 2>/dev/null)");  // stdout only
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.rfind("{", 0), 0u) << r.output.substr(0, 200);
  EXPECT_NE(r.output.find("\"status\""), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists("-")) << "a file named '-' was written";
  r = run_command("(" + bin() + " scenario format indoor -o - 2>/dev/null)");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.rfind("name:", 0), 0u) << r.output;
  r = run_command(bin() + " plan indoor --json - --rrd -");
  EXPECT_EQ(r.status, 2) << r.output.substr(0, 300);
}

// The line of `option` in a help text.
std::string help_line(const std::string& help, const std::string& option) {
  const std::size_t at = help.find("  " + option);
  if (at == std::string::npos) return "";
  return help.substr(at, help.find('\n', at) - at);
}

TEST(Cli, HelpShowsDefaultsAndDescribesPositionals) {
  CommandResult r = run_command(bin() + " run --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(help_line(r.output, "--map").find("=sensed"), std::string::npos) << r.output;
  EXPECT_NE(help_line(r.output, "--controller").find("=ptc"), std::string::npos) << r.output;
  EXPECT_NE(help_line(r.output, "--seed").find("=1"), std::string::npos) << r.output;
  EXPECT_NE(help_line(r.output, "--timeout").find("[s]"), std::string::npos) << r.output;
  r = run_command(bin() + " walk --help");
  EXPECT_NE(help_line(r.output, "--duration").find("=10"), std::string::npos) << r.output;
  r = run_command(bin() + " plan --help");
  EXPECT_NE(help_line(r.output, "--start").find("X Y [VX VY]"), std::string::npos) << r.output;
  EXPECT_EQ(help_line(r.output, "--start").find("x 2"), std::string::npos) << r.output;
  r = run_command(bin() + " scenario check --help");
  EXPECT_NE(r.output.find("scenario file or built-in name"), std::string::npos) << r.output;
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
