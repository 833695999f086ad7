// Layer 1: the URDF reader. Fields and defaults, real robots, locale independence, and a
// corpus of bad files, each with the exact line and message it must produce.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <clocale>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <locale>
#include <sstream>

#include "casadyn/urdf/urdf.hpp"

namespace fs = std::filesystem;
using namespace casadyn::urdf;

namespace {

const fs::path kSource = CASADYN_SOURCE_DIR;
const fs::path kCorpus = kSource / "tests" / "urdf" / "corpus";

const char* kTwoLinks = R"(<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="%TYPE%">
    <parent link="a"/>
    <child link="b"/>
    %BODY%
  </joint>
</robot>
)";

// A two-link robot whose joint has the given type and inner elements.
std::string two_links(const std::string& type, const std::string& body = "") {
  std::string text = kTwoLinks;
  text.replace(text.find("%TYPE%"), 6, type);
  text.replace(text.find("%BODY%"), 6, body);
  return text;
}

// The first line of a corpus file: `<!-- expect: LINE: MESSAGE -->`.
struct Expectation {
  int line = -1;
  std::string message;
};

Expectation expectation_of(const fs::path& path) {
  std::ifstream stream(path);
  std::string first;
  std::getline(stream, first);
  const std::string head = "<!-- expect: ", tail = " -->";
  Expectation expected;
  const std::size_t colon = first.find(": ", head.size());
  if (first.rfind(head, 0) != 0 || colon == std::string::npos ||
      first.size() < colon + 2 + tail.size() ||
      first.compare(first.size() - tail.size(), tail.size(), tail) != 0) {
    return expected;
  }
  const std::string line = first.substr(head.size(), colon - head.size());
  if (line.empty() || line.find_first_not_of("0123456789") != std::string::npos) return expected;
  expected.line = std::stoi(line);
  expected.message = first.substr(colon + 2, first.size() - tail.size() - colon - 2);
  return expected;
}

std::vector<fs::path> corpus(const std::string& folder) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kCorpus / folder)) {
    if (entry.path().extension() == ".urdf") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

Diagnostic error_of(const std::string& text, const ReadOptions& options = {}) {
  try {
    read_string(text, options, "t.urdf");
  } catch (const ParseError& error) {
    return error.diagnostic();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

}  // namespace

// --- The bad corpus: every file fails at its expected line with its exact message. ---

TEST(UrdfCorpus, EveryBadFileFailsWithItsLineAndMessage) {
  const std::vector<fs::path> files = corpus("bad");
  ASSERT_GE(files.size(), 30u);
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.filename().string());
    const Expectation expected = expectation_of(path);
    ASSERT_GE(expected.line, 0) << "first line is not <!-- expect: LINE: MESSAGE -->";
    try {
      read_file(path.string());
      ADD_FAILURE() << "loaded without error";
    } catch (const ParseError& error) {
      const Diagnostic& d = error.diagnostic();
      EXPECT_EQ(d.file, path.string());
      EXPECT_EQ(d.line, expected.line);
      EXPECT_EQ(d.message, expected.message);
      EXPECT_FALSE(d.element.empty());
      const std::string where =
          path.string() + (expected.line > 0 ? ":" + std::to_string(expected.line) : "");
      EXPECT_EQ(std::string(error.what()), where + ": error: " + expected.message);
    }
  }
}

TEST(UrdfCorpus, EveryWarnFileWarnsAndFailsWhenStrict) {
  const std::vector<fs::path> files = corpus("warn");
  ASSERT_GE(files.size(), 2u);
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.filename().string());
    const Expectation expected = expectation_of(path);
    ASSERT_GE(expected.line, 0);
    const Robot robot = read_file(path.string());
    ASSERT_EQ(robot.warnings.size(), 1u);
    EXPECT_EQ(robot.warnings[0].line, expected.line);
    EXPECT_EQ(robot.warnings[0].message, expected.message);
    EXPECT_EQ(
        robot.warnings[0].format("warning"),
        path.string() + ":" + std::to_string(expected.line) + ": warning: " + expected.message);
    try {
      read_file(path.string(), ReadOptions{true});
      ADD_FAILURE() << "strict mode loaded it";
    } catch (const ParseError& error) {
      EXPECT_EQ(error.diagnostic().line, expected.line);
      EXPECT_EQ(error.diagnostic().message, expected.message);
    }
  }
}

// --- Fields and defaults. ---

