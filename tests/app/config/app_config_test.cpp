// Tests app/config/app_config.hpp: defaults are the paper's, strict loading, overrides, round trip.
#include "app/config/app_config.hpp"

#include <algorithm>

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
  expect_error("nav:\n  stuck_time_s: -5\n", 2, "nav.stuck_time_s", "must be in [0, 3600] s");
  expect_error("nav:\n  stuck_collisions: 0\n", 2, "nav.stuck_collisions", "must be >= 1");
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

namespace ptnav::app {
namespace {

LoadError override_error(const std::string& assignment) {
  AppConfig c;
  try {
    apply_override(&c, assignment);
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a LoadError for --set " << assignment;
  return LoadError("", 0, "", "");
}

// Every --set error reads "--set: KEY: reason": no line numbers (there is no file), whichever
// check fails (unknown key, a bad value, a range).
TEST(AppConfig, SetErrorsNameTheKeyAndNeverALine) {
  for (const std::string& a : {std::string("reactive.pt.k_r=abc"), std::string("reactive.pt.k_r=-1"),
                               std::string("reactive.pt.nope=1"), std::string("reactive.pt.k_r="),
                               std::string("reactive.pt.k_r=[1, 2"), std::string("reactive.controller=pct")}) {
    const LoadError e = override_error(a);
    EXPECT_EQ(e.file(), "--set") << a;
    EXPECT_EQ(e.line(), 0) << a << ": " << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("--set: ", 0), 0u) << e.what();
  }
  EXPECT_EQ(override_error("reactive.pt.k_r=abc").key(), "reactive.pt.k_r");
  EXPECT_EQ(override_error("reactive.pt.k_r=").reason(), "missing");
}

TEST(AppConfig, UnknownKeysSuggestTheNearestOne) {
  EXPECT_EQ(override_error("reactive.pt.kr=0.1").reason(), "unknown key (did you mean `reactive.pt.k_r`?)");
  EXPECT_NE(override_error("reactive.controller=pct").reason().find("did you mean `ptc`?"), std::string::npos);
  try {
    (void)parse_app_config("reactive:\n  pt:\n    kr: 1\n", "c.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.reason(), "unknown key (did you mean `k_r`?)");
  }
  // A key given twice in the file is an error, not "the first one wins".
  try {
    (void)parse_app_config("reactive:\n  alpha: 1\n  alpha: 2\n", "c.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.reason().find("duplicate key"), std::string::npos) << e.what();
  }
}

TEST(AppConfig, ConfigKeysListEveryField) {
  const std::vector<std::string> keys = config_keys();
  EXPECT_NE(std::find(keys.begin(), keys.end(), "reactive.pt.k_r"), keys.end());
  EXPECT_NE(std::find(keys.begin(), keys.end(), "nav.stop_on_collision"), keys.end());
  EXPECT_GT(keys.size(), 50u);
}

// Issue 17: planner.literal=true sets every paper-literal switch together; false leaves them.
TEST(AppConfig, PaperLiteralSetsEverySwitch) {
  AppConfig c;
  apply_paper_literal(&c);
  EXPECT_EQ(c, AppConfig{});
  apply_override(&c, "planner.literal=true");
  apply_paper_literal(&c);
  EXPECT_DOUBLE_EQ(c.planner.astar.lambda_heu, 1.0);
  EXPECT_FALSE(c.planner.astar.cost_per_duration);
  EXPECT_TRUE(c.planner.astar.obstacle_count);
  EXPECT_TRUE(c.planner.optimizer.waypoint_penalties);
  EXPECT_TRUE(c.planner.optimizer.sv_pairs);
  EXPECT_DOUBLE_EQ(c.planner.optimizer.weight_energy, 0.0);
  EXPECT_FALSE(c.narrow_terrain.heading_hold);
  EXPECT_DOUBLE_EQ(c.narrow_terrain.look_ahead, 1.0);
  EXPECT_DOUBLE_EQ(c.narrow_terrain.steer_gain, 0.0);
  EXPECT_DOUBLE_EQ(c.narrow_terrain.line_up, 0.0);  // no staging target (an addition)
  EXPECT_FALSE(c.planner.optimizer.corridor_clearance);
  EXPECT_FALSE(c.planner.optimizer.guide_tube);  // an addition to (13)
  EXPECT_DOUBLE_EQ(c.reactive.lag_compensation_s, 0.0);  // the law's output as it is
  EXPECT_DOUBLE_EQ(c.kinematic.lag_compensation_s, 0.0);
  EXPECT_TRUE(c.local_target.renew_at_T);                 // each target held to its T
  EXPECT_FALSE(c.local_target.hold_plan_clock);
  EXPECT_DOUBLE_EQ(c.local_target.retime_deviation, 0.0);
  const std::vector<std::string> keys = config_keys();
  for (const char* k : {"planner.literal", "planner.astar.cost_per_duration", "planner.astar.obstacle_count",
                        "planner.optimizer.waypoint_penalties", "planner.optimizer.sv_pairs", "narrow_terrain.heading_hold",
                        "narrow_terrain.steer_gain", "narrow_terrain.line_up", "planner.optimizer.corridor_clearance",
                        "planner.optimizer.guide_tube", "sim.lidar.threads", "reactive.lag_compensation_s",
                        "local_target.renew_at_T", "local_target.hold_plan_clock", "local_target.retime_deviation"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
}

}  // namespace
}  // namespace ptnav::app
