// Tests app/config/app_config.hpp: defaults are the paper's, strict loading, overrides, round trip.
#include "app/config/app_config.hpp"

#include <gtest/gtest.h>

namespace ptnav::app {
namespace {

void expect_error(const std::string& text, int line, const std::string& key, const std::string& reason) {
  try {
    (void)parse_app_config(text, "c.yaml");
    FAIL() << "expected a LoadError for " << key;
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), "c.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
  }
}

TEST(AppConfig, DefaultsAreThePapers) {
  const AppConfig c;
  EXPECT_EQ(c.reactive.pt.prescribed_time_s, 4.0);
  EXPECT_EQ(c.reactive.pt.k_r, 0.01);
  EXPECT_EQ(c.reactive.pt.k_delta, 0.01);
  EXPECT_EQ(c.reactive.pt.m, 1);
  EXPECT_EQ(c.reactive.alpha, 1.0);
  EXPECT_EQ(c.reactive.clf.k_r1, 1.0);
  EXPECT_EQ(c.reactive.clf.k_r2, 1.0);
  EXPECT_EQ(c.reactive.clf.k_delta1, 1.0);
  EXPECT_EQ(c.reactive.clf.k_delta2, 1.0);
  EXPECT_EQ(validate(c), "");
}

TEST(AppConfig, TheShippedFileLoadsAndRoundTrips) {
  const AppConfig c = load_app_config("config/ptnav.yaml");
  EXPECT_EQ(validate(c), "");
  EXPECT_EQ(parse_app_config(app_config_to_yaml(c), "saved.yaml"), c);
}

TEST(AppConfig, PartialFilesKeepDefaults) {
  const AppConfig c = parse_app_config("reactive:\n  pt: {k_r: 0.5}\n", "c.yaml");
  EXPECT_EQ(c.reactive.pt.k_r, 0.5);
  EXPECT_EQ(c.reactive.pt.prescribed_time_s, 4.0);
}

TEST(AppConfig, BadInputNamesFileLineAndKey) {
  expect_error("reactive:\n  pt:\n    k_rr: 1\n", 3, "reactive.pt.k_rr", "unknown key");
  expect_error("reactive:\n  pt:\n    k_r: fast\n", 3, "reactive.pt.k_r", "expected a number");
  expect_error("reactive:\n  pt:\n    m: 1.5\n", 3, "reactive.pt.m", "expected an integer");
  expect_error("reactive:\n  limits: {enabled: yes}\n", 2, "reactive.limits.enabled", "expected true or false");
  expect_error("reactive:\n  alpha: .nan\n", 2, "reactive.alpha", "must be finite");
  expect_error("reactive:\n  pt:\n    prescribed_time_s: -1\n", 3, "reactive.pt.prescribed_time_s", "must be positive");
  expect_error("reactive: 3\n", 1, "reactive", "expected a mapping");
}

TEST(AppConfig, OptimizerDefaultsAreTheStructsAndBadValuesNameTheKey) {
  EXPECT_EQ(AppConfig{}.planner.optimizer, TrajectoryOptimizerParams{});
  const AppConfig c = parse_app_config("planner:\n  optimizer: {weight_energy: 0.8}\n", "c.yaml");
  EXPECT_EQ(c.planner.optimizer.weight_energy, 0.8);
  EXPECT_EQ(c.planner.optimizer.weight_time, 20.0);
  expect_error("planner:\n  optimizer:\n    clearance_margin: -1\n", 3, "planner.optimizer.clearance_margin", "must be >= 0");
}

// The optimiser's v/a/j limits are the planner's (planner.limits): setting them is an error that
// names the key and the one to use, in a file and in --set, and they are not written out.
TEST(AppConfig, OptimizerLimitsAreNoSettings) {
  expect_error("planner:\n  optimizer:\n    max_vel: 0.8\n", 3, "planner.optimizer.max_vel", "planner.limits.v_max");
  expect_error("planner:\n  optimizer: {max_acc: 0.5}\n", 2, "planner.optimizer.max_acc", "planner.limits.a_max");
  expect_error("planner:\n  optimizer:\n    weight_time: 5\n    max_jerk: 2\n", 4, "planner.optimizer.max_jerk",
               "planner.limits.j_max");
  AppConfig c;
  try {
    apply_override(&c, "planner.optimizer.max_vel=0.8");
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.key(), "planner.optimizer.max_vel");
    EXPECT_NE(e.reason().find("planner.limits.v_max"), std::string::npos) << e.what();
  }
  EXPECT_EQ(c, AppConfig{});
  EXPECT_EQ(app_config_to_yaml(c).find("max_vel"), std::string::npos);
}

