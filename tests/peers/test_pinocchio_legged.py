"""The legged-robot functions (issue 13) against Pinocchio 4.1 and against identities.

Values: test_pinocchio_crosscheck.py compares every catalogue kind, these included, on every
robot of crosscheck.ROBOTS (Solo12, ANYmal and Talos floating, Panda, mixed_joints, ...);
here the same comparison on a random floating tree (fixed seed: branching, revolute and
prismatic joints on random axes, random inertias, fixed links). Pinocchio's functions
(crosscheck.PinocchioRobot): getFrameVelocity, getFrameClassicalAcceleration,
getFrameJacobianTimeVariation (LOCAL_WORLD_ALIGNED for the unsuffixed names, LOCAL for
_local), centerOfMass(q, v), jacobianCenterOfMass, computeCentroidalMomentum,
computeCentroidalMap, computeCentroidalMapTimeVariation.

Identities (casadyn alone, central differences along q (+) t v with casadyn's integrate):
J-dot = dJ/dt and dAg = dAg/dt; h = Ag v, vcom = Jcom v, twist = J v, the classical
acceleration = J a + J-dot v. Derivatives through CasADi's AD (`eval` on
`velocity:FRAME:derivatives` and `centroidal_momentum_derivatives`): dtwist_dv = Pinocchio's
Jacobian, dtwist_dq = central differences of Pinocchio's getFrameVelocity, dh_dv = Ag.
`generate --functions` writes them (the .casadi files equal `eval`), and they are not in the
default set.

Pass: |ours - Pinocchio| <= 1e-9 (1 + max |Pinocchio|); finite differences (h = 1e-6)
1e-7 (1 + max |ref|).
"""
import json
import xml.etree.ElementTree as ET

import casadi as ca
import numpy as np
import pytest

from oracles import crosscheck as c  # tests/oracles/crosscheck.py

FRAME_KINDS = ["velocity", "velocity_local", "acceleration", "acceleration_local",
               "jacobian_dot", "jacobian_dot_local"]
CENTROIDAL = ["center_of_mass_velocity", "center_of_mass_jacobian", "centroidal_momentum",
              "centroidal_momentum_matrix", "centroidal_momentum_matrix_dot"]
FEET = {"solo12_floating": "FL_FOOT", "anymal_floating": "LF_FOOT", "panda": "panda_hand"}
H = 1e-6
FD_TOL = 1e-7


def random_tree(path, seed=2026, n=9):
    """A random tree URDF: n moving links, each hung from a random earlier one, revolute or
    prismatic on a random axis, random origins and inertias; a fixed tool link on two of them."""
    rng = np.random.default_rng(seed)
    robot = ET.Element("robot", name="random_tree")

    def text(x):
        return " ".join(repr(float(y)) for y in np.atleast_1d(x))

    def link(name, inertial=True):
        e = ET.SubElement(robot, "link", name=name)
        if inertial:
            i = ET.SubElement(e, "inertial")
            ET.SubElement(i, "mass", value=text(rng.uniform(0.2, 3.0)))
            ET.SubElement(i, "origin", xyz=text(rng.uniform(-0.1, 0.1, 3)),
                          rpy=text(rng.uniform(-1, 1, 3)))
            d = rng.uniform(0.01, 0.1, 3)
            ET.SubElement(i, "inertia", ixx=text(d[0] + d[1]), iyy=text(d[1] + d[2]),
                          izz=text(d[0] + d[2]), ixy=text(0.1 * d[0]), ixz="0", iyz="0")

    def joint(name, kind, parent, child):
        e = ET.SubElement(robot, "joint", name=name, type=kind)
        ET.SubElement(e, "parent", link=parent)
        ET.SubElement(e, "child", link=child)
        ET.SubElement(e, "origin", xyz=text(rng.uniform(-0.3, 0.3, 3)),
                      rpy=text(rng.uniform(-1, 1, 3)))
        axis = rng.normal(size=3)
        ET.SubElement(e, "axis", xyz=text(axis / np.linalg.norm(axis)))
        if kind != "fixed":
            ET.SubElement(e, "limit", lower="-2", upper="2", effort="10", velocity="1")

    link("base")
    for k in range(1, n + 1):
        link(f"l{k}")
        kind = "prismatic" if rng.uniform() < 0.25 else "revolute"
        joint(f"j{k}", kind, "base" if k == 1 else f"l{int(rng.integers(0, k)) or 1}", f"l{k}")
    for k in (3, n):
        link(f"tool{k}", inertial=False)
        joint(f"t{k}", "fixed", f"l{k}", f"tool{k}")
    ET.ElementTree(robot).write(path)
    return path


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    path = random_tree(tmp_path_factory.mktemp("tree") / "random_tree.urdf")
    return c.Robot("random_tree_floating", path, True)


