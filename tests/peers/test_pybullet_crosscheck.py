"""casadyn (its command line, the numeric path) against PyBullet 3.2.7 (Bullet's btMultiBody).

PyBullet gives inverse dynamics and the mass matrix of a fixed-base body
(calculateInverseDynamics, calculateMassMatrix); gravity is its ID at v = a = 0. Joints are
mapped by name (PyBullet orders its movable joints as the URDF lists them).
Pass: |ours - PyBullet| <= 1e-9 (1 + max |PyBullet|) on 20 samples per robot; it holds on
every robot compared (the observed worst is ~1e-10 relative: Bullet diagonalises each inertia
tensor and rebuilds the link frames from quaternions, Pinocchio agrees with casadyn to
~1e-15 on the same samples; see docs/accuracy.md).

Not compared, with the reason (PyBullet cannot represent them as casadyn does):
- talos_floating, solo12_floating, anymal_floating: floating base. PyBullet's
  calculateInverseDynamics of a floating body uses its own base-velocity convention; only
  useFixedBase bodies are compared. The same URDFs are compared with a fixed base (talos).
- mixed_joints: planar and floating joints (PyBullet's URDF reader has neither).
"""
import pytest

import conftest as peers

CASES = peers.ROBOTS + [peers.chain(n) for n in peers.CI_CHAINS]
EXCLUDED = {"talos_floating", "solo12_floating", "anymal_floating", "mixed_joints"}


def test_exclusions_are_the_ones_pybullet_cannot_represent():
    for robot in CASES:
        assert bool(peers.bullet_supports(robot)) == (robot.name in EXCLUDED), robot.name


@pytest.mark.parametrize("robot", [r for r in CASES if r.name not in EXCLUDED],
                         ids=lambda r: r.name)
def test_inverse_dynamics_and_mass_matrix_match_pybullet(robot):
    results = peers.bullet_results(robot, 20, seed=3)
    assert {r.function for r in results} == {"inverse_dynamics", "mass_matrix", "gravity"}
    bad = [str(r) for r in results if not r.ok(peers.TOL)]
    assert not bad, "\n".join(bad)
