// URDF loading: the bundled robot, the real ROS-Industrial URDFs, and every bad input.
#include <gtest/gtest.h>

#include <fstream>

#include "KinematicsTestUtil.hpp"
#include "common/Units.hpp"
#include "geometry/MeshIO.hpp"
#include "kinematics/UrdfLoader.hpp"

namespace weldcell::kinematics {
namespace {

using units::degToRad;
namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string twoLinkUrdf(const std::string& extraLink1 = "", const std::string& extraJoints = "") {
  return R"(<robot name="two">
  <link name="base"/>
  <link name="a">)" + extraLink1 + R"(</link>
  <link name="b"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="2" effort="0"/></joint>
  <joint name="j2" type="prismatic"><parent link="a"/><child link="b"/><origin xyz="1 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" velocity="0.1" effort="0"/></joint>)" + extraJoints + "</robot>";
}

TEST(UrdfLoader, BundledRobotHasTheSpecifiedJoints) {
  const RobotModel& m = test::bundledRobot();
  ASSERT_EQ(m.dof(), 6);
  EXPECT_EQ(m.name, "abb_irb2600");
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.tipLink)].name, "tool0");
  EXPECT_EQ(m.links.front().name, "base_link");
  const double lo[] = {-180, -95, -180, -400, -120, -400}, hi[] = {180, 155, 75, 400, 120, 400};
  const double vel[] = {175, 175, 175, 360, 360, 360}, acc[] = {10, 10, 10, 25, 25, 25};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(m.limits(i).lower, degToRad(lo[i]), 1e-12) << i;
    EXPECT_NEAR(m.limits(i).upper, degToRad(hi[i]), 1e-12) << i;
    EXPECT_NEAR(m.limits(i).velocity, degToRad(vel[i]), 1e-12) << i;
    EXPECT_DOUBLE_EQ(m.limits(i).acceleration, acc[i]) << i;  // from abb_irb2600.robot.json
  }
  for (int l = 0; l < m.tipLink; ++l) {
    const Link& link = m.links[static_cast<std::size_t>(l)];
    ASSERT_EQ(link.visuals.size(), 1u) << link.name;
    ASSERT_TRUE(link.visuals[0].mesh) << link.name;
    EXPECT_GT(link.visuals[0].mesh->triangleCount(), 10u);
    EXPECT_GT(link.visuals[0].mesh->signedVolume(), 0.0) << link.name << ": triangles must face outwards";
    ASSERT_FALSE(link.collisions.empty()) << link.name;
    for (const Shape& s : link.collisions) EXPECT_NE(s.type, Shape::Type::Mesh) << link.name;  // primitives only
  }
  ASSERT_TRUE(m.opw.has_value());
}

TEST(UrdfLoader, FromStringKeepsFixedJointsPrimitivesAndScale) {
  test::TempDir dir;
  auto box = geometry::loadMesh(test::sourceDir() / "resources/robots/abb_irb2600/meshes/visual/link_6.stl");
  ASSERT_TRUE(box) << box.error().message;
  const std::string geometry = R"(
    <visual><origin xyz="0 0 0.5"/><geometry><box size="1 2 3"/></geometry><material name="m"><color rgba="1 0 0 1"/></material></visual>
    <visual><geometry><mesh filename="m.stl" scale="2 2 2"/></geometry></visual>
    <collision><geometry><cylinder radius="0.1" length="0.4"/></geometry></collision>
    <collision><geometry><sphere radius="0.3"/></geometry></collision>)";
  fs::copy_file(test::sourceDir() / "resources/robots/abb_irb2600/meshes/visual/link_6.stl", dir / "m.stl");
  auto r = loadUrdfFromString(twoLinkUrdf(geometry, R"(<link name="tool"/><joint name="jt" type="fixed"><parent link="b"/>
      <child link="tool"/><origin xyz="0 0 0.25"/></joint><link name="side"/><joint name="js" type="fixed">
      <parent link="a"/><child link="side"/><origin xyz="0 1 0"/></joint>)"),
                              {}, dir.path());
  ASSERT_TRUE(r) << r.error().message;
  const RobotModel& m = *r;
  EXPECT_EQ(m.dof(), 2);
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.tipLink)].name, "tool");
  EXPECT_EQ(m.joints.back().type, Joint::Type::Fixed);
  const Link& a = m.links[1];
  ASSERT_EQ(a.visuals.size(), 2u);
  EXPECT_EQ(a.visuals[0].type, Shape::Type::Box);
  EXPECT_EQ(a.visuals[0].size, Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(a.visuals[0].rgba[0], 1.0);
  EXPECT_DOUBLE_EQ(a.visuals[0].T_link_shape.translation().z(), 0.5);
  ASSERT_TRUE(a.visuals[1].mesh);
  EXPECT_NEAR(a.visuals[1].mesh->bounds().sizes().maxCoeff(), 2.0 * box->bounds().sizes().maxCoeff(), 1e-6);
  ASSERT_EQ(a.collisions.size(), 2u);  // visual and collision kept apart
  EXPECT_EQ(a.collisions[0].type, Shape::Type::Cylinder);
  EXPECT_EQ(a.collisions[1].type, Shape::Type::Sphere);
  // the extra link 'side' hangs off chain link 'a'
  const int side = m.linkIndex("side");
  ASSERT_GT(side, m.tipLink);
  JointVector q(2);
  q << 0.5, 0.2;
  EXPECT_TRUE(forwardKinematics(m, q, side).translation().isApprox(Eigen::Vector3d(-std::sin(0.5), std::cos(0.5), 0), 1e-12));
  EXPECT_TRUE(forwardKinematics(m, q).translation().isApprox(Eigen::Vector3d(1.2 * std::cos(0.5), 1.2 * std::sin(0.5), 0.25), 1e-12));
}

