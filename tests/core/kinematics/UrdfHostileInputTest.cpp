// Hostile URDF files: each is refused with one error naming the file and the problem.
#include <gtest/gtest.h>

#include <fstream>

#include "TestData.hpp"
#include "kinematics/UrdfLoader.hpp"

namespace weldcell::kinematics {
namespace {

struct Hostile {
  const char* name;
  std::string content;
  const char* expected;
};

std::string robot(const std::string& jointExtra, const std::string& limit = R"(lower="-1" upper="1" velocity="2" effort="0")",
                  const std::string& linkExtra = "") {
  return R"(<robot name="r"><link name="base"/><link name="a">)" + linkExtra +
         R"(</link><joint name="j1" type="revolute"><parent link="base"/><child link="a"/>)" + jointExtra +
         R"(<axis xyz="0 0 1"/><limit )" + limit + "/></joint></robot>";
}

std::string deep(int levels) {
  std::string s = "<robot name=\"r\">";
  for (int i = 0; i < levels; ++i) s += "<x>";
  for (int i = 0; i < levels; ++i) s += "</x>";
  return s + "</robot>";
}

class UrdfHostileInput : public ::testing::TestWithParam<Hostile> {};

TEST_P(UrdfHostileInput, IsOneClearErrorNamingTheFile) {
  test::TempDir dir;
  const auto path = dir / GetParam().name;
  std::ofstream(path, std::ios::binary) << GetParam().content;
  UrdfLoadOptions o;
  o.readDescription = false;
  const auto r = loadUrdf(path, o);
  ASSERT_FALSE(r.ok()) << GetParam().name << " was accepted";
  const std::string& m = r.error().message;
  EXPECT_EQ(m.rfind(path.string() + ": ", 0), 0u) << m;
  EXPECT_NE(m.find(GetParam().expected), std::string::npos) << m;
}

INSTANTIATE_TEST_SUITE_P(
    UrdfLoader, UrdfHostileInput,
    ::testing::Values(
        Hostile{"empty.urdf", "", "empty file (0 bytes), not a URDF"},
        Hostile{"blank.urdf", "  \n\t\n", "empty URDF"},
        Hostile{"binary.urdf", std::string("<robot\0\x01\x02", 9), "binary data"},
        // found by fuzz_urdf (2026-12-24): a file ending inside a UTF-8 sequence made tinyxml 2.6
        // read past its buffer (heap-buffer-overflow in TiXmlBase::ReadName)
        Hostile{"ends-in-utf8.urdf", "<robot name=\"r\"><link name=\"a\xdf\"\xdf", "byte 29 starts no UTF-8 character"},
        Hostile{"latin1.urdf", "<robot name=\"r\xe9\"/>", "not a URDF in UTF-8: byte 14 starts no UTF-8 character"},
        Hostile{"truncated.urdf", robot("").substr(0, 80), "malformed URDF"},
        Hostile{"deep.urdf", deep(5000), "nested 5001 deep"},
        Hostile{"overflow.urdf", robot(R"(<origin xyz="1e400 0 0"/>)"), "malformed URDF"},
        Hostile{"absurd-origin.urdf", robot(R"(<origin xyz="1e7 0 0"/>)"), "joint 'j1' origin has a value that is not finite or absurd"},
        Hostile{"absurd-limit.urdf", robot("", R"(lower="-1" upper="1" velocity="1e300" effort="0")"),
                "joint 'j1' limit velocity"},
        Hostile{"absurd-box.urdf", robot("", R"(lower="-1" upper="1" velocity="2" effort="0")",
                                         R"(<collision><geometry><box size="1 1e5 1"/></geometry></collision>)"),
                "link 'a' collision box size"},
        Hostile{"absurd-visual.urdf", robot("", R"(lower="-1" upper="1" velocity="2" effort="0")",
                                            R"(<visual><origin xyz="0 0 -3e8"/><geometry><sphere radius="1"/></geometry></visual>)"),
                "link 'a' visual origin"},
        Hostile{"not-xml.urdf", "{\"robot\": 1}", "malformed URDF"},
        // found by fuzz_urdf: urdfdom leaked the whole model on a loop of joints
        Hostile{"loop.urdf",
                R"(<robot name="r"><link name="base"/><link name="a"/><link name="b"/>)"
                R"(<joint name="j1" type="fixed"><parent link="base"/><child link="a"/></joint>)"
                R"(<joint name="j2" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)",
                "link 'a' is the child of two joints"},
        Hostile{"cycle.urdf",
                R"(<robot name="r"><link name="a"/><link name="b"/><link name="c"/>)"
                R"(<joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>)"
                R"(<joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint>)"
                R"(<joint name="j3" type="fixed"><parent link="c"/><child link="a"/></joint></robot>)",
                "the joints form a loop through link"},
        Hostile{"self.urdf",
                R"(<robot name="r"><link name="a"/><joint name="j1" type="fixed"><parent link="a"/><child link="a"/></joint></robot>)",
                "joint 'j1' connects link 'a' to itself"}),
    [](const auto& param) {
      std::string n = param.param.name;
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

TEST(UrdfHostileInputTest, MissingFilesAndFoldersNameThePath) {
  test::TempDir dir;
  auto r = loadUrdf(dir / "absent.urdf");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, Error::Code::NotFound);
  std::filesystem::create_directories(dir / "folder.urdf");
  r = loadUrdf(dir / "folder.urdf");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("is a directory"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace weldcell::kinematics
