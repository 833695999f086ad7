"""The `casadyn` command line: `info` and `eval` (docs/cli.md).

Run with the project's Python: .venv/bin/python -m pytest tests/cli
The binary is $CASADYN_BIN (tests/conftest.py's `casadyn` fixture; default build/casadyn).
"""
import json
import math

import numpy as np
import pytest

from oracles import crosscheck as peers  # tests/oracles/crosscheck.py

UR5_JOINTS = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
              "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"]


@pytest.fixture(scope="module")
def warn(models):
    """Two warnings, singular forward dynamics."""
    return str(models.corpus / "warn" / "lower_above_upper.urdf")


def lines(*samples):
    return "".join((s if isinstance(s, str) else json.dumps(s)) + "\n" for s in samples)


@pytest.fixture
def evaluate(casadyn, ur5):
    def run(function, *samples, urdf=ur5, options=()):
        """The outputs of `function` for each sample (which must all be good)."""
        r = casadyn("eval", urdf, "--function", function, *options, stdin=lines(*samples))
        assert r.returncode == 0, r.stderr
        return [json.loads(line) for line in r.stdout.splitlines()]
    return run


@pytest.fixture
def ur5_info(casadyn, ur5):
    def info(*options):
        r = casadyn("info", ur5, "--json", *options)
        assert r.returncode == 0, r.stderr
        return json.loads(r.stdout)  # stdout is exactly one JSON object
    return info


@pytest.fixture
def ur5_sampler(sampler, ur5_info):
    """The shared sampler on the UR5, seeded afresh for each test."""
    return sampler(ur5_info())


@pytest.fixture(scope="module")
def ur5_pinocchio():
    """Pinocchio's model of the same URDF, the independent reference (tests/oracles)."""
    return peers.PinocchioRobot(peers.robot_by_name("ur5_mod"))


@pytest.fixture
def random_state(ur5_sampler):
    """A UR5 state {q, v, a} (JSON-ready lists): q within the limits, v and a in [-1, 1]."""
    return ur5_sampler.state


@pytest.fixture
def bad_sample(casadyn, ur5):
    def run(function, line, urdf=ur5):
        r = casadyn("eval", urdf, "--function", function, stdin=line + "\n")
        assert r.returncode == 1
        assert r.stdout == ""
        assert r.stderr.startswith("stdin:1: error: "), r.stderr
        return r.stderr
    return run


# --- info --------------------------------------------------------------------------------

def test_info_json_ur5(ur5_info):
    info = ur5_info()
    assert info["robot"] == "ur5"
    assert info["floating_base"] is False
    assert info["gravity"] == [0, 0, -9.81]
    assert (info["nq"], info["nv"]) == (6, 6)
    assert [j["name"] for j in info["joints"]] == UR5_JOINTS
    for i, j in enumerate(info["joints"]):
        assert (j["type"], j["idx_q"], j["nq"], j["idx_v"], j["nv"]) == ("revolute", i, 1, i, 1)
        assert set(j) == {"name", "type", "idx_q", "nq", "idx_v", "nv", "lower", "upper",
                          "velocity", "effort", "damping", "friction", "armature"}
    pan = info["joints"][0]
    assert pan["lower"] == pytest.approx(-2 * math.pi)
    assert pan["upper"] == pytest.approx(2 * math.pi)
    assert (pan["velocity"], pan["effort"], pan["damping"], pan["friction"]) == (3.15, 150, 0, 0)
    assert [b["parent"] for b in info["bodies"]] == [-1, 0, 1, 2, 3, 4]
    assert [b["joint"] for b in info["bodies"]] == UR5_JOINTS
    assert info["bodies"][0] == {"name": "shoulder_link", "parent": -1,
                                 "joint": "shoulder_pan_joint",
                                 "joints": ["shoulder_pan_joint"], "mass": 3.7}
    frames = {f["name"]: f for f in info["frames"]}
    assert frames["base_link"]["body"] == -1
    assert frames["tool0"]["body"] == 5
    assert frames["tool0"]["xyz"] == pytest.approx([0, 0.0823, 0])
    assert frames["tool0"]["rpy"] == pytest.approx([-math.pi / 2, 0, 0])
    assert info["warnings"] == []


def test_info_floating(ur5_info):
    info = ur5_info("--floating")
    assert info["floating_base"] is True
    assert (info["nq"], info["nv"]) == (7 + 6, 6 + 6)
    root = info["joints"][0]
    assert (root["name"], root["type"]) == ("root_joint", "floating")
    assert (root["idx_q"], root["nq"], root["idx_v"], root["nv"]) == (0, 7, 0, 6)
    assert root["lower"] is None and root["effort"] is None
    assert (info["joints"][1]["idx_q"], info["joints"][1]["idx_v"]) == (7, 6)
    assert frames_body(info, "base_link") == 0


