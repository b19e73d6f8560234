// Shared gtest main: any test that logs a warning or an error through spdlog fails, unless it
// opens a ptnav::testing::AllowLogWarnings scope (CONTRIBUTING.md H5, after MuJoCo's test fixture).
#include <atomic>
#include <mutex>

#include <gtest/gtest.h>
#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include "tests/test_support.hpp"

namespace ptnav::testing {
std::atomic<int> g_warnings{0};
std::atomic<int> g_allow_depth{0};
namespace {

class CountingSink final : public spdlog::sinks::base_sink<std::mutex> {
 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    if (msg.level >= spdlog::level::warn && g_allow_depth.load() == 0) ++g_warnings;
  }
  void flush_() override {}
};

}  // namespace

AllowLogWarnings::AllowLogWarnings() { ++g_allow_depth; }
AllowLogWarnings::~AllowLogWarnings() { --g_allow_depth; }
int logged_warnings() { return g_warnings.load(); }

}  // namespace ptnav::testing

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  auto sink = std::make_shared<ptnav::testing::CountingSink>();
  auto console = std::make_shared<spdlog::logger>("ptnav-test", sink);
  console->set_level(spdlog::level::trace);
  spdlog::set_default_logger(console);
  struct Checker final : ::testing::EmptyTestEventListener {
    void OnTestStart(const ::testing::TestInfo&) override { ptnav::testing::g_warnings = 0; }
    void OnTestEnd(const ::testing::TestInfo& info) override {
      if (ptnav::testing::g_warnings.load() > 0 && info.result()->Passed()) {
        ADD_FAILURE() << info.name() << " logged " << ptnav::testing::g_warnings.load()
                      << " warning(s)/error(s); wrap expected ones in AllowLogWarnings";
      }
    }
  };
  ::testing::UnitTest::GetInstance()->listeners().Append(new Checker);
  return RUN_ALL_TESTS();
}
