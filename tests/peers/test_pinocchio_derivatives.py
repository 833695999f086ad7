"""casadyn's derivative functions against Pinocchio's analytical derivatives.

`inverse_dynamics_derivatives` against `computeRNEADerivatives` (dtau/dq, dtau/dv, and
dtau/da = M) and `forward_dynamics_derivatives` against `computeABADerivatives` (da/dq, da/dv,
da/dtau = M^-1), on fixed-base robots (where casadyn's raw-q columns are Pinocchio's tangent
columns: every joint has q = angle or displacement). casadyn's functions come from
`casadyn generate --no-compile` as .casadi files, evaluated by CasADi's virtual machine.
Tolerance 1e-8 (1 + max |Pinocchio|), 10 samples each, fixed seed.
"""
import casadi as ca
import numpy as np
import pytest

import crosscheck as c  # scripts/crosscheck.py, on sys.path by tests/conftest.py

ROBOTS = ["ur5_mod", "snake_robot", "ur5", "panda", "double_pendulum", "chain_7dof"]
TOL = 1e-8


@pytest.fixture(scope="module", params=ROBOTS)
def setup(request, tmp_path_factory, casadyn):
    robot = c.robot_by_name(request.param)
    out = tmp_path_factory.mktemp(robot.name)
    casadyn.ok("generate", robot.path, "--out", out, "--no-compile",
               "--functions", "inverse_dynamics_derivatives,forward_dynamics_derivatives",
               timeout=600)
    functions = {name: ca.Function.load(str(out / f"{name}.casadi"))
                 for name in ("inverse_dynamics_derivatives", "forward_dynamics_derivatives")}
    return robot, c.PinocchioRobot(robot), functions


def worst(ours, theirs):
    return float(np.max(np.abs(ours - theirs)) / (1 + np.max(np.abs(theirs))))


def test_inverse_dynamics_derivatives_equal_compute_rnea_derivatives(setup):
    robot, p, functions = setup
    f = functions["inverse_dynamics_derivatives"]
    for s in c.make_samples(p.info, 10, seed=21):
        ours = [np.array(x) for x in f(s["q"], s["v"], s["a"])]
        p.pin.computeRNEADerivatives(p.model, p.data, p.q(s["q"]), p.v(s["v"]), p.v(s["a"]))
        M = np.triu(p.data.M) + np.triu(p.data.M, 1).T
        for name, o, t in zip(("dtau_dq", "dtau_dv", "dtau_da"), ours,
                              (p.data.dtau_dq, p.data.dtau_dv, M)):
            assert worst(o, p.mat(t)) <= TOL, f"{robot.name} {name}: {worst(o, p.mat(t)):.2e}"


def test_forward_dynamics_derivatives_equal_compute_aba_derivatives(setup):
    robot, p, functions = setup
    f = functions["forward_dynamics_derivatives"]
    for s in c.make_samples(p.info, 10, seed=23, tau=True):
        tau = s["tau"]
        ours = [np.array(x) for x in f(s["q"], s["v"], tau)]
        p.pin.computeABADerivatives(p.model, p.data, p.q(s["q"]), p.v(s["v"]), p.v(tau))
        Minv = np.triu(p.data.Minv) + np.triu(p.data.Minv, 1).T
        for name, o, t in zip(("da_dq", "da_dv", "da_dtau"), ours,
                              (p.data.ddq_dq, p.data.ddq_dv, Minv)):
            assert worst(o, p.mat(t)) <= TOL, f"{robot.name} {name}: {worst(o, p.mat(t)):.2e}"