def frames_body(info, name):
    return next(f["body"] for f in info["frames"] if f["name"] == name)


def test_info_text(casadyn, ur5):
    r = casadyn("info", ur5)
    assert r.returncode == 0, r.stderr
    for word in ["ur5", "nq = 6, nv = 6", "tool0", "total", *UR5_JOINTS]:
        assert word in r.stdout
    assert r.stderr == ""


def test_info_warnings_on_stderr_and_in_json(casadyn, warn):
    r = casadyn("info", warn, "--json")
    assert r.returncode == 0, r.stderr
    info = json.loads(r.stdout)
    assert len(info["warnings"]) == 2
    assert r.stderr.splitlines() == info["warnings"]
    for w in info["warnings"]:
        assert w.startswith(warn + ":") and ": warning: " in w
    text = casadyn("info", warn)
    assert "singular" in text.stdout and text.stderr == r.stderr


def test_info_strict_makes_warnings_errors(casadyn, warn):
    r = casadyn("info", warn, "--strict")
    assert r.returncode == 1
    assert r.stderr.splitlines()[-1].startswith(warn + ":8: error: ")


def test_info_bad_urdf_names_file_and_line(casadyn, models):
    bad = str(models.corpus / "bad" / "xml_unclosed.urdf")
    r = casadyn("info", bad)
    assert r.returncode == 1
    assert r.stderr.startswith(bad + ":2: error: ")
    assert r.stdout == ""


def test_missing_file(casadyn):
    for command in (["info", "/no/such.urdf"], ["eval", "/no/such.urdf", "--function", "gravity"]):
        r = casadyn(*command)
        assert r.returncode == 1
        assert r.stderr.startswith("/no/such.urdf:") and "error:" in r.stderr


# --- eval --------------------------------------------------------------------------------

def test_eval_inverse_dynamics_identities(evaluate, random_state, ur5_pinocchio):
    # References: Pinocchio's rnea and crba; the identities tau = M a + c + g, FD(ID(a)) = a,
    # C v = c, T = 1/2 v^T M v, M symmetric positive definite (numpy's Cholesky).
    samples = [random_state() for _ in range(3)]
    taus = evaluate("inverse_dynamics", *samples)
    assert len(taus) == 3
    for s, out in zip(samples, taus):
        q, v, a = s["q"], s["v"], s["a"]
        tau = np.array(out["tau"])
        np.testing.assert_allclose(tau, ur5_pinocchio.evaluate("inverse_dynamics", s),
                                   rtol=0, atol=1e-9 * (1 + np.max(np.abs(tau))))
        [M] = evaluate("mass_matrix", {"q": q})
        [c] = evaluate("coriolis", {"q": q, "v": v})
        [g] = evaluate("gravity", {"q": q})
        M = np.array(M["M"])
        assert M.shape == (6, 6) and np.allclose(M, M.T)
        np.linalg.cholesky(M)  # raises LinAlgError unless positive definite
        np.testing.assert_allclose(M, ur5_pinocchio.evaluate("mass_matrix", s), rtol=0,
                                   atol=1e-10)
        assert np.allclose(M @ a + c["c"] + g["g"], tau, atol=1e-9)
        [fd] = evaluate("forward_dynamics", {"q": q, "v": v, "tau": tau.tolist()})
        [fd_crba] = evaluate("forward_dynamics_crba", {"q": q, "v": v, "tau": tau.tolist()})
        assert np.allclose(fd["a"], a, atol=1e-8) and np.allclose(fd_crba["a"], a, atol=1e-8)
        [C] = evaluate("coriolis_matrix", {"q": q, "v": v})
        assert np.allclose(np.array(C["C"]) @ v, c["c"], atol=1e-9)
        [T] = evaluate("kinetic_energy", {"q": q, "v": v})
        assert isinstance(T["T"], float) and T["T"] == pytest.approx(0.5 * np.dot(v, M @ v))


def test_eval_full_precision(evaluate, random_state, ur5):
    # Outputs round-trip: the same sample twice gives bit-identical numbers, printed in full.
    # Reference: the Python package's inverse_dynamics (the same numeric C++ code with no text
    # in between), bit for bit: any rounding in the printing shows.
    import casadyn
    s = random_state()
    a, b = evaluate("inverse_dynamics", s, s)
    assert a == b
    assert any(len(repr(x)) > 12 for x in a["tau"])
    direct = casadyn.Robot(ur5).inverse_dynamics(*(np.array(s[k]) for k in ("q", "v", "a")))
    assert a["tau"] == direct.tolist()


