"""System identification (issue 14) against Pinocchio 4.1: the regressors, the inertial
parameters, the pseudo-inertia and log-Cholesky parameters, and the base parameters.

- `regressor`, `kinetic_energy_regressor`, `potential_energy_regressor` against
  computeJointTorqueRegressor, computeKineticEnergyRegressor, computePotentialEnergyRegressor
  (crosscheck.PinocchioRobot.evaluate: rows mapped by joint name, 10-column blocks by the
  Pinocchio joint of each casadyn body, so that fixed joints merged into bodies, Pinocchio's
  depth-first joint order and the floating base are all mapped), on the numeric path
  (`casadyn eval`) and the generated one (`generate --no-compile`, CasADi's virtual machine);
- the manifest's `inertial_parameters` against Pinocchio's `toDynamicParameters()`;
- `pseudo_inertia` against `PseudoInertia.FromDynamicParameters(...).toMatrix()` and
  `inertial_parameters_from_log_cholesky` against `LogCholeskyParameters(theta)
  .toDynamicParameters()`, and the pseudo-inertia of any theta positive definite;
- `base_regressor` with the manifest's `base_parameters.matrix` K: Y_b K pi = Pinocchio's RNEA,
  least squares on noise-free Pinocchio torques recovers K pi; the counts of the UR5 (36) and
  the Panda with its fingers locked (43) against the published ones.

Pass: |ours - Pinocchio| <= 1e-10 (1 + max |Pinocchio|) per output and sample (fixed seeds).
"""
import json
import re

import casadi as ca
import numpy as np
import pytest

from oracles import crosscheck as c  # tests/oracles/crosscheck.py

TOL = 1e-10
REGRESSORS = ["regressor", "kinetic_energy_regressor", "potential_energy_regressor"]
ALL = REGRESSORS + ["base_regressor", "pseudo_inertia", "inertial_parameters_from_log_cholesky"]
NUMERIC = ["ur5", "panda", "ur5_mod", "double_pendulum", "chain_1dof", "mixed_joints",
           "solo12_floating", "anymal_floating", "talos_floating"]
GENERATED = ["ur5", "anymal_floating", "mixed_joints"]
N_SAMPLES = 5


def regressor_results(robot, ours) -> list:
    """ours(fn, inputs) -> outputs; one Result per regressor function."""
    pr = c.PinocchioRobot(robot)
    samples = c.make_samples(pr.info, N_SAMPLES, seed=141)
    results = []
    for fn in REGRESSORS:
        mine = ours(fn, [c.inputs_of(fn, s) for s in samples])
        results.append(c.compare(robot.name, fn, "pinocchio", [o["Y"] for o in mine],
                                 [pr.evaluate(fn, s) for s in samples]))
    return results


def check(results) -> None:
    assert {r.function for r in results} == set(REGRESSORS)
    bad = [str(r) for r in results if not r.ok(TOL)]
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("name", NUMERIC)
def test_numeric_regressors_equal_pinocchio(name):
    robot = c.robot_by_name(name)
    check(regressor_results(
        robot, lambda fn, inputs: c.evaluate(robot.path, fn, inputs, robot.floating)))


@pytest.fixture(scope="module", params=GENERATED)
def generated(request, tmp_path_factory, casadyn):
    robot = c.robot_by_name(request.param)
    out = tmp_path_factory.mktemp(robot.name)
    casadyn.ok("generate", "--no-derivative-symbols", robot.path, *(["--floating"] if robot.floating else []), "--out", out,
               "--no-compile", "--functions", ",".join(ALL), timeout=600)
    manifest = json.loads((out / "manifest.json").read_text())
    return robot, manifest, {fn: ca.Function.load(str(out / f"{fn}.casadi")) for fn in ALL}


def call(function: ca.Function, x: dict) -> dict:
    return {k: np.array(v) for k, v in function.call({k: np.asarray(v) for k, v in x.items()})
            .items()}


def test_generated_regressors_equal_pinocchio(generated):
    robot, _, functions = generated
    check(regressor_results(robot, lambda fn, inputs: [call(functions[fn], x) for x in inputs]))