def test_random_tree_matches_pinocchio(tree):
    results = c.pinocchio_results(tree, 10, seed=21, functions=CENTROIDAL)
    compared = {r.function.split(":")[0] for r in results}
    assert set(FRAME_KINDS + CENTROIDAL) <= compared
    bad = [str(r) for r in results if not r.ok()]
    assert not bad, "\n".join(bad)


def fd_along_v(robot, function, out, s):
    """d/dt of casadyn's `function` output at q (+) t v, t = 0, by central differences."""
    plus, minus = (c.evaluate(robot.path, "integrate", [{"q": s["q"], "dv": sign * H * s["v"]}],
                              robot.floating)[0]["q_next"] for sign in (1, -1))
    values = c.evaluate(robot.path, function, [{"q": plus}, {"q": minus}], robot.floating)
    return (values[0][out] - values[1][out]) / (2 * H)


def assert_close(ours, ref, tol, what):
    err = np.max(np.abs(np.asarray(ours) - np.asarray(ref)))
    assert err <= tol * (1 + np.max(np.abs(ref))), f"{what}: {err:.3e}"


@pytest.mark.parametrize("name", ["solo12_floating", "anymal_floating", "panda"])
def test_identities(name):
    robot = c.robot_by_name(name)
    info = c.info(robot.path, robot.floating)
    foot = FEET[name]
    for s in c.make_samples(info, 3, seed=31):
        one = lambda fn, keys=("q", "v"): c.evaluate(  # noqa: E731
            robot.path, fn, [{k: s[k] for k in keys}], robot.floating)[0]
        for local in ("", "_local"):
            dJ = one(f"jacobian_dot{local}:{foot}")["dJ"]
            assert_close(dJ, fd_along_v(robot, f"jacobian{local}:{foot}", "J", s), FD_TOL,
                         f"{name} jacobian_dot{local} vs d/dt J")
        J = one(f"jacobian:{foot}", ("q",))["J"]
        assert_close(one(f"velocity:{foot}")["twist"], J @ s["v"], 1e-12, "twist = J v")
        acc = one(f"acceleration:{foot}", ("q", "v", "a"))["acceleration"]
        assert_close(acc, J @ s["a"] + one(f"jacobian_dot:{foot}")["dJ"] @ s["v"], 1e-12,
                     "classical acceleration = J a + J-dot v")
        Ag = one("centroidal_momentum_matrix", ("q",))["Ag"]
        assert_close(one("centroidal_momentum")["h"], Ag @ s["v"], 1e-12, "h = Ag v")
        Jcom = one("center_of_mass_jacobian", ("q",))["Jcom"]
        assert_close(one("center_of_mass_velocity")["vcom"], Jcom @ s["v"], 1e-12,
                     "vcom = Jcom v")
        assert_close(one("centroidal_momentum_matrix_dot")["dAg"],
                     fd_along_v(robot, "centroidal_momentum_matrix", "Ag", s), FD_TOL,
                     f"{name} dAg vs d/dt Ag")