TEST(UrdfFields, EveryFieldIsRead) {
  const Robot robot = read_string(R"(<robot name="arm">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="base">
    <visual><geometry><mesh filename="package://arm/base.stl"/></geometry></visual>
    <inertial>
      <origin xyz="0.1 -0.2 3e-1" rpy="0.5 -1.25 2"/>
      <mass value="4.5"/>
      <inertia ixx="2" ixy="-0.1" ixz="0.05" iyy="3" iyz="0.2" izz="4"/>
    </inertial>
    <collision><geometry><box size="1 1 1"/></geometry></collision>
  </link>
  <link name="upper"/>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0.5" rpy="0 1.5707963 0"/>
    <parent link="base"/>
    <child link="upper"/>
    <axis xyz="0 0 2"/>
    <limit lower="-3.14" upper="3.14" effort="150" velocity="3.15"/>
    <dynamics damping="0.7" friction="1.25"/>
  </joint>
  <gazebo reference="base"/>
  <transmission name="t"><type>x</type></transmission>
</robot>
)");
  EXPECT_EQ(robot.name, "arm");
  EXPECT_EQ(robot.file, "<string>");
  EXPECT_EQ(robot.root, "base");
  EXPECT_TRUE(robot.warnings.empty());
  ASSERT_EQ(robot.links.size(), 2u);
  const Link& base = robot.links[0];
  EXPECT_EQ(base.name, "base");
  EXPECT_EQ(base.line, 3);
  ASSERT_TRUE(base.inertial);
  const Inertial& in = *base.inertial;
  EXPECT_EQ(in.origin.xyz, (Vec3{0.1, -0.2, 0.3}));
  EXPECT_EQ(in.origin.rpy, (Vec3{0.5, -1.25, 2}));
  EXPECT_EQ(in.mass, 4.5);
  EXPECT_EQ(in.ixx, 2);
  EXPECT_EQ(in.ixy, -0.1);
  EXPECT_EQ(in.ixz, 0.05);
  EXPECT_EQ(in.iyy, 3);
  EXPECT_EQ(in.iyz, 0.2);
  EXPECT_EQ(in.izz, 4);
  EXPECT_FALSE(robot.links[1].inertial);

  ASSERT_EQ(robot.joints.size(), 1u);
  const Joint& j = robot.joints[0];
  EXPECT_EQ(j.name, "shoulder");
  EXPECT_EQ(j.type, JointType::revolute);
  EXPECT_EQ(j.parent, "base");
  EXPECT_EQ(j.child, "upper");
  EXPECT_EQ(j.line, 13);
  EXPECT_EQ(j.origin.xyz, (Vec3{0, 0, 0.5}));
  EXPECT_EQ(j.origin.rpy, (Vec3{0, 1.5707963, 0}));
  EXPECT_EQ(j.axis, (Vec3{0, 0, 1}));
  EXPECT_EQ(j.limit.lower, -3.14);
  EXPECT_EQ(j.limit.upper, 3.14);
  EXPECT_EQ(j.limit.effort, 150);
  EXPECT_EQ(j.limit.velocity, 3.15);
  EXPECT_EQ(j.damping, 0.7);
  EXPECT_EQ(j.friction, 1.25);
  EXPECT_FALSE(j.mimic);
}

TEST(UrdfFields, Defaults) {
  const Robot robot = read_string(R"(<robot name="r">
  <link name="a"><inertial><mass value="2"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"/>
  <joint name="j" type="continuous"><parent link="a"/><child link="b"/>
    <dynamics/></joint>
</robot>)");
  const Inertial& in = *robot.links[0].inertial;
  EXPECT_EQ(in.origin.xyz, (Vec3{0, 0, 0}));
  EXPECT_EQ(in.origin.rpy, (Vec3{0, 0, 0}));
  const Joint& j = robot.joints[0];
  EXPECT_EQ(j.origin.xyz, (Vec3{0, 0, 0}));
  EXPECT_EQ(j.origin.rpy, (Vec3{0, 0, 0}));
  EXPECT_EQ(j.axis, (Vec3{1, 0, 0}));
  EXPECT_FALSE(j.limit.lower || j.limit.upper || j.limit.effort || j.limit.velocity);
  EXPECT_EQ(j.damping, 0);
  EXPECT_EQ(j.friction, 0);
}