def test_manifest_inertial_parameters_are_pinocchios(generated):
    robot, manifest, _ = generated
    pr = c.PinocchioRobot(robot)
    pi = np.array(manifest["inertial_parameters"])
    theirs = pr.inertial_parameters()
    assert pi.shape == theirs.shape
    assert np.max(np.abs(pi - theirs)) <= 1e-12 * (1 + np.max(np.abs(theirs)))


def test_generated_pseudo_inertia_and_log_cholesky_equal_pinocchio(generated):
    robot, manifest, functions = generated
    pin = c.PinocchioRobot(robot).pin
    nb = len(manifest["bodies"])
    rng = np.random.default_rng(142)
    for _ in range(N_SAMPLES):
        theta = rng.uniform(-1, 1, 10 * nb)
        pi = call(functions["inertial_parameters_from_log_cholesky"], {"theta": theta})["pi"]
        pi = pi.ravel()
        J = call(functions["pseudo_inertia"], {"pi": pi})["J"]
        assert J.shape == (4, 4 * nb)
        for b in range(nb):
            ref = pin.LogCholeskyParameters(theta[10 * b:10 * b + 10]).toDynamicParameters()
            assert np.max(np.abs(pi[10 * b:10 * b + 10] - ref)) <= TOL * (1 + np.max(np.abs(ref)))
            block = J[:, 4 * b:4 * b + 4]
            ref_J = pin.PseudoInertia.FromDynamicParameters(ref).toMatrix()
            assert np.max(np.abs(block - ref_J)) <= TOL * (1 + np.max(np.abs(ref_J)))
            assert np.min(np.linalg.eigvalsh(block)) > 0, f"body {b}: not positive definite"
    # the URDF's own parameters are physically consistent on these robots
    J = call(functions["pseudo_inertia"], {"pi": np.array(manifest["inertial_parameters"])})["J"]
    for b in range(nb):
        assert np.min(np.linalg.eigvalsh(J[:, 4 * b:4 * b + 4])) > 0, f"URDF body {b}"


def test_base_regressor_reproduces_pinocchio_torques(generated):
    robot, manifest, functions = generated
    pr = c.PinocchioRobot(robot)
    base = manifest["base_parameters"]
    K = np.array(base["matrix"])
    pi = np.array(manifest["inertial_parameters"])
    assert K.shape == (base["count"], pi.size)
    assert base["count"] == len(base["columns"])
    pi_b = K @ pi
    samples = c.make_samples(pr.info, N_SAMPLES, seed=143)
    ours = [call(functions["base_regressor"], c.inputs_of("base_regressor", s))["Y_b"] @ pi_b
            for s in samples]
    result = c.compare(robot.name, "base_regressor", "pinocchio", ours,
                       [pr.evaluate("inverse_dynamics", s) for s in samples])
    assert result.ok(TOL), str(result)


def test_least_squares_recovers_the_base_parameters():
    """Noise-free identification on the UR5: Pinocchio's torques at 30 random states, the base
    regressor of casadyn eval stacked, least squares: K pi to 1e-8 relative."""
    robot = c.robot_by_name("ur5")
    pr = c.PinocchioRobot(robot)
    model = c.info(robot.path)
    K, pi = np.array(model["base_parameters"]["matrix"]), np.array(model["inertial_parameters"])
    samples = c.make_samples(pr.info, 30, seed=144)
    Y_b = np.vstack([o["Y_b"] for o in c.evaluate(
        robot.path, "base_regressor", [c.inputs_of("base_regressor", s) for s in samples])])
    tau = np.concatenate([pr.evaluate("inverse_dynamics", s) for s in samples])
    pi_b, *_ = np.linalg.lstsq(Y_b, tau, rcond=None)
    assert np.max(np.abs(pi_b - K @ pi)) <= 1e-8 * (1 + np.max(np.abs(K @ pi)))


