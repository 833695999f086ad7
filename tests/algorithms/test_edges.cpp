// Numerics at the edges (issue 5, item 6): joint limits, the stretched (singular) UR5, masses
// from 1e-6 to 1e4 kg in one chain, zero velocities, a non-unit floating-base quaternion,
// and NaN inputs to the numeric path and to the symbolic functions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "casadyn/symbolic/dynamics.hpp"
#include "test_support.hpp"

namespace casadyn {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string ur5_path() { return test::robot_data("ur_description/urdf/ur5_robot.urdf"); }

// x = M^-1 b by a dense Cholesky factorisation (independent of the tree-sparse L^T D L).
std::vector<double> cholesky_solve(std::vector<double> M, int n, std::vector<double> b) {
  for (int j = 0; j < n; ++j) {  // lower triangle of M <- L, M = L L^T (column-major)
    double d = M[j + n * j];
    for (int k = 0; k < j; ++k) d -= M[j + n * k] * M[j + n * k];
    EXPECT_GT(d, 0.0) << "M is not positive definite at column " << j;
    M[j + n * j] = std::sqrt(d);
    for (int i = j + 1; i < n; ++i) {
      double s = M[i + n * j];
      for (int k = 0; k < j; ++k) s -= M[i + n * k] * M[j + n * k];
      M[i + n * j] = s / M[j + n * j];
    }
  }
  for (int i = 0; i < n; ++i) {  // L y = b
    for (int k = 0; k < i; ++k) b[i] -= M[i + n * k] * b[k];
    b[i] /= M[i + n * i];
  }
  for (int i = n - 1; i >= 0; --i) {  // L^T x = y
    for (int k = i + 1; k < n; ++k) b[i] -= M[k + n * i] * b[k];
    b[i] /= M[i + n * i];
  }
  return b;
}

double relative_diff(const std::vector<double>& x, const std::vector<double>& y) {
  return test::max_diff(x, y) / std::max(test::max_abs(x), test::max_abs(y));
}

// The forward-dynamics identities at (q, v, tau), with the forward error allowed to be
// `forward_tol` relative to |a| and the backward error (the residual of RNEA) `backward_tol`
// relative to the size of the terms of tau = M a + b.
void expect_identities(const Model& model, const std::vector<double>& q,
                       const std::vector<double>& v, const std::vector<double>& tau,
                       double forward_tol, double backward_tol) {
  Data<double> data(model);
  const std::vector<double> a = aba(model, data, q, v, tau);
  const std::vector<double> M = crba(model, data, q);
  const std::vector<double> bias = rnea(model, data, q, v, std::vector<double>(model.nv, 0.0));
  std::vector<double> rhs(model.nv);
  for (int i = 0; i < model.nv; ++i) rhs[i] = tau[i] - bias[i];
  const std::vector<double> a_cholesky = cholesky_solve(M, model.nv, rhs);
  const std::vector<double> a_ltdl = forward_dynamics_crba(model, data, q, v, tau);
  EXPECT_LE(relative_diff(a, a_cholesky), forward_tol);
  EXPECT_LE(relative_diff(a, a_ltdl), forward_tol);
  // RNEA inverts ABA: the residual tau - rnea(aba(tau)) is small against |M a| + |b|.
  const std::vector<double> tau_back = rnea(model, data, q, v, a);
  std::vector<double> Ma(model.nv, 0.0);
  for (int i = 0; i < model.nv; ++i)
    for (int j = 0; j < model.nv; ++j) Ma[i] += std::abs(M[i + model.nv * j] * a[j]);
  const double scale = test::max_abs(Ma) + test::max_abs(bias) + test::max_abs(tau);
  EXPECT_LE(test::max_diff(tau_back, tau) / scale, backward_tol);
}

// --- joint limits --------------------------------------------------------------------------

// q at the lower limits, at the upper limits, and alternating; identities hold at all three.
TEST(Edges, ConfigurationsAtJointLimits) {
  for (const std::string& path : {ur5_path(), test::robot_data("panda_description/urdf/panda.urdf"),
                                  test::source_path("tests/models/mixed_joints.urdf")}) {
    const Model model = Model::from_file(path);
    test::Sampler s(model, 3);
    const std::vector<double> v = s.v(), tau = s.tau();
    for (int pattern = 0; pattern < 3; ++pattern) {
      std::vector<double> q = s.q();
      int limited = 0;
      for (const Body& b : model.bodies) {
        const JointModel& j = b.joint;
        if (j.nq != 1 || !j.limit.lower || !j.limit.upper) continue;
        const bool upper = pattern == 1 || (pattern == 2 && limited % 2 == 1);
        q[j.idx_q] = upper ? *j.limit.upper : *j.limit.lower;
        ++limited;
      }
      EXPECT_GT(limited, 0) << path;
      SCOPED_TRACE(path + " pattern " + std::to_string(pattern));
      // Well-conditioned arms: the forward results agree to 1e-10, the residual to 1e-13.
      expect_identities(model, q, v, tau, 1e-10, 1e-13);
    }
  }
}

// --- the stretched UR5 -----------------------------------------------------------------------

// The determinant of a 6 x 6 matrix (column-major) by Gaussian elimination with pivoting.
double determinant6(std::vector<double> A) {
  double det = 1;
  for (int c = 0; c < 6; ++c) {
    int p = c;
    for (int r = c + 1; r < 6; ++r)
      if (std::abs(A[r + 6 * c]) > std::abs(A[p + 6 * c])) p = r;
    if (A[p + 6 * c] == 0) return 0;
    if (p != c) {
      for (int k = 0; k < 6; ++k) std::swap(A[p + 6 * k], A[c + 6 * k]);
      det = -det;
    }
    det *= A[c + 6 * c];
    for (int r = c + 1; r < 6; ++r) {
      const double f = A[r + 6 * c] / A[c + 6 * c];
      for (int k = c; k < 6; ++k) A[r + 6 * k] -= f * A[c + 6 * k];
    }
  }
  return det;
}

// At q = 0 the UR5 is stretched out and its wrist axes 4 and 6 line up: the tool Jacobian is
// singular (rank < 6). The dynamics do not care: M is positive definite and ABA, CRBA and
// RNEA agree as at a generic configuration.
TEST(Edges, StretchedUr5IsKinematicallySingularButDynamicsAreRegular) {
  const Model model = Model::from_file(ur5_path());
  Data<double> data(model);
  const std::vector<double> q(6, 0.0);
  const int tool = model.frame_index("tool0");
  ASSERT_GE(tool, 0);
  const double det_singular =
      determinant6(frame_jacobian(model, data, q, tool, JacobianFrame::world));
  const std::vector<double> q_generic{0.3, -1.2, 1.5, -0.8, 1.1, 0.4};
  const double det_generic =
      determinant6(frame_jacobian(model, data, q_generic, tool, JacobianFrame::world));
  EXPECT_LT(std::abs(det_singular), 1e-12 * std::abs(det_generic));
  test::Sampler s(model, 5);
  const std::vector<double> v = s.v(), tau = s.tau(), tau_at_rest = s.tau();
  expect_identities(model, q, v, tau, 1e-10, 1e-13);
  expect_identities(model, q, std::vector<double>(6, 0.0), tau_at_rest, 1e-10, 1e-13);
}

// --- masses from 1e-6 to 1e4 kg --------------------------------------------------------------

// A chain of 11 revolute joints with mixed axes; link i weighs 10^(i-6) kg (1e-6 ... 1e4),
// inertia m (0.01, 0.02, 0.015) kg m^2, so that the masses below a joint span ten decades.
std::string wide_mass_chain(bool heavy_first) {
  std::string text = "<robot name='wide_masses'><link name='base'/>";
  const char* axes[] = {"0 0 1", "0 1 0", "1 0 0", "0.3 0.5 0.8"};
  for (int i = 0; i <= 10; ++i) {
    const double m = std::pow(10.0, heavy_first ? 4 - i : i - 6);
    const std::string ms = std::to_string(m), n = std::to_string(i);
    char inertia[200];
    std::snprintf(inertia, sizeof inertia,
                  "ixx='%.17g' ixy='0' ixz='0' iyy='%.17g' iyz='0' izz='%.17g'", 0.01 * m, 0.02 * m,
                  0.015 * m);
    char mass[64];
    std::snprintf(mass, sizeof mass, "%.17g", m);
    text += "<link name='l" + n + "'><inertial><origin xyz='0.05 0.02 0.1'/><mass value='" + mass +
            "'/><inertia " + inertia + "/></inertial></link>";
    text += "<joint name='j" + n + "' type='continuous'><parent link='" +
            (i ? "l" + std::to_string(i - 1) : "base") + "'/><child link='l" + n +
            "'/><origin xyz='0 0.1 0.3' rpy='0.2 0.1 0'/><axis xyz='" + axes[i % 4] + "'/></joint>";
  }
  return text + "</robot>";
}

// The mass matrix's condition number grows with the mass ratio (~1e6 with the heavy link at
// the tip, ~1e10 with it at the base). Two backward-stable solvers (ABA, and CRBA + Cholesky
// or L^T D L) then agree only to about cond(M) eps in the forward error: compared against
// cond(M) 1e-14 (~50 eps, cond(M) estimated by the largest diagonal entry over the smallest
// L^T D L pivot, a lower bound within a small factor here). The backward error - RNEA's
// residual at ABA's a, against the size of the terms of M a + b - does not depend on the
// conditioning and stays at a few eps: compared against 1e-12.
TEST(Edges, MassesFromMicrogramsToTonnesInOneChain) {
  for (bool heavy_first : {false, true}) {
    const Model model = Model::from_urdf(urdf::read_string(wide_mass_chain(heavy_first)));
    ASSERT_EQ(model.nv, 11);
    EXPECT_NEAR(model.bodies.front().mass, heavy_first ? 1e4 : 1e-6, 1e-18);
    test::Sampler s(model, 11);
    for (int trial = 0; trial < 5; ++trial) {
      const std::vector<double> q = s.q(), v = s.v(), tau = s.tau();
      Data<double> data(model);
      std::vector<double> M = crba(model, data, q);
      ltdl_factor(model, data);
      double max_diag = 0, min_pivot = std::numeric_limits<double>::infinity();
      for (int i = 0; i < model.nv; ++i) {
        max_diag = std::max(max_diag, M[i + model.nv * i]);
        min_pivot = std::min(min_pivot, data.ltdl[i + model.nv * i]);
      }
      const double cond = max_diag / min_pivot;
      // the test is about a badly conditioned M (light first: ~1e6, heavy first: ~1e10)
      EXPECT_GT(cond, heavy_first ? 1e9 : 1e5);
      SCOPED_TRACE("heavy_first " + std::to_string(heavy_first) + " cond ~ " +
                   std::to_string(cond));
      expect_identities(model, q, v, tau, std::max(1e-10, cond * 1e-14), 1e-12);
    }
  }
}

// --- zero velocities -------------------------------------------------------------------------

TEST(Edges, ZeroVelocities) {
  for (const test::RobotCase& c : test::robot_cases()) {
    ModelOptions options;
    options.floating_base = c.floating;
    const Model model = Model::from_file(c.path, options);
    SCOPED_TRACE(c.label);
    Data<double> data(model);
    test::Sampler s(model, 13);
    const std::vector<double> q = s.q(), zero(model.nv, 0.0);
    // C(q, 0) = 0 and C(q, 0) v = 0 exactly: every term is a product with a zero velocity.
    for (double x : coriolis(model, data, q, zero)) EXPECT_EQ(x, 0.0);
    for (double x : coriolis_matrix(model, data, q, zero)) EXPECT_EQ(x, 0.0);
    EXPECT_EQ(kinetic_energy(model, data, q, zero), 0.0);
    // At rest, inverse dynamics is gravity, and tau = g(q) holds the robot still.
    const std::vector<double> g = gravity(model, data, q);
    const std::vector<double> tau_static = rnea(model, data, q, zero, zero);
    EXPECT_LE(test::max_diff(tau_static, g), 1e-12 * (1 + test::max_abs(g)));
    if (!model.singular_joints().empty()) continue;
    const std::vector<double> a_static = aba(model, data, q, zero, g);
    EXPECT_LE(test::max_abs(a_static), 1e-9) << "ABA at tau = g(q), v = 0 must not move";
  }
}

// --- a floating base with a non-unit quaternion ----------------------------------------------

// The quaternion (x, y, z, w) of q is used as given, without normalisation (docs/design.md's q
// layout; README "Reliability"). Its rotation matrix is the unit formula evaluated as is:
// for u a unit quaternion, R(s u) = (1 - s^2) I + s^2 R(u), orthonormal only at s = +-1. The
// zero quaternion gives R = I. The dynamics are then those of that (distorted) pose.
TEST(Edges, FloatingBaseQuaternionIsUsedAsGiven) {
  ModelOptions options;
  options.floating_base = true;
  const Model model =
      Model::from_file(test::source_path("tests/models/mixed_joints.urdf"), options);
  ASSERT_EQ(model.bodies[0].joint.kind, JointKind::floating);
  test::Sampler s(model, 17);
  const std::vector<double> q_unit = s.q(), v = s.v(), a = s.a();
  const double* u = q_unit.data() + 3;
  ASSERT_NEAR(u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + u[3] * u[3], 1.0, 1e-15);
  const Mat3<double> R_unit = detail::rotation_of_quaternion(u[0], u[1], u[2], u[3]);

  for (double scale : {0.0, 0.5, 1.0 + 1e-8, 2.0}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    std::vector<double> q = q_unit;
    for (int k = 3; k < 7; ++k) q[k] *= scale;
    Data<double> data(model);
    forward_kinematics(model, data, q);
    const Mat3<double>& R = data.X_world_body[0].R;
    double orthonormality = 0, formula = 0;
    const Mat3<double> RtR = R.transpose() * R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double expected = (1 - scale * scale) * (i == j) + scale * scale * R_unit(i, j);
        formula = std::max(formula, std::abs(R(i, j) - expected));
        orthonormality = std::max(orthonormality, std::abs(RtR(i, j) - (i == j)));
      }
    EXPECT_LE(formula, 4 * kEps * std::max(1.0, scale * scale));
    if (scale == 0.0) {
      EXPECT_EQ(orthonormality, 0.0);  // R = I
    } else {
      // |R^T R - I| grows like 2 |s^2 - 1|: the pose is not a rigid motion
      EXPECT_GT(orthonormality, 0.1 * std::abs(scale * scale - 1));
    }
    // Continuity: a quaternion off the unit sphere by 1e-8 changes tau by O(1e-8).
    const std::vector<double> tau = rnea(model, data, q, v, a);
    Data<double> unit_data(model);
    const std::vector<double> tau_unit = rnea(model, unit_data, q_unit, v, a);
    if (scale == 1.0 + 1e-8) EXPECT_LE(relative_diff(tau, tau_unit), 1e-7);
    else EXPECT_GT(relative_diff(tau, tau_unit), 1e-3);
  }
  // Normalising it back gives the unit case to rounding.
  std::vector<double> q = q_unit;
  double n = 0;
  for (int k = 3; k < 7; ++k) q[k] *= 3.0, n += q[k] * q[k];
  for (int k = 3; k < 7; ++k) q[k] /= std::sqrt(n);
  Data<double> d1(model), d2(model);
  EXPECT_LE(relative_diff(rnea(model, d1, q, v, a), rnea(model, d2, q_unit, v, a)), 1e-14);
}