TEST(UrdfFields, AllSixJointTypes) {
  for (JointType type : {JointType::revolute, JointType::continuous, JointType::prismatic,
                         JointType::fixed, JointType::floating, JointType::planar}) {
    const std::string name = to_string(type);
    SCOPED_TRACE(name);
    const Robot robot =
        read_string(two_links(name, R"(<limit effort="1" velocity="2"/><axis xyz="0 1 0"/>)"));
    EXPECT_EQ(robot.joints[0].type, type);
    EXPECT_EQ(robot.joints[0].axis, (Vec3{0, 1, 0}));
  }
}

TEST(UrdfFields, LimitLowerUpperOptionalAndOtherTypesNeedNoLimit) {
  const Robot robot = read_string(two_links("prismatic", R"(<limit effort="5" velocity="1"/>)"));
  EXPECT_FALSE(robot.joints[0].limit.lower);
  EXPECT_FALSE(robot.joints[0].limit.upper);
  EXPECT_EQ(robot.joints[0].limit.effort, 5);
  for (const char* type : {"continuous", "fixed", "floating", "planar"}) {
    EXPECT_NO_THROW(read_string(two_links(type))) << type;
    // read as written: that type, no limit, no warning
    const Robot r = read_string(two_links(type));
    EXPECT_EQ(std::string(to_string(r.joints[0].type)), type);
    EXPECT_FALSE(r.joints[0].limit.lower || r.joints[0].limit.upper || r.joints[0].limit.effort ||
                 r.joints[0].limit.velocity)
        << type;
    EXPECT_TRUE(r.warnings.empty()) << type;
  }
  const Robot partial = read_string(two_links("continuous", R"(<limit velocity="2"/>)"));
  EXPECT_EQ(partial.joints[0].limit.velocity, 2);
  EXPECT_FALSE(partial.joints[0].limit.effort);
}

TEST(UrdfFields, AxisIsNormalised) {
  const Robot robot = read_string(two_links("continuous", R"(<axis xyz="3 0 -4"/>)"));
  EXPECT_DOUBLE_EQ(robot.joints[0].axis[0], 0.6);
  EXPECT_DOUBLE_EQ(robot.joints[0].axis[1], 0);
  EXPECT_DOUBLE_EQ(robot.joints[0].axis[2], -0.8);
}

TEST(UrdfFields, ZeroAxisOnFixedJointIsIgnored) {
  const Robot robot = read_string(two_links("fixed", R"(<axis xyz="0 0 0"/>)"));
  EXPECT_EQ(robot.joints[0].axis, (Vec3{1, 0, 0}));
}

TEST(UrdfFields, MimicIsRecordedWithAWarning) {
  const Robot robot = read_string(R"(<robot name="r">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
  <joint name="j2" type="continuous"><parent link="b"/><child link="c"/>
    <mimic joint="j1" multiplier="-2" offset="0.5"/></joint>
</robot>)");
  ASSERT_TRUE(robot.joints[1].mimic);
  EXPECT_EQ(robot.joints[1].mimic->joint, "j1");
  EXPECT_EQ(robot.joints[1].mimic->multiplier, -2);
  EXPECT_EQ(robot.joints[1].mimic->offset, 0.5);
  EXPECT_EQ(robot.joints[1].mimic->line, 5);
  ASSERT_EQ(robot.warnings.size(), 1u);
  EXPECT_EQ(robot.warnings[0].message,
            "joint 'j2' mimics 'j1': mimic is recorded but the joints stay independent");
  EXPECT_EQ(robot.warnings[0].file, "<string>");
  const Robot defaults = read_string(R"(<robot name="r">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
  <joint name="j2" type="continuous"><parent link="b"/><child link="c"/>
    <mimic joint="j1"/></joint>
</robot>)");
  EXPECT_EQ(defaults.joints[1].mimic->multiplier, 1);
  EXPECT_EQ(defaults.joints[1].mimic->offset, 0);
}

TEST(UrdfFields, RootIsTheLinkThatIsNoJointsChild) {
  const Robot robot = read_string(R"(<robot name="r">
  <link name="tip"/><link name="mid"/><link name="base"/>
  <joint name="j2" type="fixed"><parent link="mid"/><child link="tip"/></joint>
  <joint name="j1" type="fixed"><parent link="base"/><child link="mid"/></joint>
</robot>)");
  EXPECT_EQ(robot.root, "base");
  EXPECT_EQ(read_string(R"(<robot name="r"><link name="only"/></robot>)").root, "only");
}