TEST(AppConfig, MissingFileIsAnError) {
  EXPECT_THROW((void)load_app_config("/nonexistent/ptnav.yaml"), LoadError);
}

TEST(AppConfig, OverridesSetOneKeyOrFailClearly) {
  AppConfig c;
  apply_override(&c, "reactive.pt.k_r=0.05");
  EXPECT_EQ(c.reactive.pt.k_r, 0.05);
  apply_override(&c, "reactive.limits.enabled=false");
  EXPECT_FALSE(c.reactive.limits.enabled);
  EXPECT_THROW(apply_override(&c, "reactive.pt.nope=1"), LoadError);
  EXPECT_THROW(apply_override(&c, "reactive.pt.k_r=abc"), LoadError);
  EXPECT_THROW(apply_override(&c, "reactive.pt.m=0"), LoadError);
  AppConfig o;  // fresh: a rejected override above leaves its value behind in c
  apply_override(&o, "planner.optimizer.weight_time=5");
  EXPECT_EQ(o.planner.optimizer.weight_time, 5.0);
  apply_override(&o, "planner.optimizer.per_axis_limits=true");
  EXPECT_TRUE(o.planner.optimizer.per_axis_limits);
  EXPECT_THROW(apply_override(&o, "planner.optimizer.check_dt=0.2"), LoadError);
  EXPECT_THROW(apply_override(&c, "novalue"), LoadError);
  // A rejected override leaves the config untouched, so the next one is judged on its own.
  const AppConfig before = c;
  EXPECT_THROW(apply_override(&c, "reactive.pt.prescribed_time_s=-1"), LoadError);
  EXPECT_EQ(c, before);
  apply_override(&c, "reactive.pt.k_delta=0.02");
  EXPECT_EQ(c.reactive.pt.k_delta, 0.02);
}

// The controller choice is an enumerated key spelled ptc|clf in files, --set and output.
TEST(AppConfig, ControllerChoiceLoadsSavesAndOverrides) {
  EXPECT_EQ(AppConfig{}.reactive.controller, ReactiveController::kPtc);
  AppConfig c = parse_app_config("reactive:\n  controller: clf\n", "c.yaml");
  EXPECT_EQ(c.reactive.controller, ReactiveController::kClf);
  EXPECT_NE(app_config_to_yaml(c).find("controller: clf"), std::string::npos);
  EXPECT_EQ(parse_app_config(app_config_to_yaml(c), "saved.yaml"), c);
  expect_error("reactive:\n  controller: pid\n", 2, "reactive.controller", "expected ptc or clf, got 'pid'");
  apply_override(&c, "reactive.controller=ptc");
  EXPECT_EQ(c.reactive.controller, ReactiveController::kPtc);
  try {
    apply_override(&c, "reactive.controller=lqr");
    FAIL() << "expected a LoadError";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.key(), "reactive.controller");
    EXPECT_NE(e.reason().find("got 'lqr'"), std::string::npos) << e.what();
  }
  expect_error("reactive:\n  delta_hysteresis: 2.0\n", 2, "reactive.delta_hysteresis", "[0, pi/2]");
}

}  // namespace
}  // namespace ptnav::app