// --- NaN inputs ------------------------------------------------------------------------------

bool any_nan(const std::vector<double>& x) {
  for (double e : x)
    if (std::isnan(e)) return true;
  return false;
}

// The numeric path does not check values: NaN in, NaN out, no exception - except forward
// dynamics with NaN in q, where the articulated-body pivots are NaN and ABA (and the L^T D L
// of CRBA) refuse with NumericError naming the joint, as for any pivot that is not positive.
TEST(Edges, NanInputsToTheNumericPath) {
  const Model model = Model::from_file(ur5_path());
  Data<double> data(model);
  test::Sampler s(model, 19);
  const std::vector<double> q = s.q(), v = s.v(), a = s.a();
  std::vector<double> q_nan = q, v_nan = v, a_nan = a;
  q_nan[2] = kNaN, v_nan[0] = kNaN, a_nan[5] = kNaN;

  // Outputs that depend on the NaN entry are NaN (tau_0 depends on every joint's angle).
  EXPECT_TRUE(std::isnan(rnea(model, data, q_nan, v, a)[0]));
  EXPECT_TRUE(any_nan(rnea(model, data, q, v_nan, a)));
  EXPECT_TRUE(any_nan(rnea(model, data, q, v, a_nan)));
  EXPECT_TRUE(any_nan(crba(model, data, q_nan)));
  EXPECT_TRUE(any_nan(coriolis(model, data, q, v_nan)));
  EXPECT_TRUE(any_nan(gravity(model, data, q_nan)));
  EXPECT_TRUE(std::isnan(kinetic_energy(model, data, q, v_nan)));
  EXPECT_TRUE(any_nan(
      frame_jacobian(model, data, q_nan, model.frame_index("tool0"), JacobianFrame::world)));
  // NaN in v or tau: the pivots depend on q only; the result is NaN.
  EXPECT_TRUE(any_nan(aba(model, data, q, v_nan, a)));
  EXPECT_TRUE(any_nan(aba(model, data, q, v, a_nan)));
  EXPECT_TRUE(any_nan(forward_dynamics_crba(model, data, q, v, a_nan)));
  // NaN in q: a NaN pivot.
  EXPECT_THROW(aba(model, data, q_nan, v, a), NumericError);
  EXPECT_THROW(forward_dynamics_crba(model, data, q_nan, v, a), NumericError);
  // The workspace stays usable afterwards.
  Data<double> fresh(model);
  EXPECT_EQ(aba(model, data, q, v, a), aba(model, fresh, q, v, a));
}