TEST(UrdfFields, NumberSyntax) {
  const Robot robot = read_string(R"(<robot name="r"><link name="a"><inertial>
    <origin xyz="  +1.5e0	-.25
    2. " rpy="-0 1E-3 0.0"/>
    <mass value=" 7 "/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>)");
  const Inertial& in = *robot.links[0].inertial;
  EXPECT_EQ(in.origin.xyz, (Vec3{1.5, -0.25, 2}));
  EXPECT_EQ(in.origin.rpy, (Vec3{0, 0.001, 0}));
  EXPECT_EQ(in.mass, 7);
  for (const char* bad : {"1e-400", "0x10", "1.0.0", "--1", "+-1", "1 2", "infinity", "1e", "e5"}) {
    const std::string text = std::string(R"(<robot name="r"><link name="a"><inertial>
    <mass value=")") + bad + R"("/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>)";
    const Diagnostic d = error_of(text);
    EXPECT_EQ(d.line, 2) << bad;
    EXPECT_EQ(d.element, "<mass>") << bad;
    EXPECT_NE(d.message.find(std::string("'") + bad + "'"), std::string::npos) << d.message;
  }
}

// Oddities seen in real robot files load without errors or warnings.
TEST(UrdfFields, HarmlessOdditiesLoadSilently) {
  const Robot robot = read_string(R"(<robot name="r">
  <link name="a"><inertial><mass value="0.3"/>
    <inertia ixx="0.001" ixy="-5.4e-20" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="b"><inertial><mass value="0"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="c"><inertial><mass value="1"/>
    <inertia ixx="0.5" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="0"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>
    <axis xyz="0 0 0.99999"/><limit lower="0" upper="0" effort="0" velocity="0"/></joint>
  <joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint>
</robot>)");
  EXPECT_TRUE(robot.warnings.empty());
  EXPECT_EQ(robot.links[0].inertial->ixy, -5.4e-20);
  EXPECT_DOUBLE_EQ(robot.joints[0].axis[2], 1);
  // A rod on the edge of the triangle inequality, within the tolerance.
  const char* edge = R"(<robot name="r"><link name="a"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="2.0000000001"/></inertial></link>
    </robot>)";
  EXPECT_NO_THROW(read_string(edge, ReadOptions{true}));
  const Robot edge_robot = read_string(edge, ReadOptions{true});  // kept as written
  EXPECT_EQ(edge_robot.links[0].inertial->izz, 2.0000000001);
  EXPECT_EQ(edge_robot.links[0].inertial->ixx, 1);
  // A thin rod turned 45 degrees about z: principal moments 0, 0.5, 0.5 exactly on the edge.
  const char* rod = R"(<robot name="r"><link name="a"><inertial><mass value="1"/>
    <inertia ixx="0.25" ixy="-0.25" ixz="0" iyy="0.25" iyz="0" izz="0.5"/></inertial></link>
    </robot>)";
  EXPECT_NO_THROW(read_string(rod, ReadOptions{true}));
  const Robot rod_robot = read_string(rod, ReadOptions{true});  // kept as written
  EXPECT_EQ(rod_robot.links[0].inertial->ixy, -0.25);
  EXPECT_EQ(rod_robot.links[0].inertial->izz, 0.5);
}

// --- Errors that the corpus files cannot show. ---

TEST(UrdfErrors, FilesThatCannotBeRead) {
  const std::string missing = (kCorpus / "no_such_file.urdf").string();
  try {
    read_file(missing);
    FAIL();
  } catch (const ParseError& error) {
    EXPECT_EQ(error.diagnostic().line, 0);
    EXPECT_EQ(std::string(error.what()), missing + ": error: file not found");
  }
  try {
    read_file(kCorpus.string());
    FAIL();
  } catch (const ParseError& error) {
    EXPECT_EQ(std::string(error.what()),
              kCorpus.string() + ": error: is a directory, not a URDF file");
  }
  if (geteuid() != 0) {
    const fs::path locked = fs::temp_directory_path() / "casadyn_test_urdf_locked.urdf";
    std::ofstream(locked) << "<robot name=\"r\"><link name=\"a\"/></robot>";
    fs::permissions(locked, fs::perms::none);
    EXPECT_THROW(read_file(locked.string()), ParseError);
    fs::remove(locked);
  }
}