def test_derivatives_through_ad_match_pinocchio():
    robot = c.robot_by_name("solo12_floating")
    pr = c.PinocchioRobot(robot)
    pin, m, d = pr.pin, pr.model, pr.data
    foot = FEET[robot.name]
    fid = pr.frame_id(foot)
    samples = c.make_samples(pr.info, 2, seed=41)
    ours = c.evaluate(robot.path, f"velocity:{foot}:derivatives",
                      [{"q": s["q"], "v": s["v"]} for s in samples], True)
    centroidal = c.evaluate(robot.path, "centroidal_momentum_derivatives",
                            [{"q": s["q"], "v": s["v"]} for s in samples], True)
    for s, o, h in zip(samples, ours, centroidal):
        q, v = pr.q(s["q"]), pr.v(s["v"])
        J = pr.evaluate("jacobian", s, foot)
        assert_close(o["dtwist_dv"], J, c.TOL, "dtwist_dv = J")

        def twist(qq):
            pin.forwardKinematics(m, d, qq, v)
            return pin.getFrameVelocity(m, d, fid, pin.LOCAL_WORLD_ALIGNED).vector.copy()
        columns = []
        for k in range(m.nv):  # casadyn's v index k is Pinocchio's v_map[k]
            e = np.zeros(m.nv)
            e[pr.v_map[k]] = H
            columns.append((twist(pin.integrate(m, q, e)) - twist(pin.integrate(m, q, -e)))
                           / (2 * H))
        assert_close(o["dtwist_dq"], np.array(columns).T, FD_TOL, "dtwist_dq vs Pinocchio FD")
        assert_close(h["dh_dv"], pr.evaluate("centroidal_momentum_matrix", s), c.TOL, "dh_dv = Ag")


def test_generate_writes_them_when_named_only(tmp_path, casadyn):
    robot = c.robot_by_name("solo12_floating")
    foot = FEET[robot.name]
    names = [f"{k}:{foot}" for k in FRAME_KINDS] + CENTROIDAL
    casadyn.ok("generate", "--no-derivative-symbols", robot.path, "--floating", "--out", tmp_path, "--no-compile",
               "--functions", ",".join(names), timeout=300)
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    assert [f["spelling"] for f in manifest["functions"]] == names
    s = c.make_samples(c.info(robot.path, True), 1, seed=51)[0]
    for entry in manifest["functions"]:
        f = ca.Function.load(str(tmp_path / entry["file"]))
        inputs = {n: np.asarray(s[n]) for n in f.name_in()}
        numeric = c.evaluate(robot.path, entry["spelling"], [inputs], True)[0]
        for out in f.name_out():
            assert_close(np.array(f.call(inputs)[out]).reshape(numeric[out].shape), numeric[out],
                         1e-12, entry["spelling"])
    catalogue = c.catalogue()
    assert not any(catalogue[k]["default"] for k in FRAME_KINDS + CENTROIDAL)


FEXT_FRAMES = {"solo12_floating": ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"],
               "anymal_floating": ["LF_FOOT", "RH_FOOT", "base"],
               "panda": ["panda_hand", "panda_link0", "panda_hand"]}


