"""casadyn (its command line, the numeric path) against PyBullet 3.2.7 (Bullet's btMultiBody).

PyBullet gives inverse dynamics and the mass matrix of a fixed-base body
(calculateInverseDynamics, calculateMassMatrix); gravity is its ID at v = a = 0. Joints are
mapped by name (PyBullet orders its movable joints as the URDF lists them).
Pass: |ours - PyBullet| <= 1e-9 (1 + max |PyBullet|) on 20 samples per robot.

PyBullet's known limitation: its URDF importer diagonalises every inertia tensor with a Jacobi
iteration that stops at a relative threshold of 1e-6 (BulletUrdfImporter::getMassAndInertia:
threshold 1.0e-6, 30 iterations). Where a tensor has large products of inertia (the generated
chains), that costs PyBullet up to ~1e-8 relative in M and tau (1000 samples: see
docs/accuracy.md; gravity, which needs only masses and centres of mass, stays at ~1e-14), and
Pinocchio shows the same difference to PyBullet as casadyn. The proof that the difference is
PyBullet's: on the same chains rewritten with every tensor in its principal axes
(crosscheck.principal_axes_urdf, the same mechanics; casadyn gives identical numbers on both
files), PyBullet agrees to ~1e-14. crosscheck.PYBULLET_INERTIA_LIMITED lists the robots that miss 1e-9 on
the file as written (chains 9 and 35, outside CI's 1, 7, 30, 60); for them M and tau are
asserted at 1e-7 and their principal-axes file at 1e-12 (chain_9dof below).

Not compared, with the reason (PyBullet cannot represent them as casadyn does):
- talos_floating, solo12_floating, anymal_floating: floating base. PyBullet's
  calculateInverseDynamics of a floating body uses its own base-velocity convention; only
  useFixedBase bodies are compared. The same URDFs are compared with a fixed base (talos).
- mixed_joints: planar and floating joints (PyBullet's URDF reader has neither).
"""
import pytest

from oracles import crosscheck as peers  # tests/oracles/crosscheck.py

CASES = peers.ROBOTS + [peers.chain(n) for n in peers.CI_CHAINS + [9]]
EXCLUDED = {"talos_floating", "solo12_floating", "anymal_floating", "mixed_joints"}



def test_exclusions_are_the_ones_pybullet_cannot_represent():
    for robot in CASES:
        assert bool(peers.bullet_supports(robot)) == (robot.name in EXCLUDED), robot.name


@pytest.mark.parametrize("robot", [r for r in CASES if r.name not in EXCLUDED],
                         ids=lambda r: r.name)
def test_inverse_dynamics_and_mass_matrix_match_pybullet(robot):
    results = peers.bullet_results(robot, 20, seed=3)
    assert {r.function for r in results} == {"inverse_dynamics", "mass_matrix", "gravity"}
    bad = [str(r) for r in results if not r.ok()]  # 1e-9, or the documented limited bound
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("robot", [peers.chain(n) for n in (7, 9, 30)], ids=lambda r: r.name)
def test_principal_axes_chains_match_pybullet_closely(robot):
    """On the principal-axes rewrite Bullet's diagonalisation has nothing to do: 1e-12."""
    results = peers.bullet_results(robot, 20, seed=3, principal=True)
    bad = [str(r) for r in results if not r.ok(1e-12)]
    assert not bad, "\n".join(bad)