TEST(UrdfErrors, EmptyTextIsMalformedXml) {
  const Diagnostic d = error_of("");
  EXPECT_EQ(d.line, 0);
  EXPECT_EQ(d.message, "malformed XML: the document is empty (XML_ERROR_EMPTY_DOCUMENT)");
  EXPECT_EQ(d.format("error"), "t.urdf: error: " + d.message);
}

TEST(UrdfErrors, ErrorsWinOverWarningsInStrictMode) {
  // A bad inertia (a warning) comes before a missing link (an error): the error is thrown.
  const Diagnostic d = error_of(R"(<robot name="r">
  <link name="a"><inertial><mass value="1"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="5"/></inertial></link>
  <joint name="j" type="fixed"><parent link="a"/><child link="z"/></joint>
</robot>)",
                                ReadOptions{true});
  EXPECT_EQ(d.message, "joint 'j': child link 'z' does not exist");
}

TEST(UrdfErrors, ManyRootsAreNamedUpToTen) {
  std::string text = "<robot name=\"r\">\n";
  for (int i = 0; i < 13; ++i) text += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  text += "</robot>\n";
  const Diagnostic d = error_of(text);
  EXPECT_EQ(d.line, 3);
  EXPECT_EQ(d.message,
            "link 'l1': is a second root; 13 links are no joint's child ('l0', 'l1', 'l2', "
            "'l3', 'l4', 'l5', 'l6', 'l7', 'l8', 'l9' and 3 more), a URDF tree has exactly one");
}

// --- Scale: long chains load without recursion, in linear time. ---

std::string chain(int n, bool close_loop) {
  std::string text = "<robot name=\"chain\">\n";
  for (int i = 0; i <= n; ++i) text += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  for (int i = 0; i < n; ++i) {
    text += "<joint name=\"j" + std::to_string(i) + "\" type=\"continuous\"><parent link=\"l" +
            std::to_string(i) + "\"/><child link=\"l" + std::to_string(i + 1) +
            "\"/><axis xyz=\"0 0 1\"/></joint>\n";
  }
  if (close_loop) {
    text += "<joint name=\"back\" type=\"fixed\"><parent link=\"l" + std::to_string(n) +
            "\"/><child link=\"l0\"/></joint>\n";
  }
  return text + "</robot>\n";
}

TEST(UrdfScale, TwentyThousandLinkChain) {
  const Robot robot = read_string(chain(20000, false));
  EXPECT_EQ(robot.links.size(), 20001u);
  EXPECT_EQ(robot.joints.size(), 20000u);
  EXPECT_EQ(robot.root, "l0");
}

TEST(UrdfScale, TwentyThousandLinkCycle) {
  const Diagnostic d = error_of(chain(20000, true));
  EXPECT_EQ(d.line, 20003);
  EXPECT_EQ(d.message.rfind("joint 'j0': joints form a cycle: 'j0' -> 'j1' -> ", 0), 0u)
      << d.message;
  EXPECT_NE(d.message.find("'j9' -> ... -> 'j0'"), std::string::npos) << d.message;
}

// --- Locale: numbers parse the same under a decimal-comma locale. ---

class UrdfLocale : public ::testing::Test {
 protected:
  void TearDown() override {
    std::setlocale(LC_ALL, "C");
    std::locale::global(std::locale::classic());
  }
  static void expect_same_numbers() {
    const Robot robot = read_string(
        two_links("revolute", R"(<origin xyz="0.5 -1.25 1e-3"/><limit lower="-1.5" upper="2.75"
        effort="1.5" velocity="0.125"/><dynamics damping="0.25"/>)"));
    const Joint& j = robot.joints[0];
    EXPECT_EQ(j.origin.xyz, (Vec3{0.5, -1.25, 0.001}));
    EXPECT_EQ(j.limit.lower, -1.5);
    EXPECT_EQ(j.limit.upper, 2.75);
    EXPECT_EQ(j.limit.effort, 1.5);
    EXPECT_EQ(j.limit.velocity, 0.125);
    EXPECT_EQ(j.damping, 0.25);
    const Diagnostic comma = error_of(two_links("fixed", R"(<origin xyz="1,5 0 0"/>)"));
    EXPECT_EQ(comma.message, "joint 'j' <origin>: attribute 'xyz': '1,5' is not a number");
    const Diagnostic negative = error_of(R"(<robot name="r"><link name="a"><inertial>
      <mass value="-2.5"/></inertial></link></robot>)");
    EXPECT_EQ(negative.message, "link 'a' <inertial> <mass>: mass must not be negative (-2.5)");
  }
};

struct CommaDecimal : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST_F(UrdfLocale, CLocaleWithDecimalComma) {
  const char* found = nullptr;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8", "ru_RU.UTF-8",
                           "es_ES.UTF-8", "it_IT.UTF-8", "nl_NL.UTF-8"}) {
    if (std::setlocale(LC_ALL, name) != nullptr) {
      found = name;
      break;
    }
  }
  if (found == nullptr) {
    GTEST_SKIP() << "no decimal-comma C locale installed (locale -a); the C++ locale test "
                    "below still runs";
  }
  ASSERT_EQ(std::string(std::localeconv()->decimal_point), ",") << found;
  ASSERT_EQ(std::strtod("0.5", nullptr), 0.0) << "strtod would misread 0.5 here";
  expect_same_numbers();
}