def test_eval_fext(evaluate, random_state, ur5_sampler, ur5_pinocchio):
    # References: Pinocchio's rnea and aba with the wrenches (each in its link frame, about
    # its origin); tau_fext = tau - sum_b J_b^T f_b with J_b the local Jacobian of body b's
    # link; and the FD(ID) round trip.
    s = random_state()
    zero = [[0.0] * 6] * 6
    [plain] = evaluate("inverse_dynamics", s)
    [with_zero] = evaluate("inverse_dynamics_fext", {**s, "f_ext": zero})
    assert np.allclose(plain["tau"], with_zero["tau"])
    f_ext = ur5_sampler.f_ext().tolist()
    [tau] = evaluate("inverse_dynamics_fext", {**s, "f_ext": f_ext})
    np.testing.assert_allclose(
        tau["tau"], ur5_pinocchio.evaluate("inverse_dynamics_fext", {**s, "f_ext": f_ext}),
        rtol=0, atol=1e-9 * (1 + np.max(np.abs(tau["tau"]))))
    bodies = [b["name"] for b in ur5_pinocchio.info["bodies"]]
    expected = np.array(plain["tau"])
    for body, f in zip(bodies, f_ext):
        [J] = evaluate(f"jacobian_local:{body}", {"q": s["q"]})
        expected -= np.array(J["J"]).T @ f
    np.testing.assert_allclose(tau["tau"], expected, rtol=0, atol=1e-10)
    [a] = evaluate("forward_dynamics_fext",
                   {"q": s["q"], "v": s["v"], "tau": tau["tau"], "f_ext": f_ext})
    assert np.allclose(a["a"], s["a"], atol=1e-8)
    fd_ref = ur5_pinocchio.evaluate("forward_dynamics_fext",
                                    {"q": s["q"], "v": s["v"], "tau": tau["tau"], "f_ext": f_ext})
    np.testing.assert_allclose(a["a"], fd_ref, rtol=0, atol=1e-8)


def rotation_vee(W):
    """The vector w of a skew-symmetric W = [w]x (its antisymmetric part, for a difference)."""
    A = 0.5 * (W - W.T)
    return np.array([A[2, 1], A[0, 2], A[1, 0]])


def test_eval_kinematics_shapes(evaluate, random_state, ur5_pinocchio):
    # References: Pinocchio (oMf, centerOfMass, computePotentialEnergy); the Jacobians against
    # central differences of the pose; U = -m_total g . com (DESIGN.md); M's identity for T.
    q = random_state()["q"]
    [pose] = evaluate("pose_tool0", {"q": q})
    T = np.array(pose["T"])
    assert T.shape == (4, 4) and T[3].tolist() == [0, 0, 0, 1]
    assert np.allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3))
    np.testing.assert_allclose(T, ur5_pinocchio.evaluate("pose", {"q": q}, "tool0"),
                               rtol=0, atol=1e-9)
    h = 1e-6
    steps = [np.array(q) + s * h * e for e in np.eye(6) for s in (1, -1)]
    poses = [np.array(p["T"]) for p in evaluate("pose_tool0", *[{"q": x.tolist()} for x in steps])]
    R = T[:3, :3]
    world, local = np.zeros((6, 6)), np.zeros((6, 6))
    for k in range(6):
        plus, minus = poses[2 * k], poses[2 * k + 1]
        dp = (plus[:3, 3] - minus[:3, 3]) / (2 * h)
        dR = (plus[:3, :3] - minus[:3, :3]) / (2 * h)
        world[:, k] = np.concatenate([dp, rotation_vee(dR @ R.T)])
        local[:, k] = np.concatenate([R.T @ dp, rotation_vee(R.T @ dR)])
    for name, reference in (("jacobian_tool0", world), ("jacobian_local_tool0", local)):
        [J] = evaluate(name, {"q": q})
        J = np.array(J["J"])
        assert J.shape == (6, 6)
        np.testing.assert_allclose(J, reference, rtol=0, atol=1e-8, err_msg=name)
    [com] = evaluate("center_of_mass", {"q": q})
    assert len(com["com"]) == 3
    np.testing.assert_allclose(com["com"], ur5_pinocchio.evaluate("center_of_mass", {"q": q}),
                               rtol=0, atol=1e-10)
    [U] = evaluate("potential_energy", {"q": q})
    assert isinstance(U["U"], float)
    m_total = sum(b["mass"] for b in ur5_pinocchio.info["bodies"])
    assert U["U"] == pytest.approx(m_total * 9.81 * com["com"][2], rel=1e-12, abs=1e-12)
    assert U["U"] == pytest.approx(
        float(ur5_pinocchio.evaluate("potential_energy", {"q": q})), rel=1e-9, abs=1e-9)


