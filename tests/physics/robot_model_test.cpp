// Tests physics/robot_model.hpp: the A1 URDF's tree, masses and limits; errors for malformed URDFs
// and missing meshes name the file and the field.
#include "physics/robot_model.hpp"

#include <gtest/gtest.h>

#include "physics/input_error.hpp"

namespace ptnav::physics {
namespace {

TEST(RobotModel, TheA1HasTwelveRevoluteJointsWithItsPublishedLimits) {
  const RobotModel m = load_robot_model("assets/a1/a1.urdf");
  EXPECT_EQ(m.links[0].name, "trunk");
  EXPECT_EQ(m.links.size(), 17u);
  int revolute = 0;
  for (const RobotJoint& j : m.joints) {
    if (j.type != RobotJoint::Type::kRevolute) continue;
    ++revolute;
    EXPECT_EQ(j.effort, 33.5) << j.name;
    EXPECT_EQ(j.velocity, 21.0) << j.name;
  }
  EXPECT_EQ(revolute, 12);
  EXPECT_NEAR(m.total_mass(), 12.776, 1e-9);  // parameter set A (assets/a1/README.md)
  const RobotJoint& calf = m.joints[static_cast<std::size_t>(m.find_joint("RL_calf_joint"))];
  EXPECT_NEAR(calf.lower, -2.696534, 1e-9);
  EXPECT_NEAR(calf.upper, -0.916298, 1e-9);
  const RobotLink& hip = m.links[static_cast<std::size_t>(m.find_link("FR_hip"))];
  EXPECT_NEAR(hip.com.y(), -0.001622, 1e-12) << "right legs mirror the COM";
}

TEST(RobotModel, MalformedUrdfNamesTheFile) {
  try {
    (void)parse_robot_model("<robot name='x'><link name='a'>", "bad.urdf", ".");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.urdf");
    EXPECT_NE(std::string(e.what()).find("malformed URDF"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, RevoluteJointWithoutLimitNamesTheJoint) {
  const std::string xml =
      "<robot name='x'><link name='a'/><link name='b'/>"
      "<joint name='j1' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 1 0'/></joint></robot>";
  try {
    (void)parse_robot_model(xml, "nolimit.urdf", ".");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "nolimit.urdf");
    EXPECT_NE(std::string(e.what()).find("j1"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, MissingMeshNamesTheMeshAndTheField) {
  const std::string xml =
      "<robot name='x'><link name='a'><visual><geometry><mesh filename='meshes/gone.stl'/></geometry></visual></link></robot>";
  try {
    (void)parse_robot_model(xml, "r.urdf", "/tmp/ptnav_nowhere");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/tmp/ptnav_nowhere/meshes/gone.stl");
    EXPECT_NE(e.field().find("r.urdf: link[a].visual[0].mesh"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, MissingUrdfFile) {
  EXPECT_THROW((void)load_robot_model("/tmp/ptnav_no_such.urdf"), InputError);
}

}  // namespace
}  // namespace ptnav::physics
