// The identities of URDF-AND-TESTS.md on every test robot, 50 seeded random samples each.
#include <gtest/gtest.h>

#include <cmath>

#include "casadyn/algorithms/algorithms.hpp"
#include "test_support.hpp"

namespace casadyn {
namespace {

constexpr int kSamples = 50;

class Identities : public ::testing::TestWithParam<test::RobotCase> {
 protected:
  void SetUp() override {
    ModelOptions options;
    options.floating_base = GetParam().floating;
    model_ = std::make_unique<Model>(Model::from_file(GetParam().path, options));
  }
  // |x - y| <= tol (1 + |y|_inf), entrywise
  static void expect_close(const std::vector<double>& x, const std::vector<double>& y, double tol,
                           const std::string& what) {
    ASSERT_EQ(x.size(), y.size()) << what;
    const double bound = tol * (1 + test::max_abs(y));
    EXPECT_LE(test::max_diff(x, y), bound) << what;
  }
  std::unique_ptr<Model> model_;
};

// A dense Cholesky factorisation of the symmetric n x n matrix A (any storage order): true
// where every pivot is positive, i.e. A is positive definite.
bool cholesky_succeeds(std::vector<double> A, int n) {
  for (int j = 0; j < n; ++j) {
    double d = A[j * n + j];
    for (int k = 0; k < j; ++k) d -= A[j * n + k] * A[j * n + k];
    if (!(d > 0)) return false;
    const double l = std::sqrt(d);
    A[j * n + j] = l;
    for (int i = j + 1; i < n; ++i) {
      double x = A[i * n + j];
      for (int k = 0; k < j; ++k) x -= A[i * n + k] * A[j * n + k];
      A[i * n + j] = x / l;
    }
  }
  return true;
}

TEST_P(Identities, MassMatrixIsSymmetricPositiveDefiniteAndEqualsRneaColumns) {
  const Model& model = *model_;
  Data<double> data(model);
  test::Sampler s(model, 42);
  const std::vector<double> zero(model.nv, 0.0);
  for (int n = 0; n < kSamples; ++n) {
    const std::vector<double> q = s.q();
    const std::vector<double> M = crba(model, data, q);
    const std::vector<double> g = rnea(model, data, q, zero, zero);
    for (int i = 0; i < model.nv; ++i) {
      std::vector<double> e(model.nv, 0.0);
      e[i] = 1;
      std::vector<double> column = rnea(model, data, q, zero, e);
      for (int r = 0; r < model.nv; ++r) column[r] -= g[r];
      expect_close(std::vector<double>(M.begin() + i * model.nv, M.begin() + (i + 1) * model.nv),
                   column, 1e-10, "M column " + std::to_string(i));
      for (int j = 0; j < model.nv; ++j) ASSERT_EQ(M[i * model.nv + j], M[j * model.nv + i]);
    }
    // positive definite: the factorisation in forward_dynamics_crba checks every pivot, and
    // (independently) a plain dense Cholesky here has every pivot > 0
    EXPECT_NO_THROW(forward_dynamics_crba(model, data, q, zero, zero));
    EXPECT_TRUE(cholesky_succeeds(M, model.nv)) << "M is not positive definite";
  }
}

TEST_P(Identities, ForwardAndInverseDynamicsInvertEachOther) {
  const Model& model = *model_;
  Data<double> data(model);
  test::Sampler s(model, 42);
  for (int n = 0; n < kSamples; ++n) {
    const std::vector<double> q = s.q(), v = s.v(), a = s.a(), fext = s.vector(6 * model.nb());
    const std::vector<double> tau = rnea(model, data, q, v, a);
    expect_close(aba(model, data, q, v, tau), a, 1e-8, "ABA(RNEA(a))");
    expect_close(forward_dynamics_crba(model, data, q, v, tau), a, 1e-8, "FD_CRBA(RNEA(a))");
    const std::vector<double> a_aba = aba(model, data, q, v, a);
    expect_close(rnea(model, data, q, v, a_aba), a, 1e-9, "RNEA(ABA(tau))");
    expect_close(forward_dynamics_crba(model, data, q, v, a), a_aba, 1e-8, "ABA == CRBA+Cholesky");
    const std::vector<double> tau_f = rnea(model, data, q, v, a, &fext);
    expect_close(aba(model, data, q, v, tau_f, &fext), a, 1e-8, "ABA(RNEA(a, f_ext), f_ext)");
  }
}

TEST_P(Identities, CoriolisMatrixFactorsTheCoriolisVectorAndMdot) {
  const Model& model = *model_;
  Data<double> data(model);
  test::Sampler s(model, 42);
  const double h = 1e-6;
  for (int n = 0; n < kSamples; ++n) {
    const std::vector<double> q = s.q(), v = s.v();
    const std::vector<double> C = coriolis_matrix(model, data, q, v);
    std::vector<double> Cv(model.nv, 0.0);
    for (int c = 0; c < model.nv; ++c)
      for (int r = 0; r < model.nv; ++r) Cv[r] += C[c * model.nv + r] * v[c];
    expect_close(Cv, coriolis(model, data, q, v), 1e-10, "C v = c");
    const std::vector<double> zero(model.nv, 0.0);
    EXPECT_LE(test::max_abs(coriolis(model, data, q, zero)), 0.0) << "c(q, 0) = 0";
    // dM/dt along the motion, by central differences
    const std::vector<double> qd = test::q_rate(model, q, v);
    const std::vector<double> Mp = crba(model, data, test::axpy(q, h, qd));
    const std::vector<double> Mm = crba(model, data, test::axpy(q, -h, qd));
    std::vector<double> Mdot(Mp.size()), CCt(Mp.size());
    for (int r = 0; r < model.nv; ++r)
      for (int c = 0; c < model.nv; ++c) {
        Mdot[c * model.nv + r] = (Mp[c * model.nv + r] - Mm[c * model.nv + r]) / (2 * h);
        CCt[c * model.nv + r] = C[c * model.nv + r] + C[r * model.nv + c];
      }
    expect_close(CCt, Mdot, 1e-6, "C + C^T = dM/dt");
  }
}

TEST_P(Identities, EnergiesMatchTheMassMatrixAndPowerBalance) {
  const Model& model = *model_;
  Data<double> data(model);
  test::Sampler s(model, 42);
  const double h = 1e-6;
  for (int n = 0; n < kSamples; ++n) {
    const std::vector<double> q = s.q(), v = s.v(), tau = s.tau();
    const std::vector<double> M = crba(model, data, q);
    double vMv = 0;
    for (int r = 0; r < model.nv; ++r)
      for (int c = 0; c < model.nv; ++c) vMv += v[r] * M[c * model.nv + r] * v[c];
    const double T = kinetic_energy(model, data, q, v);
    EXPECT_NEAR(T, 0.5 * vMv, 1e-10 * (1 + std::abs(T)));
    // U = -m g . com
    double m = 0;
    for (const Body& b : model.bodies) m += b.mass;
    const Vec3<double> com = center_of_mass(model, data, q);
    EXPECT_NEAR(potential_energy(model, data, q), -m * dot(model.gravity, com), 1e-10 * (1 + m));
    // d/dt (T + U) = v . tau along the motion with a = FD(tau)
    const std::vector<double> a = aba(model, data, q, v, tau);
    const std::vector<double> qd = test::q_rate(model, q, v);
    auto energy = [&](double t) {
      const std::vector<double> qt = test::axpy(q, t, qd), vt = test::axpy(v, t, a);
      return kinetic_energy(model, data, qt, vt) + potential_energy(model, data, qt);
    };
    double power = 0;
    for (int i = 0; i < model.nv; ++i) power += v[i] * tau[i];
    const double dE = (energy(h) - energy(-h)) / (2 * h);
    EXPECT_NEAR(dE, power, 1e-5 * (1 + std::abs(power)));
  }
}

TEST_P(Identities, GravityIsTheGradientOfPotentialEnergy) {
  const Model& model = *model_;
  Data<double> data(model);
  test::Sampler s(model, 42);
  const double h = 1e-6;
  const std::vector<double> zero(model.nv, 0.0);
  for (int n = 0; n < kSamples; ++n) {
    const std::vector<double> q = s.q();
    const std::vector<double> g = gravity(model, data, q);
    // dU/dt along any velocity w is w . g
    const std::vector<double> w = s.v();
    const std::vector<double> qd = test::q_rate(model, q, w);
    const double dU = (potential_energy(model, data, test::axpy(q, h, qd)) -
                       potential_energy(model, data, test::axpy(q, -h, qd))) /
                      (2 * h);
    double wg = 0;
    for (int i = 0; i < model.nv; ++i) wg += w[i] * g[i];
    EXPECT_NEAR(dU, wg, 1e-6 * (1 + std::abs(wg)));
  }
}

TEST_P(Identities, JacobiansGiveFrameVelocities) {
  const Model& model = *model_;
  Data<double> data(model);
  test::Sampler s(model, 42);
  const double h = 1e-6;
  for (int n = 0; n < 10; ++n) {
    const std::vector<double> q = s.q(), v = s.v();
    const std::vector<double> qd = test::q_rate(model, q, v);
    for (std::size_t f = 0; f < model.frames.size(); ++f) {
      const std::vector<double> J = frame_jacobian(model, data, q, int(f), JacobianFrame::world);
      const std::vector<double> Jl = frame_jacobian(model, data, q, int(f), JacobianFrame::local);
      forward_kinematics(model, data, test::axpy(q, h, qd));
      const Transform<double> Xp = frame_pose(model, data, int(f));
      forward_kinematics(model, data, test::axpy(q, -h, qd));
      const Transform<double> Xm = frame_pose(model, data, int(f));
      forward_kinematics(model, data, q);
      const Transform<double> X = frame_pose(model, data, int(f));
      std::vector<double> twist(6, 0.0), expected(6, 0.0), local(6, 0.0);
      for (int c = 0; c < model.nv; ++c)
        for (int r = 0; r < 6; ++r)
          twist[r] += J[6 * c + r] * v[c], local[r] += Jl[6 * c + r] * v[c];
      // linear: dp/dt; angular: the axial vector of dR/dt R^T
      const Mat3<double> dR = (1.0 / (2 * h)) * (Xp.R - Xm.R);
      const Mat3<double> W = dR * X.R.transpose();
      for (int k = 0; k < 3; ++k) expected[k] = (Xp.p[k] - Xm.p[k]) / (2 * h);
      expected[3] = W(2, 1), expected[4] = W(0, 2), expected[5] = W(1, 0);
      expect_close(twist, expected, 1e-6, "J v, frame " + model.frames[f].name);
      const Vec3<double> lin = X.R.transpose_times({twist[0], twist[1], twist[2]});
      const Vec3<double> ang = X.R.transpose_times({twist[3], twist[4], twist[5]});
      expect_close(local, {lin[0], lin[1], lin[2], ang[0], ang[1], ang[2]}, 1e-10,
                   "local J, frame " + model.frames[f].name);
    }
  }
}

std::string case_name(const ::testing::TestParamInfo<test::RobotCase>& info) {
  return info.param.label;
}

INSTANTIATE_TEST_SUITE_P(Robots, Identities, ::testing::ValuesIn(test::robot_cases()), case_name);

// Floating base: M does not depend on where the base is.
TEST(FloatingBase, MassMatrixIndependentOfBasePosition) {
  for (const test::RobotCase& c : test::robot_cases()) {
    if (!c.floating) continue;
    ModelOptions options;
    options.floating_base = true;
    const Model model = Model::from_file(c.path, options);
    Data<double> data(model);
    test::Sampler s(model, 42);
    for (int n = 0; n < 10; ++n) {
      std::vector<double> q = s.q();
      const std::vector<double> M = crba(model, data, q);
      q[0] += 1.5, q[1] -= 0.7, q[2] += 3.0;
      const std::vector<double> M2 = crba(model, data, q);
      EXPECT_LE(test::max_diff(M, M2), 1e-10 * (1 + test::max_abs(M))) << c.label;
    }
  }
}

// A fixed joint gives the dynamics of a revolute joint held at 0 with its row and column removed.
TEST(FixedJoint, EqualsRevoluteHeldAtZero) {
  const std::string path = test::source_path("models/paper/ur5_mod.urdf");
  const urdf::Robot full = urdf::read_file(path);
  urdf::Robot reduced = full;
  for (urdf::Joint& j : reduced.joints)
    if (j.name == "elbow_joint") j.type = urdf::JointType::fixed;
  const Model mf = Model::from_urdf(full), mr = Model::from_urdf(reduced);
  ASSERT_EQ(mr.nv + 1, mf.nv);
  const int held = mf.bodies[mf.body_of_joint("elbow_joint")].joint.idx_v;
  Data<double> df(mf), dr(mr);
  test::Sampler s(mr, 3);
  auto expand = [&](const std::vector<double>& x) {
    std::vector<double> y(x);
    y.insert(y.begin() + held, 0.0);
    return y;
  };
  for (int n = 0; n < 20; ++n) {
    const std::vector<double> q = s.q(), v = s.v(), a = s.a();
    const std::vector<double> tau_r = rnea(mr, dr, q, v, a);
    std::vector<double> tau_f = rnea(mf, df, expand(q), expand(v), expand(a));
    tau_f.erase(tau_f.begin() + held);
    EXPECT_LE(test::max_diff(tau_r, tau_f), 1e-10 * (1 + test::max_abs(tau_f)));
    const std::vector<double> Mr = crba(mr, dr, q), Mf = crba(mf, df, expand(q));
    for (int r = 0, rf = 0; r < mr.nv; ++r, ++rf) {
      if (rf == held) ++rf;
      for (int c = 0, cf = 0; c < mr.nv; ++c, ++cf) {
        if (cf == held) ++cf;
        EXPECT_NEAR(Mr[c * mr.nv + r], Mf[cf * mf.nv + rf], 1e-10);
      }
    }
  }
}

}  // namespace
}  // namespace casadyn
