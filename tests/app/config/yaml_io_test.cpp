// Tests app/config/yaml_io.hpp: duplicate keys, unknown keys before missing ones with the nearest
// valid key suggested, and error texts without made-up line numbers.
#include "app/config/yaml_io.hpp"

#include <gtest/gtest.h>

namespace ptnav::app {
namespace {

// Reads {center (required), size (required), yaw} from `text` as the box reader does.
void read_box(const std::string& text) {
  MapReader r(load_yaml_string(text, "b.yaml"), "b.yaml", "box");
  Eigen::Vector3d center, size;
  double yaw = 0;
  r.read("center", &center, true);
  r.read("size", &size, true);
  r.read("yaw", &yaw);
  r.finish();
}

LoadError error_of(const std::string& text) {
  try {
    read_box(text);
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a LoadError for: " << text;
  return LoadError("", 0, "", "");
}

TEST(MapReader, DuplicateKeyIsAnErrorNamingBothLines) {
  const LoadError e = error_of("center: [0, 0, 0]\nsize: [1, 1, 1]\ncenter: [5, 5, 5]\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "box.center");
  EXPECT_NE(e.reason().find("duplicate key (first given on line 1)"), std::string::npos) << e.what();
}

TEST(MapReader, UnknownKeyIsReportedBeforeTheMissingOneWithTheNearestKey) {
  // `centre:` for `center:` must say what is wrong with the line the user wrote.
  const LoadError e = error_of("centre: [0, 0, 0]\nsize: [1, 1, 1]\n");
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.key(), "box.centre");
  EXPECT_EQ(e.reason(), "unknown key (did you mean `center`?)");
}

TEST(MapReader, MissingKeyStillReportedWhenNothingElseIsWrong) {
  const LoadError e = error_of("size: [1, 1, 1]\n");
  EXPECT_EQ(e.key(), "box.center");
  EXPECT_EQ(e.reason(), "missing");
}

TEST(MapReader, NonScalarKeyIsAClearError) {
  const LoadError e = error_of("[1, 2]: 3\n");
  EXPECT_NE(e.reason().find("plain names"), std::string::npos) << e.what();
}

TEST(LoadError, NoLineMeansNoLineInTheText) {
  EXPECT_STREQ(LoadError("x.yaml", 0, "", "no such file").what(), "x.yaml: no such file");
  EXPECT_STREQ(LoadError("--set", 0, "a.b", "unknown key").what(), "--set: a.b: unknown key");
  EXPECT_STREQ(LoadError("x.yaml", 4, "a", "missing").what(), "x.yaml:4: a: missing");
}

TEST(NearestName, SuggestsTyposOnly) {
  EXPECT_EQ(nearest_name("centre", {"center", "size", "yaw"}), "center");
  EXPECT_EQ(nearest_name("obstacle", {"name", "obstacles", "goals"}), "obstacles");
  EXPECT_EQ(nearest_name("indor", {"bridge", "grassland", "indoor"}), "indoor");
  EXPECT_EQ(nearest_name("reactive.pt.kr", {"reactive.pt.k_r", "reactive.pt.m"}), "reactive.pt.k_r");
  EXPECT_EQ(nearest_name("colour", {"center", "size", "yaw"}), "");  // nothing close: no guess
  EXPECT_EQ(nearest_name("yaw", {"yaw"}), "");                       // the key itself is no suggestion
  EXPECT_EQ(did_you_mean("sizes", {"size"}), " (did you mean `size`?)");
}

}  // namespace
}  // namespace ptnav::app
