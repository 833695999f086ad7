"""casadyn (its command line, the numeric path) against Pinocchio 4.1 (Python bindings).

Every robot of crosscheck.ROBOTS and the generated chains N in {1, 7, 30, 60}: every catalogue
function on 20 samples (fixed seed), the frame functions on the leaf links (every link for
models of up to 10 bodies), and forward dynamics also through its residual ID(FD(tau)) - tau.
Pass: |ours - Pinocchio| <= 1e-9 (1 + max |Pinocchio|) on every sample.

What Pinocchio cannot represent as written, and what is done instead (no robot is skipped):
- continuous joints are (cos, sin) in Pinocchio: q is converted, v is the same;
- planar joints: Pinocchio's URDF reader ignores the axis (the plane is always the joint
  frame's x-y plane); the Pinocchio model is re-expressed in DESIGN.md's plane basis
  (crosscheck.PinocchioRobot._align_planar_joints) and then compared like any other model;
- mimic joints stay independent in both (buildModelFromUrdf(..., mimic=False)).
"""
import numpy as np
import pytest

from oracles import crosscheck as peers  # tests/oracles/crosscheck.py

N_SAMPLES = 20
CASES = peers.ROBOTS + [peers.chain(n) for n in peers.CI_CHAINS]


def _failures(results, tol=peers.TOL):
    return [str(r) for r in results if not r.ok(tol)]


@pytest.mark.parametrize("robot", CASES, ids=lambda r: r.name)
def test_every_function_matches_pinocchio(robot):
    results = peers.pinocchio_results(robot, N_SAMPLES, seed=1)
    compared = {r.function for r in results}
    # every catalogue function was compared, and frames too
    assert set(peers.pinocchio_functions()) <= compared
    assert any(f.startswith("jacobian_local:") for f in compared)
    bad = _failures(results)
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("name", ["ur5", "talos_floating", "mixed_joints"])
def test_non_default_gravity_matches_pinocchio(name):
    results = peers.pinocchio_gravity_results(peers.robot_by_name(name), 10, (1.5, -2.0, -7.0))
    bad = _failures(results)
    assert not bad, "\n".join(bad)


def test_center_of_mass_excludes_the_fixed_root_link_in_both():
    """Fixed base: casadyn's center_of_mass and potential_energy cover the moving bodies only.
    Pinocchio puts the root link's inertia in model.inertias[0] (the universe) and its
    centerOfMass sums joints 1.. only: the same. The UR5's base_link (4 kg) shows it."""
    import pinocchio as pin
    robot = peers.robot_by_name("ur5")
    pr = peers.PinocchioRobot(robot)
    assert pr.model.inertias[0].mass == pytest.approx(4.0)
    q = np.zeros(pr.info["nq"])
    pin.centerOfMass(pr.model, pr.data, pr.q(q))
    moving = sum(b["mass"] for b in pr.info["bodies"])
    assert pr.data.mass[0] == pytest.approx(moving, rel=1e-14)
    ours = peers.evaluate(robot.path, "center_of_mass", [{"q": q}])[0]["com"]
    # 1.7e-12, not 1e-16: casadyn snaps rotation entries within 1e-11 of 0 or +-1
    # (src/model/model.cpp, kSnap); the UR5's rpy 1.57079632679 leaves cos = 4.9e-12.
    assert np.max(np.abs(ours - pr.data.com[0])) < 1e-10


def test_the_comparison_detects_a_small_model_error():
    """Not a tautology: the same check on a Pinocchio model with one body's mass changed by
    1e-6 relative, or with two joints' v columns swapped, fails."""
    robot = peers.robot_by_name("ur5_mod")
    pr = peers.PinocchioRobot(robot)
    samples = peers.make_samples(pr.info, 5, seed=4)
    ours = [o["M"] for o in peers.evaluate(robot.path, "mass_matrix",
                                            [{"q": s["q"]} for s in samples])]
    assert peers.compare("", "", "", ours, [pr.evaluate("mass_matrix", s) for s in samples]).ok()
    inertia = pr.model.inertias[3]
    inertia.mass = inertia.mass * (1 + 1e-6)
    pr.model.inertias[3] = inertia
    pr.data = pr.model.createData()
    assert not peers.compare("", "", "", ours,
                             [pr.evaluate("mass_matrix", s) for s in samples]).ok()
    pr = peers.PinocchioRobot(robot)
    pr.v_map[[1, 2]] = pr.v_map[[2, 1]]
    assert not peers.compare("", "", "", ours,
                             [pr.evaluate("mass_matrix", s) for s in samples]).ok()