// The casadi::Functions (and so the generated C code, which is the same expression graph)
// never check values: an output that depends on a NaN input is NaN, with no exception and no
// trap, for every catalogue function including forward dynamics. (An output that does not
// depend on it stays finite: the UR5's M does not depend on the first joint's angle.)
TEST(Edges, NanInputsToTheSymbolicFunctions) {
  const Model model = Model::from_file(ur5_path());
  const SymbolicDynamics dynamics(model);
  test::Sampler s(model, 23);
  for (const FunctionName& function : default_dynamics_functions()) {
    const std::string name = dynamics.names().plain(function);
    SCOPED_TRACE(name);
    const casadi::Function f = dynamics.function(name);
    for (casadi_int nan_input = 0; nan_input < f.n_in(); ++nan_input) {
      std::vector<casadi::DM> args;
      for (casadi_int i = 0; i < f.n_in(); ++i) {
        const bool configuration =
            f.name_in(i) == "q" || f.name_in(i) == "q0" || f.name_in(i) == "q1";
        std::vector<double> x = configuration ? s.q() : s.vector(f.nnz_in(i));
        if (i == nan_input) x.assign(x.size(), kNaN);
        args.push_back(casadi::DM::reshape(casadi::DM(x), f.size1_in(i), f.size2_in(i)));
      }
      std::vector<casadi::DM> out;
      ASSERT_NO_THROW(out = f(args));
      std::vector<double> values;
      for (const casadi::DM& o : out) {
        const std::vector<double> dense(casadi::DM::densify(o).nonzeros());
        values.insert(values.end(), dense.begin(), dense.end());
      }
      EXPECT_TRUE(any_nan(values)) << "NaN in input " << f.name_in(nan_input);
    }
  }
}

}  // namespace
}  // namespace casadyn
