"""Reduced models (issue 13 item 5): `--lock JOINT=VALUE,...` against Pinocchio 4.1's
`buildReducedModel(model, [joint ids], q_ref)` (crosscheck.PinocchioRobot builds it where
Robot.lock is given; q_ref holds the locked values, the neutral q elsewhere), and against
casadyn's own full model with those joints held.

Robots: Panda with both fingers locked (prismatic joints; the finger links are frames of the
hand body at origin * X_J(value)), and Talos floating with the head, the left arm and both
grippers locked at non-zero values (revolute joints; frames on the locked links).

Pass: |ours - Pinocchio| <= 1e-9 (1 + max |Pinocchio|) for every catalogue function
pinocchio_results compares (Panda) or the dynamics functions and the frame kinds (Talos);
locked == held to 1e-9 (1 + max |ref|): the full model's ID at q with the locked entries at
their values and v = a = 0 there, restricted to the free joints' rows; M the free rows and
columns; frame poses equal.
"""
import numpy as np
import pytest

from oracles import crosscheck as c  # tests/oracles/crosscheck.py

PANDA = c.robot_by_name("panda")
TALOS = c.robot_by_name("talos_floating")
PANDA_LOCK = (("panda_finger_joint1", 0.02), ("panda_finger_joint2", 0.03))
TALOS_LOCK = (("head_1_joint", 0.3), ("head_2_joint", -0.2), ("arm_left_1_joint", 0.4),
              ("arm_left_2_joint", 0.5), ("arm_left_3_joint", -0.3), ("arm_left_4_joint", -1.0),
              ("arm_left_5_joint", 0.2), ("arm_left_6_joint", 0.1), ("arm_left_7_joint", -0.1),
              ("gripper_left_joint", -0.5), ("gripper_right_joint", -0.2))
LOCKED = {
    "panda": c.Robot("panda_fingers_locked", PANDA.path, False, PANDA_LOCK),
    "talos": c.Robot("talos_floating_locked", TALOS.path, True, TALOS_LOCK),
}
TALOS_FUNCTIONS = ["inverse_dynamics", "inverse_dynamics_fext", "forward_dynamics",
                   "forward_dynamics_crba", "mass_matrix", "coriolis_matrix", "gravity",
                   "kinetic_energy", "potential_energy", "center_of_mass",
                   "centroidal_momentum_matrix"]
TOL = 1e-9


def assert_close(ours, ref, what, tol=TOL):
    ours, ref = np.asarray(ours), np.asarray(ref)
    assert ours.shape == ref.shape, f"{what}: shape {ours.shape} vs {ref.shape}"
    err = np.max(np.abs(ours - ref)) if ref.size else 0.0
    assert err <= tol * (1 + np.max(np.abs(ref), initial=0.0)), f"{what}: {err:.3e}"


@pytest.mark.parametrize("name", ["panda", "talos"])
def test_locked_model_matches_pinocchio_reduced_model(name):
    robot = LOCKED[name]
    full = c.info(robot.path, robot.floating)
    reduced = c.info(robot.path, robot.floating, tuple(robot.options()))
    assert reduced["nv"] == full["nv"] - len(robot.lock)
    assert {j["name"] for j in reduced["joints"]}.isdisjoint(j for j, _ in robot.lock)
    assert reduced["model_options"] == {"lock": dict(robot.lock), "mimic": False}
    results = c.pinocchio_results(robot, 3, seed=41,
                                  functions=TALOS_FUNCTIONS if name == "talos" else None)
    compared = {r.function.split(":")[0] for r in results}
    assert {"inverse_dynamics", "mass_matrix", "forward_dynamics", "pose", "jacobian"} <= compared
    if name == "talos":  # and the frames of locked links (Panda's: every link)
        pr = c.PinocchioRobot(robot)
        samples = c.make_samples(pr.info, 3, seed=42)
        for frame in ("arm_left_7_link", "head_2_link", "gripper_left_fingertip_3_link"):
            for kind in ("pose", "jacobian", "jacobian_local", "velocity", "acceleration"):
                fn = f"{kind}:{frame}"
                ours = c.evaluate(robot.path, fn, [c.inputs_of(fn, s) for s in samples], True,
                                  options=robot.options())
                results.append(c.compare(robot.name, fn, "pinocchio",
                                         [o[c.output_of(kind)] for o in ours],
                                         [pr.evaluate(kind, s, frame) for s in samples]))
    bad = [str(r) for r in results if not r.ok()]
    assert not bad, "\n".join(bad)


def full_state(full: dict, reduced: dict, lock: dict, s: dict):
    """The full model's q, v, a with the locked joints at their values and v = a = 0 there;
    and the full v indices of the reduced model's v entries."""
    q, v, a = np.zeros(full["nq"]), np.zeros(full["nv"]), np.zeros(full["nv"])
    free_rows = np.zeros(reduced["nv"], dtype=int)
    by_name = {j["name"]: j for j in reduced["joints"]}
    for j in full["joints"]:
        if j["name"] in lock:
            q[j["idx_q"]] = lock[j["name"]]
            continue
        r = by_name[j["name"]]
        q[j["idx_q"]:j["idx_q"] + j["nq"]] = s["q"][r["idx_q"]:r["idx_q"] + r["nq"]]
        for key, x in (("v", v), ("a", a)):
            x[j["idx_v"]:j["idx_v"] + j["nv"]] = s[key][r["idx_v"]:r["idx_v"] + r["nv"]]
        free_rows[r["idx_v"]:r["idx_v"] + r["nv"]] = range(j["idx_v"], j["idx_v"] + j["nv"])
    return q, v, a, free_rows


@pytest.mark.parametrize("name", ["panda", "talos"])
def test_locked_model_equals_full_model_held(name):
    robot = LOCKED[name]
    options = robot.options()
    full = c.info(robot.path, robot.floating)
    reduced = c.info(robot.path, robot.floating, tuple(options))
    lock = dict(robot.lock)
    samples = c.make_samples(reduced, 3, seed=43)
    held = [full_state(full, reduced, lock, s) for s in samples]
    frame = {"panda": "panda_leftfinger", "talos": "arm_left_7_link"}[name]

    def ev(fn, inputs, opts):
        return c.evaluate(robot.path, fn, inputs, robot.floating, options=opts)

    ours = ev("inverse_dynamics", [{k: s[k] for k in "qva"} for s in samples], options)
    ref = ev("inverse_dynamics", [{"q": q, "v": v, "a": a} for q, v, a, _ in held], [])
    for o, r, (_, _, _, rows) in zip(ours, ref, held):
        assert_close(o["tau"], r["tau"][rows], f"{name} inverse_dynamics locked vs held")
    ours = ev("mass_matrix", [{"q": s["q"]} for s in samples], options)
    ref = ev("mass_matrix", [{"q": q} for q, _, _, _ in held], [])
    for o, r, (_, _, _, rows) in zip(ours, ref, held):
        assert_close(o["M"], r["M"][np.ix_(rows, rows)], f"{name} mass_matrix locked vs held")
    ours = ev(f"pose:{frame}", [{"q": s["q"]} for s in samples], options)
    ref = ev(f"pose:{frame}", [{"q": q} for q, _, _, _ in held], [])
    for o, r in zip(ours, ref):
        assert_close(o["T"], r["T"], f"{name} pose:{frame} locked vs held")