def test_eval_gravity_option(evaluate, random_state):
    q = {"q": random_state()["q"]}
    [g] = evaluate("gravity", q, options=["--gravity", 0, 0, 0])
    assert g["g"] == [0] * 6
    [U] = evaluate("potential_energy", q, options=["--gravity", 0, 0, 0])
    assert U["U"] == 0
    [g1] = evaluate("gravity", q, options=["--gravity", 0, 0, -1])
    [g2] = evaluate("gravity", q)
    assert np.allclose(np.array(g1["g"]) * 9.81, g2["g"])
    # Reference: Pinocchio with model.gravity tilted to the same vector
    tilted = (1.5, -2.0, -7.0)
    [g3] = evaluate("gravity", q, options=["--gravity", *tilted])
    pin_tilted = peers.PinocchioRobot(peers.robot_by_name("ur5_mod"), gravity=tilted)
    np.testing.assert_allclose(g3["g"], pin_tilted.evaluate("gravity", q), rtol=0, atol=1e-9)


def quaternion_rotation(x, y, z, w):
    """The rotation matrix of a unit quaternion (x, y, z, w), DESIGN.md's order."""
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def test_eval_floating(evaluate, ur5_sampler, ur5_info):
    # References, closed forms of the floating UR5 at rest (v = 0): the base rows of g are the
    # total weight and its moment about the base origin, in the base frame (nv = [linear,
    # angular] in the child frame, DESIGN.md): g_lin = m R^T (0, 0, 9.81), g_ang = R^T ((c - p)
    # x m (0, 0, 9.81)); the joint rows are the fixed-base arm's gravity under gravity R^T g;
    # the com is the arm's (fixed-base) com moved by the base pose, with base_link's 4 kg at
    # its origin; and g = ID(q, 0, 0).
    info = ur5_info("--floating")
    m_total = sum(b["mass"] for b in info["bodies"])
    m_base = next(b["mass"] for b in info["bodies"] if b["name"] == "base_link")
    rng = np.random.default_rng(17)
    quat = rng.normal(size=4)
    quats = [np.array([0.0, 0, 0, 1]), quat / np.linalg.norm(quat)]
    for quat in quats:
        p = np.array([0.1, 0.2, 0.3])
        joints = ur5_sampler.q()
        q = np.concatenate([p, quat, joints]).tolist()
        R = quaternion_rotation(*quat)
        [g] = evaluate("gravity", {"q": q}, options=["--floating"])
        g = np.array(g["g"])
        assert g.shape == (12,)
        [c] = evaluate("center_of_mass", {"q": q}, options=["--floating"])
        [c_arm] = evaluate("center_of_mass", {"q": joints.tolist()})
        c = np.array(c["com"])
        np.testing.assert_allclose(
            c, p + (m_total - m_base) / m_total * (R @ np.array(c_arm["com"])),
            rtol=0, atol=1e-12)
        weight = m_total * np.array([0, 0, 9.81])
        np.testing.assert_allclose(g[:3], R.T @ weight, rtol=0, atol=1e-10)
        np.testing.assert_allclose(g[3:6], R.T @ np.cross(c - p, weight), rtol=0, atol=1e-10)
        [g_arm] = evaluate("gravity", {"q": joints.tolist()},
                           options=["--gravity", *map(repr, map(float, R.T @ [0, 0, -9.81]))])
        np.testing.assert_allclose(g[6:], g_arm["g"], rtol=0, atol=1e-10)
        [tau] = evaluate("inverse_dynamics", {"q": q, "v": [0.0] * 12, "a": [0.0] * 12},
                         options=["--floating"])
        np.testing.assert_allclose(g, tau["tau"], rtol=0, atol=1e-12)


def test_eval_empty_lines_skipped_but_counted(casadyn, random_state, ur5):
    good = json.dumps(random_state())
    r = casadyn("eval", ur5, "--function", "inverse_dynamics", stdin=f"\n{good}\n   \n{good}\n")
    assert r.returncode == 0, r.stderr
    assert len(r.stdout.splitlines()) == 2
    r = casadyn("eval", ur5, "--function", "inverse_dynamics", stdin=f"{good}\n\n{{\n")
    assert r.returncode == 1 and r.stderr.startswith("stdin:3: error: ")