@pytest.mark.parametrize("name", sorted(FEXT_FRAMES))
def test_fext_frames_match_pinocchio(name):
    """inverse/forward_dynamics_fext_frames with wrenches [f; n] at frames (world axes, n
    about the frame origin) against Pinocchio's rnea / aba with each wrench moved to its
    joint's frame (oMi^-1 of the wrench about the world origin), and against
    RNEA(q, v, a) - sum_j J_j^T w_j (J_j Pinocchio's LOCAL_WORLD_ALIGNED frame Jacobian). A link
    fixed to the world (panda_link0) takes its wrench without effect; a frame twice adds up."""
    robot = c.robot_by_name(name)
    pr = c.PinocchioRobot(robot)
    pin, m, d = pr.pin, pr.model, pr.data
    frames = FEXT_FRAMES[name]
    rng = np.random.default_rng(61)
    samples = c.make_samples(pr.info, 4, seed=62, tau=True)
    for s in samples:
        s["f_frames"] = rng.uniform(-20, 20, (len(frames), 6))
    args = ["--fext-frames", ",".join(frames)]
    flo = ["--floating"] if robot.floating else []

    def ours(fn, keys):
        stdin = "".join(json.dumps({k: np.asarray(s[k]).tolist() for k in keys}) + "\n"
                        for s in samples)
        r = c._run(["eval", str(robot.path), "--function", fn, *flo, *args], stdin)
        return [{k: np.asarray(v) for k, v in json.loads(line).items()}
                for line in r.splitlines()]

    tau_ours = ours("inverse_dynamics_fext_frames", ("q", "v", "a", "f_frames"))
    a_ours = ours("forward_dynamics_fext_frames", ("q", "v", "tau", "f_frames"))
    for s, t, a in zip(samples, tau_ours, a_ours):
        q, v = pr.q(s["q"]), pr.v(s["v"])
        pin.framesForwardKinematics(m, d, q)
        fext = [pin.Force.Zero() for _ in range(m.njoints)]
        jt = np.zeros(m.nv)
        for link, w in zip(frames, s["f_frames"]):
            fid = pr.frame_id(link)
            jid = m.frames[fid].parentJoint
            at_origin = pin.SE3(np.eye(3), d.oMf[fid].translation).act(pin.Force(w))
            fext[jid] = fext[jid] + d.oMi[jid].actInv(at_origin)
            jt += pr.evaluate("jacobian", s, link).T @ w
        tau_ref = pr.vec(pin.rnea(m, d, q, v, pr.v(s["a"]), fext))
        assert_close(t["tau"], tau_ref, c.TOL, f"{name} inverse_dynamics_fext_frames")
        assert_close(t["tau"], pr.evaluate("inverse_dynamics", s) - jt, c.TOL,
                     f"{name} ID - J^T w")
        a_ref = pr.vec(pin.aba(m, d, q, v, pr.v(s["tau"]), fext, pin.Convention.LOCAL))
        assert_close(a["a"], a_ref, c.TOL, f"{name} forward_dynamics_fext_frames")


def test_fext_frames_need_the_option_and_generate_takes_it(tmp_path, casadyn):
    robot = c.robot_by_name("solo12_floating")
    r = casadyn("eval", robot.path, "--floating", "--function", "inverse_dynamics_fext_frames")
    assert r.returncode == 2 and "--fext-frames" in r.stderr, r.stderr
    r = casadyn("eval", robot.path, "--floating", "--function", "inverse_dynamics_fext_frames",
                "--fext-frames", "FL_FOOT,no_such_link")
    assert r.returncode == 2 and "no_such_link" in r.stderr, r.stderr
    r = casadyn("generate", "--no-derivative-symbols", robot.path, "--floating", "--out", tmp_path / "none",
                "--no-compile", "--functions", "forward_dynamics_fext_frames")
    assert r.returncode == 2 and "--fext-frames" in r.stderr, r.stderr
    frames = ["FL_FOOT", "HR_FOOT"]
    casadyn.ok("generate", "--no-derivative-symbols", robot.path, "--floating", "--out", tmp_path, "--no-compile",
               "--fext-frames", ",".join(frames), "--functions",
               "inverse_dynamics_fext_frames,forward_dynamics_fext_frames", timeout=300)
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    assert manifest["fext_frames"] == frames
    s = c.make_samples(c.info(robot.path, True), 1, seed=63, tau=True)[0]
    s["f_frames"] = np.random.default_rng(64).uniform(-5, 5, (2, 6))
    for entry in manifest["functions"]:
        assert entry["inputs"][-1] == {"name": "f_frames", "rows": 6, "cols": 2}
        f = ca.Function.load(str(tmp_path / entry["file"]))
        inputs = {n: np.asarray(s[n]) for n in f.name_in()}
        inputs["f_frames"] = s["f_frames"].T  # 6 x k: column j is frame j's wrench
        stdin = json.dumps({n: np.asarray(s[n]).tolist() for n in f.name_in()}) + "\n"
        numeric = json.loads(casadyn.ok("eval", robot.path, "--floating", "--function",
                                        entry["name"], "--fext-frames", ",".join(frames),
                                        stdin=stdin))
        out = f.name_out()[0]
        assert_close(np.array(f.call(inputs)[out]).ravel(), numeric[out], 1e-12, entry["name"])