def test_base_parameter_counts_match_published_values(tmp_path):
    """UR5: 36 (without friction; Khalil & Dombre's 7 n - 6 for a serial arm with a vertical
    first axis). Panda, fingers locked (example-robot-data's panda.urdf with its two finger
    joints made fixed, the hand's inertia merged into link 7): 43 (Gaz et al., RA-L 2019)."""
    ur5 = c.info(c.robot_by_name("ur5").path)
    assert ur5["base_parameters"]["count"] == 36
    text = c.robot_by_name("panda").path.read_text()
    locked, n = re.subn(r'(<joint name="panda_finger_joint[12]" type=")prismatic"',
                        r'\1fixed"', text)
    assert n == 2
    path = tmp_path / "panda_locked_fingers.urdf"
    path.write_text(locked)
    panda = c.info(path)
    assert len(panda["bodies"]) == 7
    assert panda["base_parameters"]["count"] == 43
    # the rank cut sits in a wide gap (documented in docs/design.md)
    for m in (ur5, panda):
        b = m["base_parameters"]
        assert b["smallest_kept"] > 1e-4 and b["largest_dropped"] < 1e-13


def test_the_regressor_comparison_detects_swapped_columns():
    """Not a tautology: the same comparison fails with two bodies' blocks exchanged or Ixy and
    Iyy exchanged in Pinocchio's reference."""
    robot = c.robot_by_name("anymal_floating")
    pr = c.PinocchioRobot(robot)
    s = c.make_samples(pr.info, 1, seed=145)[0]
    ours = c.evaluate(robot.path, "regressor", [c.inputs_of("regressor", s)], True)[0]["Y"]
    theirs = pr.evaluate("regressor", s)
    assert c.compare("", "", "", [ours], [theirs]).ok(TOL)
    blocks = theirs.copy()
    blocks[:, 10:20], blocks[:, 20:30] = theirs[:, 20:30], theirs[:, 10:20]
    assert not c.compare("", "", "", [ours], [blocks]).ok(10 * TOL)
    inertia = theirs.copy()
    inertia[:, [15, 16]] = theirs[:, [16, 15]]
    assert not c.compare("", "", "", [ours], [inertia]).ok(10 * TOL)


SYMBOLIC = ["inverse_dynamics", "forward_dynamics", "mass_matrix", "coriolis", "gravity",
            "kinetic_energy", "potential_energy"]


@pytest.mark.parametrize("name", ["ur5", "anymal_floating", "mixed_joints"])
def test_symbolic_parameters_equal_pinocchio_with_those_inertias(name, tmp_path, casadyn):
    """`generate --symbolic-parameters`: at random physically consistent pi (log-Cholesky theta
    in [-1, 1]), each function equals Pinocchio's with its inertias set to pi."""
    robot = c.robot_by_name(name)
    casadyn.ok("generate", "--no-derivative-symbols", robot.path, *(["--floating"] if robot.floating else []), "--out",
               tmp_path, "--no-compile", "--symbolic-parameters", "--functions",
               ",".join(SYMBOLIC + ["inertial_parameters_from_log_cholesky"]), timeout=600)
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    assert manifest["symbolic_parameters"] is True
    functions = {fn: ca.Function.load(str(tmp_path / f"{fn}.casadi")) for fn in SYMBOLIC}
    to_pi = ca.Function.load(str(tmp_path / "inertial_parameters_from_log_cholesky.casadi"))
    pr = c.PinocchioRobot(robot)
    rng = np.random.default_rng(146)
    samples = c.make_samples(pr.info, 3, seed=147, tau=True)
    for s in samples:
        pi = np.array(to_pi(rng.uniform(-1, 1, 10 * len(pr.body_joint)))).ravel()
        for b, jid in enumerate(pr.body_joint):
            pr.model.inertias[jid] = pr.pin.Inertia.FromDynamicParameters(
                pr.parameter_map(b) @ pi[10 * b:10 * b + 10])
        pr.data = pr.model.createData()
        for fn in SYMBOLIC:
            f = functions[fn]
            assert f.name_in()[-1] == "pi"
            ours = call(f, {**c.inputs_of(fn, s), "pi": pi})[c.output_of(fn)]
            theirs = pr.evaluate(fn, s)
            r = c.compare(robot.name, fn, "pinocchio", [ours.reshape(np.shape(theirs))],
                          [theirs])
            assert r.ok(1e-9 if fn == "forward_dynamics" else TOL), str(r)