def test_bad_sample_after_good_ones(casadyn, random_state, ur5):
    good = random_state()
    bad = {**good, "q": good["q"][:5]}
    r = casadyn("eval", ur5, "--function", "inverse_dynamics",
                stdin=lines(good, good, bad, good))
    assert r.returncode == 1
    out = r.stdout.splitlines()
    assert len(out) == 2 and all("tau" in json.loads(line) for line in out)
    assert r.stderr.startswith("stdin:3: error: ")


def test_non_finite(random_state, bad_sample):
    s = random_state()
    text = json.dumps(s).replace(str(s["q"][0]), "1e999", 1)
    assert "1e999" in text
    assert "finite" in bad_sample("inverse_dynamics", text)
    assert "finite" in bad_sample("gravity", '{"q": [0, 0, 0, 0, 0, -1e400]}')


def test_wrong_length_and_type(random_state, bad_sample):
    s = random_state()
    assert "'v'" in bad_sample("inverse_dynamics", json.dumps({**s, "v": s["v"] + [0]}))
    assert "'a'" in bad_sample("inverse_dynamics", json.dumps({**s, "a": 1.0}))
    assert "'q'" in bad_sample("inverse_dynamics", json.dumps({**s, "q": s["q"][:5] + ["x"]}))
    assert "'q'" in bad_sample("inverse_dynamics", json.dumps({**s, "q": s["q"][:5] + [True]}))
    assert "'q'" in bad_sample("inverse_dynamics", json.dumps({**s, "q": s["q"][:5] + [None]}))
    assert "f_ext" in bad_sample("inverse_dynamics_fext", json.dumps({**s, "f_ext": [[0] * 6] * 5}))
    assert "f_ext" in bad_sample("inverse_dynamics_fext", json.dumps({**s, "f_ext": [[0] * 5] * 6}))
    bad_sample("inverse_dynamics", "[1, 2, 3]")


def test_missing_and_unknown_input(random_state, bad_sample):
    s = random_state()
    only_qv = json.dumps({"q": s["q"], "v": s["v"]})
    assert "missing input 'a'" in bad_sample("inverse_dynamics", only_qv)
    assert "unknown input 'tau'" in bad_sample("inverse_dynamics", json.dumps({**s, "tau": s["a"]}))


def test_broken_json(bad_sample):
    assert "JSON" in bad_sample("inverse_dynamics", '{"q": [0, 0, 0, 0, 0, 0], "v": [')
    bad_sample("gravity", "not json")


def test_unknown_function(casadyn, ur5):
    r = casadyn("eval", ur5, "--function", "no_such_function")
    assert r.returncode == 2
    assert "no_such_function" in r.stderr
    for name in ("inverse_dynamics", "mass_matrix", "pose_tool0", "jacobian_local_tool0"):
        assert name in r.stderr.split()
    assert casadyn("eval", ur5, "--function", "pose_no_such_frame").returncode == 2


def test_forward_dynamics_on_singular_model(casadyn, evaluate, warn):
    for function in ("forward_dynamics", "forward_dynamics_crba", "forward_dynamics_fext"):
        r = casadyn("eval", warn, "--function", function, stdin='{"q":[0],"v":[0],"tau":[0]}\n')
        assert r.returncode == 1
        assert r.stdout == ""
        assert "singular" in r.stderr.splitlines()[-1] and "'j'" in r.stderr
    [M] = evaluate("mass_matrix", {"q": [0]}, urdf=warn)  # other functions still work
    assert M == {"M": [[0]]}


@pytest.mark.parametrize("args", [
    [],
    ["frobnicate"],
    ["info"],
    ["info", "UR5", "--no-such-option"],
    ["eval", "UR5"],
    ["eval", "UR5", "--function"],
    ["eval", "UR5", "--function", "gravity", "--gravity", "0", "0"],
    ["eval", "UR5", "--function", "gravity", "--gravity", "0", "0", "x"],
])
def test_bad_usage(args, casadyn, ur5):
    assert casadyn(*(ur5 if a == "UR5" else a for a in args)).returncode == 2


def test_help_and_version(casadyn):
    assert casadyn("--help").returncode == 0
    assert casadyn("eval", "--help").returncode == 0
    r = casadyn("--version")
    assert r.returncode == 0 and r.stdout.strip() == "0.2.0"