CONTACTS = {"solo12_floating": ["FL_FOOT:3d", "FR_FOOT:3d", "HL_FOOT:3d", "HR_FOOT:3d"],
            "anymal_floating": ["LF_FOOT:3d", "RH_FOOT:3d"],
            "talos_floating": ["left_sole_link:6d", "right_sole_link:6d"],
            "panda": ["panda_hand:6d"]}


def eval_with(robot, fn, samples, keys, *options):
    stdin = "".join(json.dumps({k: np.asarray(s[k]).tolist() for k in keys}) + "\n"
                    for s in samples)
    flo = ["--floating"] if robot.floating else []
    out = c._run(["eval", str(robot.path), "--function", fn, *flo, *options], stdin)
    return [{k: np.asarray(v) for k, v in json.loads(line).items()} for line in out.splitlines()]


@pytest.mark.parametrize("name", sorted(CONTACTS))
def test_contact_dynamics_match_pinocchio(name):
    """forward_dynamics_contact against pin.forwardDynamics(q, v, tau, J, gamma) (J the
    LOCAL_WORLD_ALIGNED rows of the contacts, gamma their classical acceleration at a = 0),
    a and lambda (data.lambda_c); impulse_dynamics against pin.impulseDynamics(q, v, J, 0):
    v_plus and the impulse (data.impulse_c). Identities with Pinocchio's J and RNEA:
    J a + J-dot v = 0 and ID(q, v, a) = tau + J^T lambda to 1e-10; J v_plus = 0 and
    M (v_plus - v) = J^T impulse."""
    robot = c.robot_by_name(name)
    pr = c.PinocchioRobot(robot)
    pin, m, d = pr.pin, pr.model, pr.data
    contacts = [spec.rsplit(":", 1) for spec in CONTACTS[name]]
    samples = c.make_samples(pr.info, 3, seed=71, tau=True)
    option = ["--contacts", ",".join(CONTACTS[name])]
    fd = eval_with(robot, "forward_dynamics_contact", samples, ("q", "v", "tau"), *option)
    imp = eval_with(robot, "impulse_dynamics", samples, ("q", "v"), *option)
    for s, o, i in zip(samples, fd, imp):
        q, v = pr.q(s["q"]), pr.v(s["v"])
        J_pin, gamma = pr.contact_jacobian_and_drift(q, v, contacts)
        a_ref = pr.vec(pin.forwardDynamics(m, d, q, v, pr.v(s["tau"]), J_pin, gamma))
        lambda_ref = d.lambda_c.copy()
        assert_close(o["a"], a_ref, c.TOL, f"{name} a")
        assert_close(o["lambda"], lambda_ref, c.TOL, f"{name} lambda")
        J = pr.cols(J_pin)
        assert_close(J @ o["a"] + gamma, np.zeros(len(gamma)), 1e-10, "J a + J-dot v = 0")
        assert_close(pr.evaluate("inverse_dynamics", {**s, "a": o["a"]}),
                     s["tau"] + J.T @ o["lambda"], 1e-10, "ID(q, v, a) = tau + J^T lambda")
        v_ref = pr.vec(pin.impulseDynamics(m, d, q, v, J_pin, 0.0))
        assert_close(i["v_plus"], v_ref, c.TOL, f"{name} v_plus")
        assert_close(i["impulse"], d.impulse_c, c.TOL, f"{name} impulse")
        assert_close(J @ i["v_plus"], np.zeros(len(gamma)), 1e-10, "J v_plus = 0")
        M = pr.evaluate("mass_matrix", s)
        assert_close(M @ (i["v_plus"] - s["v"]), J.T @ i["impulse"], 1e-10, "M dv = J^T impulse")