TEST(UrdfLoader, ResolvesPackageUrisThroughSearchPathsAndTheUrdfTree) {
  test::TempDir dir;
  fs::create_directories(dir / "ws/my_pkg/meshes");
  fs::copy_file(test::sourceDir() / "resources/robots/abb_irb2600/meshes/visual/link_6.stl", dir / "ws/my_pkg/meshes/m.stl");
  const std::string urdf = twoLinkUrdf(R"(<visual><geometry><mesh filename="package://my_pkg/meshes/m.stl"/></geometry></visual>)");
  write(dir / "elsewhere/robot.urdf", urdf);
  auto missing = loadUrdf(dir / "elsewhere/robot.urdf");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("robot.urdf"), std::string::npos) << missing.error().message;
  EXPECT_NE(missing.error().message.find("package 'my_pkg'"), std::string::npos) << missing.error().message;
  UrdfLoadOptions o;
  o.packagePaths = {dir / "ws"};
  auto found = loadUrdf(dir / "elsewhere/robot.urdf", o);
  ASSERT_TRUE(found) << found.error().message;
  EXPECT_TRUE(found->links[1].visuals[0].mesh);
  // inside the package itself: found by walking up from the URDF's folder
  write(dir / "ws/my_pkg/urdf/robot.urdf", urdf);
  auto walked = loadUrdf(dir / "ws/my_pkg/urdf/robot.urdf");
  ASSERT_TRUE(walked) << walked.error().message;
  EXPECT_EQ(fs::canonical(walked->links[1].visuals[0].meshPath), fs::canonical(dir / "ws/my_pkg/meshes/m.stl"));
}

struct BadCase {
  const char* name;
  std::string urdf;
  std::vector<std::string> expected;  // fragments of the error message
  std::string base, tip;
};

