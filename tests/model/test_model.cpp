// The model's conventions (joint order, merged frames, floating base) and its checks
// (singular forward dynamics), and that the numeric path allocates nothing per call.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "casadyn/algorithms/algorithms.hpp"
#include "test_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Not inlined: GCC would otherwise see a pointer from operator new reach free() in the
// callers' code and warn (-Wmismatched-new-delete, with -O2 and the sanitizers); the pairs
// below are malloc/free throughout.
[[gnu::noinline]] void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow forms too (std::stable_sort's buffer): a replaced delete must never free what
// another allocator's new made (AddressSanitizer reports the mismatch).
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(size ? size : 1);
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace casadyn {
namespace {

const char* kLink =
    "<link name='%s'><inertial><mass value='1'/><inertia ixx='0.1' ixy='0' ixz='0' iyy='0.1' "
    "iyz='0' izz='0.1'/></inertial></link>";

std::string link(const std::string& name) {
  std::string s = kLink;
  return s.replace(s.find("%s"), 2, name);
}
std::string joint(const std::string& name, const std::string& type, const std::string& parent,
                  const std::string& child, const std::string& extra = "") {
  return "<joint name='" + name + "' type='" + type + "'><parent link='" + parent +
         "'/><child link='" + child + "'/>" + extra + "</joint>";
}

TEST(Model, DepthFirstOrderMergedFramesAndLayout) {
  const std::string urdf =
      "<robot name='tree'>" + link("base") + link("a") + link("b") + link("a_tip") + link("c") +
      joint("ja", "continuous", "base", "a") + joint("jb", "continuous", "base", "b") +
      joint("jtip", "fixed", "a", "a_tip", "<origin xyz='0 0 0.5'/>") +
      joint("jc", "prismatic", "a_tip", "c", "<limit effort='1' velocity='1'/>") + "</robot>";
  const Model model = Model::from_urdf(urdf::read_string(urdf));
  ASSERT_EQ(model.nb(), 3);
  // depth first: a, then c below a (through the merged a_tip), then b
  EXPECT_EQ(model.bodies[0].joint.name, "ja");
  EXPECT_EQ(model.bodies[1].joint.name, "jc");
  EXPECT_EQ(model.bodies[1].parent, 0);
  EXPECT_EQ(model.bodies[2].joint.name, "jb");
  EXPECT_DOUBLE_EQ(model.bodies[0].mass, 2.0);  // a and the merged a_tip
  const Frame& tip = model.frames[model.frame_index("a_tip")];
  EXPECT_EQ(tip.body, 0);
  EXPECT_DOUBLE_EQ(tip.X_body_frame.p[2], 0.5);
  EXPECT_EQ(model.frames[model.frame_index("base")].body, -1);
  EXPECT_EQ(model.leaf_links(), (std::vector<std::string>{"b", "c"}));

  ModelOptions floating;
  floating.floating_base = true;
  const Model fb = Model::from_urdf(urdf::read_string(urdf), floating);
  EXPECT_EQ(fb.bodies[0].joint.name, "root_joint");
  EXPECT_EQ(fb.nq, 7 + 3);
  EXPECT_EQ(fb.nv, 6 + 3);
  EXPECT_EQ(fb.bodies[1].joint.idx_q, 7);
  EXPECT_DOUBLE_EQ(fb.bodies[0].mass, 1.0);  // the root link's inertia counts
}

// --lock: the locked joint is a fixed joint at origin * X_J(value); its child merges into the
// parent body (closed form: a quarter turn about z moves the child's offset x onto y).
TEST(Model, LockedJointsBecomeFixedAtTheirValue) {
  const std::string urdf =
      "<robot name='tree'>" + link("base") + link("a") + link("b") + link("c") +
      joint("ja", "continuous", "base", "a") +
      joint("jb", "revolute", "a", "b",
            "<origin xyz='0 0 1'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' "
            "velocity='1'/>") +
      joint("jc", "prismatic", "b", "c",
            "<origin xyz='0.5 0 0'/><limit lower='0' upper='0.1' effort='1' velocity='1'/>") +
      "</robot>";
  ModelOptions options;
  options.lock = parse_lock_list("jb=1.5707963267948966,jc=0.25");
  const Model model = Model::from_urdf(urdf::read_string(urdf), options);
  ASSERT_EQ(model.nb(), 1);
  EXPECT_EQ(model.nv, 1);
  EXPECT_DOUBLE_EQ(model.bodies[0].mass, 3.0);  // a, b and c in one body
  const Frame& c = model.frames[model.frame_index("c")];
  EXPECT_EQ(c.body, 0);
  // c = Tz(1) Rz(pi/2) Tx(0.5) Tx(0.25): at (0, 0.75, 1) in a's frame
  EXPECT_NEAR(c.X_body_frame.p[0], 0.0, 1e-15);
  EXPECT_NEAR(c.X_body_frame.p[1], 0.75, 1e-15);
  EXPECT_NEAR(c.X_body_frame.p[2], 1.0, 1e-15);
  EXPECT_NEAR(c.X_body_frame.R(1, 0), 1.0, 1e-15);
  ASSERT_EQ(model.locked.size(), 2u);
  EXPECT_EQ(model.locked[1].joint, "jc");
  // jb at pi/2 is outside [-1, 1], jc at 0.25 outside [0, 0.1]: one warning each
  EXPECT_EQ(model.warnings.size(), 2u);
  options.strict = true;
  EXPECT_THROW(Model::from_urdf(urdf::read_string(urdf), options), urdf::ParseError);

  auto refused = [&urdf](const std::string& list) {
    ModelOptions o;
    o.lock = parse_lock_list(list);
    return Model::from_urdf(urdf::read_string(urdf), o);
  };
  EXPECT_THROW(refused("jz=0"), ModelOptionError);
  EXPECT_THROW(refused("ja=0,ja=1"), ModelOptionError);
  EXPECT_THROW(parse_lock_list("ja"), ModelOptionError);
  EXPECT_THROW(parse_lock_list("ja=1,"), ModelOptionError);
  EXPECT_THROW(parse_lock_list("ja=1e999"), ModelOptionError);
  EXPECT_TRUE(parse_lock_list("").empty());
  EXPECT_EQ(refused("ja=7").nv, 2);  // continuous: any angle, no warning
  EXPECT_TRUE(refused("ja=7").warnings.empty());
}

// --mimic: q, v hold the independent joints; the mimic map follows chains; cycles and fixed
// targets are errors at the <mimic> (the values: tests/peers/test_pinocchio_mimic.py).
TEST(Model, MimicJointsLeaveQAndV) {
  const std::string limit = "<limit lower='-1' upper='1' effort='1' velocity='1'/>";
  auto urdf = [&](const std::string& mimic_b, const std::string& mimic_c, const char* c_type) {
    return "<robot name='m'>" + link("base") + link("a") + link("b") + link("c") +
           joint("ja", "revolute", "base", "a", limit) +
           joint("jb", "revolute", "a", "b", limit + mimic_b) +
           joint("jc", c_type, "a", "c", limit + mimic_c) + "</robot>";
  };
  ModelOptions options;
  options.mimic = true;
  const Model chain = Model::from_urdf(
      urdf::read_string(urdf("<mimic joint='jc' multiplier='2' offset='0.5'/>",
                             "<mimic joint='ja' multiplier='3' offset='0.1'/>", "revolute")),
      options);
  EXPECT_EQ(chain.nq, 1);
  EXPECT_EQ(chain.nb(), 3);
  ASSERT_TRUE(chain.mimic);
  ASSERT_EQ(chain.mimic->joints.size(), 2u);
  const MimicJoint& b = chain.mimic->joints[0];  // q_b = 2 (3 q_a + 0.1) + 0.5
  EXPECT_EQ(b.joint, "jb");
  EXPECT_EQ(b.target, "ja");
  EXPECT_DOUBLE_EQ(b.multiplier, 6.0);
  EXPECT_DOUBLE_EQ(b.offset, 0.7);
  EXPECT_EQ(chain.mimic->full->nq, 3);
  EXPECT_TRUE(chain.warnings.empty());  // the reader's "stay independent" warnings dropped
  EXPECT_THROW(Model::from_urdf(urdf::read_string(
                                    urdf("<mimic joint='jc'/>", "<mimic joint='jb'/>", "revolute")),
                                options),
               urdf::ParseError);  // a cycle
  EXPECT_THROW(
      Model::from_urdf(urdf::read_string(urdf("<mimic joint='jc'/>", "", "fixed")), options),
      urdf::ParseError);         // a fixed target
  options.lock = {{"ja", 0.2}};  // a locked target locks its mimic joints: nothing moves
  EXPECT_EQ(Model::from_urdf(
                urdf::read_string(urdf("<mimic joint='jc'/>", "<mimic joint='ja'/>", "revolute")),
                options)
                .nv,
            0);
  options.lock = {{"jb", 0.2}};
  EXPECT_THROW(
      Model::from_urdf(urdf::read_string(urdf("<mimic joint='ja'/>", "", "revolute")), options),
      ModelOptionError);
}

TEST(Model, SingularForwardDynamicsNamesTheJoint) {
  // a massless leaf
  const std::string massless = "<robot name='r'>" + link("base") + "<link name='tip'/>" +
                               joint("j", "continuous", "base", "tip") + "</robot>";
  const Model m1 = Model::from_urdf(urdf::read_string(massless));
  ASSERT_EQ(m1.singular_joints().size(), 1u);
  Data<double> d1(m1);
  const std::vector<double> z(1, 0.0);
  try {
    aba(m1, d1, z, z, z);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'j'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Model::from_urdf(urdf::read_string(massless),
                                ModelOptions{false, Vec3<double>{0, 0, -9.81}, true, {}}),
               urdf::ParseError);
  // a point mass on a revolute axis
  const std::string point =
      "<robot name='r'>" + link("base") +
      "<link name='p'><inertial><origin xyz='0 0 0.3'/><mass value='1'/><inertia ixx='0' "
      "ixy='0' ixz='0' iyy='0' iyz='0' izz='0'/></inertial></link>" +
      joint("jz", "continuous", "base", "p", "<axis xyz='0 0 1'/>") + "</robot>";
  const Model m2 = Model::from_urdf(urdf::read_string(point));
  ASSERT_EQ(m2.singular_joints().size(), 1u);
  EXPECT_NE(m2.singular_joints()[0].find("point mass"), std::string::npos);
  // the same point mass off the axis is fine
  const std::string off =
      point.substr(0, point.find("<axis")) + "<axis xyz='1 0 0'/></joint></robot>";
  EXPECT_TRUE(Model::from_urdf(urdf::read_string(off)).singular_joints().empty());
}

TEST(Model, NumericAbaReportsANonPositivePivot) {
  // an unphysical (negative) inertia is only a warning when read, and makes d < 0
  const std::string urdf =
      "<robot name='r'>" + link("base") +
      "<link name='n'><inertial><mass value='1'/><inertia ixx='-1' ixy='0' ixz='0' iyy='-1' "
      "iyz='0' izz='-1'/></inertial></link>" +
      joint("jn", "continuous", "base", "n", "<axis xyz='0 0 1'/>") + link("c") +
      joint("jc", "continuous", "n", "c") + "</robot>";
  const Model model = Model::from_urdf(urdf::read_string(urdf));
  EXPECT_FALSE(model.warnings.empty());
  EXPECT_TRUE(model.singular_joints().empty());  // not structural: it depends on the numbers
  Data<double> data(model);
  const std::vector<double> z(2, 0.0);
  EXPECT_THROW(aba(model, data, z, z, z), NumericError);
  EXPECT_THROW(forward_dynamics_crba(model, data, z, z, z), NumericError);
}

TEST(Model, NumericPathAllocatesNothingPerCall) {
  ModelOptions options;
  options.floating_base = true;
  const Model model =
      Model::from_file(test::source_path("tests/models/mixed_joints.urdf"), options);
  Data<double> data(model);
  test::Sampler s(model, 42);
  const std::vector<double> q = s.q(), v = s.v(), a = s.a(), f = s.vector(6 * model.nb());
  // warm up: the first crba, forward_dynamics_crba, coriolis_matrix and rnea_derivatives size
  // the dense M, its factor, C and dtau/dq, dtau/dv
  rnea(model, data, q, v, a, &f);
  crba(model, data, q);
  forward_dynamics_crba(model, data, q, v, a);
  coriolis_matrix(model, data, q, v);
  rnea_derivatives(model, data, q, v, a, &f);
  const long before = g_allocations.load();
  for (int n = 0; n < 10; ++n) {
    rnea(model, data, q, v, a, &f);
    aba(model, data, q, v, a, &f);
    crba(model, data, q);
    forward_dynamics_crba(model, data, q, v, a);
    coriolis(model, data, q, v);
    gravity(model, data, q);
    coriolis_matrix(model, data, q, v);
    kinetic_energy(model, data, q, v);
    potential_energy(model, data, q);
    center_of_mass(model, data, q);
    frame_jacobian(model, data, q, 3, JacobianFrame::world);
    integrate(model, data, q, v);
    difference(model, data, q, q);
    rnea_derivatives(model, data, q, v, a, &f);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace casadyn
