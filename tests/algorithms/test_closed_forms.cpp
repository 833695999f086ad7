// Closed-form cases (URDF-AND-TESTS.md): the planar double pendulum's M, C, g, and the
// single-link and chain accelerations, to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "casadyn/algorithms/algorithms.hpp"
#include "test_support.hpp"

namespace casadyn {
namespace {

constexpr double kTol = 1e-12;
const Vec3<double> kGravityY{0.0, -9.81, 0.0};

// Two z-revolute links in the xy plane, angles from +x, gravity -y.
struct Pendulum {
  double m1 = 1.3, m2 = 0.7, l1 = 0.9, lc1 = 0.4, lc2 = 0.35, I1 = 0.05, I2 = 0.03;
  std::string urdf() const {
    std::ostringstream s;
    s.precision(17);
    s << "<robot name='pendulum'><link name='base'/>"
      << "<joint name='j1' type='continuous'><parent link='base'/><child link='l1'/><axis xyz='0 0 "
         "1'/></joint>"
      << "<link name='l1'><inertial><origin xyz='" << lc1 << " 0 0'/><mass value='" << m1
      << "'/><inertia ixx='0.01' ixy='0' ixz='0' iyy='0.01' iyz='0' izz='" << I1
      << "'/></inertial></link>"
      << "<joint name='j2' type='continuous'><parent link='l1'/><child link='l2'/><origin xyz='"
      << l1 << " 0 0'/><axis xyz='0 0 1'/></joint>"
      << "<link name='l2'><inertial><origin xyz='" << lc2 << " 0 0'/><mass value='" << m2
      << "'/><inertia ixx='0.01' ixy='0' ixz='0' iyy='0.01' iyz='0' izz='" << I2
      << "'/></inertial></link>"
      << "</robot>";
    return s.str();
  }
};

Model pendulum_model(const Pendulum& p) {
  ModelOptions options;
  options.gravity = kGravityY;
  return Model::from_urdf(urdf::read_string(p.urdf()), options);
}

TEST(ClosedForm, DoublePendulumMassCoriolisGravity) {
  const Pendulum p;
  const Model model = pendulum_model(p);
  Data<double> data(model);
  const double g = 9.81;
  for (const auto& [q1, q2, v1, v2] :
       {std::array<double, 4>{0.3, -0.7, 1.1, -0.4}, std::array<double, 4>{-2.0, 1.4, -0.3, 2.2},
        std::array<double, 4>{0.0, 0.0, 0.0, 0.0}}) {
    const std::vector<double> q{q1, q2}, v{v1, v2};
    const double c2 = std::cos(q2);
    const double M11 = p.I1 + p.I2 + p.m1 * p.lc1 * p.lc1 +
                       p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + 2 * p.l1 * p.lc2 * c2);
    const double M12 = p.I2 + p.m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2);
    const double M22 = p.I2 + p.m2 * p.lc2 * p.lc2;
    const std::vector<double>& M = crba(model, data, q);
    EXPECT_NEAR(M[0], M11, kTol);
    EXPECT_NEAR(M[2], M12, kTol);
    EXPECT_NEAR(M[1], M12, kTol);
    EXPECT_NEAR(M[3], M22, kTol);

    const double h = -p.m2 * p.l1 * p.lc2 * std::sin(q2);
    const double C[2][2] = {{h * v2, h * (v1 + v2)}, {-h * v1, 0}};
    const std::vector<double>& Cm = coriolis_matrix(model, data, q, v);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) EXPECT_NEAR(Cm[c * 2 + r], C[r][c], kTol) << r << "," << c;
    const std::vector<double>& cv = coriolis(model, data, q, v);
    EXPECT_NEAR(cv[0], C[0][0] * v1 + C[0][1] * v2, kTol);
    EXPECT_NEAR(cv[1], C[1][0] * v1 + C[1][1] * v2, kTol);

    const double g1 =
        (p.m1 * p.lc1 + p.m2 * p.l1) * g * std::cos(q1) + p.m2 * p.lc2 * g * std::cos(q1 + q2);
    const double g2 = p.m2 * p.lc2 * g * std::cos(q1 + q2);
    const std::vector<double>& gv = gravity(model, data, q);
    EXPECT_NEAR(gv[0], g1, kTol);
    EXPECT_NEAR(gv[1], g2, kTol);
  }
}

std::vector<double> accelerations_at_rest(const std::string& file, bool crba_path) {
  ModelOptions options;
  options.gravity = kGravityY;
  const Model model = Model::from_file(test::source_path("tests/models/" + file), options);
  Data<double> data(model);
  const std::vector<double> zero(model.nv, 0.0);
  return crba_path ? forward_dynamics_crba(model, data, zero, zero, zero)
                   : aba(model, data, zero, zero, zero);
}

TEST(ClosedForm, SingleLinkAndChainsAtRest) {
  const struct {
    const char* file;
    std::vector<double> qdd;
  } cases[] = {
      {"single_link.urdf", {-4.905}},
      {"single_link_offset.urdf", {-2.3544}},
      {"double_chain.urdf", {-5.886, 3.924}},
      {"triple_chain.urdf", {-6.03692307692308, 3.77307692307692, 1.50923076923077}},
  };
  for (const auto& c : cases) {
    for (bool crba_path : {false, true}) {
      const std::vector<double> qdd = accelerations_at_rest(c.file, crba_path);
      ASSERT_EQ(qdd.size(), c.qdd.size());
      // the reference values are printed with 15 significant digits
      for (std::size_t i = 0; i < qdd.size(); ++i)
        EXPECT_NEAR(qdd[i], c.qdd[i], 1e-13 + 1e-14 * std::abs(c.qdd[i]))
            << c.file << (crba_path ? " (CRBA)" : " (ABA)") << " dof " << i;
    }
  }
}

TEST(ClosedForm, FreeBodyFallsWithGravity) {
  const std::string urdf =
      "<robot name='brick'><link name='b'><inertial><origin xyz='0.1 0.2 0.3' rpy='0.3 0.2 0.1'/>"
      "<mass value='2'/><inertia ixx='0.1' ixy='0.01' ixz='0' iyy='0.2' iyz='0' "
      "izz='0.3'/></inertial></link></robot>";
  ModelOptions options;
  options.floating_base = true;
  const Model model = Model::from_urdf(urdf::read_string(urdf), options);
  Data<double> data(model);
  test::Sampler sampler(model, 7);
  const std::vector<double> q = sampler.q(), zero(6, 0.0);
  const std::vector<double> a = aba(model, data, q, zero, zero);
  // The body's COM accelerates at g; a is the body-frame acceleration at the body origin,
  // so with zero velocity R a_lin = g and the angular part is 0.
  const Transform<double> X = data.X_parent_body[0];  // the root body in the world
  const Vec3<double> a_world = X.R * Vec3<double>{a[0], a[1], a[2]};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a_world[k], model.gravity[k], kTol);
    EXPECT_NEAR(a[3 + k], 0.0, kTol);
  }
}

}  // namespace
}  // namespace casadyn