def test_contacts_are_refused_where_they_are_rank_deficient(tmp_path, casadyn):
    robot = c.robot_by_name("solo12_floating")
    sample = json.dumps({k: v.tolist() for k, v in
                         c.make_samples(c.info(robot.path, True), 1, seed=72, tau=True)[0].items()
                         if k in ("q", "v", "tau")}) + "\n"
    for contacts in ("FL_FOOT:6d,FL_FOOT:3d", "base_link:6d,FL_FOOT:6d,FR_FOOT:6d"):
        r = casadyn("eval", robot.path, "--floating", "--function", "forward_dynamics_contact",
                    "--contacts", contacts, stdin=sample)
        assert r.returncode == 2 and "rank-deficient" in r.stderr, (contacts, r.stderr)
    panda = c.robot_by_name("panda")
    r = casadyn("generate", "--no-derivative-symbols", panda.path, "--out", tmp_path / "x", "--no-compile", "--functions",
                "impulse_dynamics", "--contacts", "panda_link0:3d")  # fixed to the world
    assert r.returncode == 2 and "rank-deficient" in r.stderr, r.stderr
    for bad in ("FL_FOOT:4d", "FL_FOOT", "no_link:3d"):
        r = casadyn("eval", robot.path, "--floating", "--function", "impulse_dynamics",
                    "--contacts", bad, stdin=sample)
        assert r.returncode == 2, (bad, r.stderr)
    r = casadyn("eval", robot.path, "--floating", "--function", "impulse_dynamics", stdin=sample)
    assert r.returncode == 2 and "--contacts" in r.stderr, r.stderr


def test_contact_derivatives_and_generate(tmp_path, casadyn):
    """generate writes forward_dynamics_contact and its AD derivatives (outputs outer:
    da_dq, da_dv, da_dtau, dlambda_dq, ...); the .casadi function equals eval, and da_dtau
    equals central differences of eval in tau."""
    robot = c.robot_by_name("solo12_floating")
    contacts = "FL_FOOT:3d,HR_FOOT:3d"
    casadyn.ok("generate", "--no-derivative-symbols", robot.path, "--floating", "--out", tmp_path, "--no-compile",
               "--contacts", contacts, "--functions",
               "forward_dynamics_contact,forward_dynamics_contact_derivatives", timeout=300)
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    assert manifest["contacts"] == contacts.split(",")
    s = c.make_samples(c.info(robot.path, True), 1, seed=73, tau=True)[0]
    f, df = (ca.Function.load(str(tmp_path / e["file"])) for e in manifest["functions"])
    assert df.name_out() == ["da_dq", "da_dv", "da_dtau", "dlambda_dq", "dlambda_dv",
                             "dlambda_dtau"]
    inputs = {n: np.asarray(s[n]) for n in ("q", "v", "tau")}
    numeric = eval_with(robot, "forward_dynamics_contact", [s], ("q", "v", "tau"),
                        "--contacts", contacts)[0]
    generated = f.call(inputs)
    for out in ("a", "lambda"):
        assert_close(np.array(generated[out]).ravel(), numeric[out], 1e-12, out)
    plus, minus = [], []
    for k in range(len(s["tau"])):
        for sign, into in ((1, plus), (-1, minus)):
            t = s["tau"].copy()
            t[k] += sign * H
            into.append({**s, "tau": t})
    p = eval_with(robot, "forward_dynamics_contact", plus, ("q", "v", "tau"), "--contacts", contacts)
    n = eval_with(robot, "forward_dynamics_contact", minus, ("q", "v", "tau"), "--contacts", contacts)
    fd = np.array([(a["a"] - b["a"]) / (2 * H) for a, b in zip(p, n)]).T
    assert_close(np.array(df.call(inputs)["da_dtau"]), fd, FD_TOL, "da_dtau vs FD")