TEST(UrdfLoader, BadInputGivesOneClearError) {
  test::TempDir dir;
  write(dir / "garbage.stl", "this is not a mesh at all");
  const std::vector<BadCase> cases = {
      {"malformed", "<robot name='x'><link name='a'>", {"malformed URDF"}, "", ""},
      {"not xml", "hello", {"malformed URDF"}, "", ""},
      {"missing mesh", twoLinkUrdf(R"(<visual><geometry><mesh filename="nope.stl"/></geometry></visual>)"),
       {"link 'a'", "nope.stl", "not found"}, "", ""},
      {"unreadable mesh", twoLinkUrdf(R"(<collision><geometry><mesh filename="garbage.stl"/></geometry></collision>)"),
       {"link 'a' collision mesh", "garbage.stl"}, "", ""},
      {"tip not found", twoLinkUrdf(), {"tip link 'flange' not found", "links: a, b, base"}, "", "flange"},
      {"base not found", twoLinkUrdf(), {"base link 'floor' not found"}, "floor", ""},
      {"no chain", twoLinkUrdf(), {"no chain from base link 'b' to tip link 'a'"}, "b", "a"},
      {"mimic", twoLinkUrdf("", R"(<link name="c"/><joint name="jm" type="revolute"><parent link="b"/><child link="c"/>
          <axis xyz="0 0 1"/><limit lower="-1" upper="1" velocity="1" effort="0"/><mimic joint="j1" multiplier="2"/></joint>)"),
       {"joint 'jm' mimics joint 'j1'", "mimic joints are not supported"}, "", ""},
      {"ambiguous tip", twoLinkUrdf("", R"(<link name="c"/><joint name="jc" type="prismatic"><parent link="a"/><child link="c"/>
          <axis xyz="0 1 0"/><limit lower="0" upper="1" velocity="1" effort="0"/></joint>)"),
       {"ambiguous", "'b'", "'c'"}, "", ""},
  };
  for (const auto& c : cases) {
    write(dir / "bad.urdf", c.urdf);
    UrdfLoadOptions o;
    o.baseLink = c.base;
    o.tipLink = c.tip;
    auto r = loadUrdf(dir / "bad.urdf", o);
    ASSERT_FALSE(r) << c.name;
    const std::string& msg = r.error().message;
    EXPECT_EQ(msg.rfind((dir / "bad.urdf").string(), 0), 0u) << c.name << ": " << msg;  // names the file first
    for (const auto& e : c.expected) EXPECT_NE(msg.find(e), std::string::npos) << c.name << ": '" << e << "' not in: " << msg;
  }
  auto none = loadUrdf(dir / "absent.urdf");
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().code, Error::Code::NotFound);
  EXPECT_NE(none.error().message.find("absent.urdf"), std::string::npos);
}

TEST(UrdfLoader, MissingMeshIsOnlyAWarningWithoutMeshLoading) {
  UrdfLoadOptions o;
  o.loadMeshes = false;
  auto r = loadUrdfFromString(twoLinkUrdf(R"(<visual><geometry><mesh filename="nope.stl"/></geometry></visual>)"), o, "/tmp");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_FALSE(r->links[1].visuals[0].mesh);
}

TEST(UrdfLoader, RealRosIndustrialRobotsLoadWithTheirMeshes) {
  WELDCELL_REQUIRE_SHARED_DATA();
  for (const auto& path : {test::irb2400Urdf(), test::kr16Urdf()}) {
    if (!fs::exists(path)) GTEST_SKIP() << path << " absent";
    auto r = loadUrdf(path);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_EQ(r->dof(), 6);
    EXPECT_EQ(r->links[static_cast<std::size_t>(r->tipLink)].name, "tool0");
    EXPECT_GE(r->linkIndex("base"), 0);  // rigidly attached extra
    for (int l = 0; l < r->tipLink; ++l) {
      const Link& link = r->links[static_cast<std::size_t>(l)];
      ASSERT_FALSE(link.visuals.empty()) << link.name;
      ASSERT_TRUE(link.visuals[0].mesh) << link.name;
      ASSERT_TRUE(link.collisions[0].mesh) << link.name;
      EXPECT_EQ(link.visuals[0].meshPath.extension(), ".dae");
      EXPECT_EQ(link.collisions[0].meshPath.extension(), ".stl");
    }
    // explicit package path works as well
    UrdfLoadOptions o;
    o.packagePaths = {path.parent_path().parent_path().parent_path()};
    o.loadMeshes = false;
    EXPECT_TRUE(loadUrdf(path, o));
  }
}

TEST(UrdfLoader, ColladaVisualsCoincideWithStlCollisionMeshes) {
  WELDCELL_REQUIRE_SHARED_DATA();
  if (!fs::exists(test::irb2400Urdf())) GTEST_SKIP();
  auto r = loadUrdf(test::irb2400Urdf());
  ASSERT_TRUE(r) << r.error().message;
  for (int l = 0; l < r->tipLink; ++l) {
    const Link& link = r->links[static_cast<std::size_t>(l)];
    const auto v = link.visuals[0].mesh->bounds(), c = link.collisions[0].mesh->bounds();
    const double scale = c.sizes().maxCoeff();
    EXPECT_LT((v.center() - c.center()).norm(), 0.15 * scale + 0.01) << link.name;
    EXPECT_LT((v.sizes() - c.sizes()).cwiseAbs().maxCoeff(), 0.25 * scale + 0.01) << link.name;
  }
}

}  // namespace
}  // namespace weldcell::kinematics