TEST_F(UrdfLocale, CppGlobalLocaleWithDecimalComma) {
  std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
  std::ostringstream probe;
  probe << 0.5;
  ASSERT_EQ(probe.str(), "0,5");
  expect_same_numbers();
}

// --- Real robots. ---

void expect_loads(const fs::path& path, std::size_t links, std::size_t joints,
                  const std::string& root) {
  SCOPED_TRACE(path.string());
  const Robot robot = read_file(path.string());
  EXPECT_EQ(robot.links.size(), links);
  EXPECT_EQ(robot.joints.size(), joints);
  EXPECT_EQ(robot.root, root);
  EXPECT_FALSE(robot.name.empty());
  for (const Joint& joint : robot.joints) {
    const Vec3& a = joint.axis;
    EXPECT_NEAR(a[0] * a[0] + a[1] * a[1] + a[2] * a[2], 1, 1e-12) << joint.name;
  }
}

TEST(UrdfRobots, PaperRobots) {
  const fs::path dir = kSource / "models" / "paper";
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".urdf") continue;
    SCOPED_TRACE(entry.path().string());
    const Robot robot = read_file(entry.path().string());
    EXPECT_EQ(robot.links.size(), robot.joints.size() + 1);
    EXPECT_TRUE(robot.warnings.empty());
  }
  for (int n = 1; n <= 60; ++n) {
    const fs::path path = dir / "sweep" / (std::to_string(n) + "dof.urdf");
    ASSERT_TRUE(fs::exists(path)) << path;
    SCOPED_TRACE(path.string());
    const Robot robot = read_file(path.string());
    EXPECT_EQ(robot.links.size(), robot.joints.size() + 1);
  }
}

TEST(UrdfRobots, ExampleRobotData) {
  const fs::path dir = CASADYN_ROBOT_DATA;  // CMake's, cmake/CasadynPeers.cmake
  struct Case {
    const char* path;
    std::size_t links, joints, warnings;
    const char* root;
  };
  const Case cases[] = {
      // Counts from Python's xml.etree on the same files. Warnings: one per mimic, and
      // ANYmal B's dummy base inertia (every entry 1e-6: principal moments 0, 0, 3e-6).
      {"ur_description/urdf/ur5_robot.urdf", 11, 10, 0, "world"},
      {"panda_description/urdf/panda.urdf", 13, 12, 1, "panda_link0"},
      {"talos_data/robots/talos_reduced.urdf", 60, 59, 12, "base_link"},
      {"baxter_description/urdf/baxter.urdf", 57, 56, 2, "base"},
      {"solo_description/robots/solo12.urdf", 17, 16, 0, "base_link"},
      {"anymal_b_simple_description/robots/anymal.urdf", 23, 22, 1, "base"},
  };
  for (const Case& c : cases) {
    const fs::path path = dir / c.path;
    if (!fs::exists(path)) {
      GTEST_SKIP() << path << " is absent: run ./setup.sh to install example-robot-data";
    }
    SCOPED_TRACE(path.string());
    const Robot robot = read_file(path.string());
    EXPECT_EQ(robot.root, c.root);
    EXPECT_EQ(robot.links.size(), c.links);
    EXPECT_EQ(robot.joints.size(), c.joints);
    EXPECT_EQ(robot.warnings.size(), c.warnings);
    for (const Diagnostic& warning : robot.warnings) {
      const bool expected = warning.message.find("mimic is recorded") != std::string::npos ||
                            warning.message.find(
                                "link 'base' <inertial> <inertia>: inertia breaks the "
                                "triangle inequality") == 0;
      EXPECT_TRUE(expected) << warning.format("warning");
    }
  }
}
