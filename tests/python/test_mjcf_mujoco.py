"""MJCF models against MuJoCo itself (mujoco 4.0.0): the MuJoCo models shipped in the gymnasium
1.4.0 wheel and the hand-written ones of tests/models/mjcf/, read by casadyn.Robot, against
mj_fullM (M), mj_inverse (ID), mj_forward's qacc with qfrc_applied (FD), xpos/xmat and
site_xpos/site_xmat (poses), mj_jacSite and mj_jacBody (Jacobians), mj_integratePos
(integrate), at random states with q = qpos and v = qvel. MuJoCo runs with constraints,
actuation, springs and dampers disabled and no fluid forces, so that both compute the same
rigid-body equations (armature included). Tangent derivatives against central differences.

Pass: max |a - b| / (1 + max |b|) <= 1e-9.
"""
from __future__ import annotations

import functools
import zlib
from pathlib import Path

import casadi
import gymnasium
import mujoco
import numpy as np
import pytest

import casadyn

ROOT = Path(__file__).resolve().parents[2]
ASSETS = Path(gymnasium.__file__).parent / "envs/mujoco/assets"
GYMNASIUM = ["ant", "half_cheetah", "hopper", "humanoid", "humanoidstandup", "inverted_pendulum",
             "inverted_double_pendulum", "point", "pusher", "pusher_v5", "reacher", "swimmer",
             "walker2d", "walker2d_v5"]
OWN = sorted(p.stem for p in (ROOT / "tests/models/mjcf").glob("*.xml"))
MODELS = [ASSETS / f"{name}.xml" for name in GYMNASIUM] + \
    [ROOT / "tests/models/mjcf" / f"{name}.xml" for name in OWN]
TOL = 1e-9
N = 3


def close(a, b, tol=TOL) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert a.shape == b.shape, (a.shape, b.shape)
    err = float(np.max(np.abs(a - b), initial=0.0) / (1.0 + np.max(np.abs(b), initial=0.0)))
    assert err <= tol, f"relative error {err:.3g}"
    return err


@functools.lru_cache(maxsize=None)
def case(path: Path):
    m = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(m)
    dsbl = mujoco.mjtDisableBit
    m.opt.disableflags |= (dsbl.mjDSBL_CONSTRAINT | dsbl.mjDSBL_ACTUATION | dsbl.mjDSBL_SPRING |
                           dsbl.mjDSBL_DAMPER)
    m.opt.density, m.opt.viscosity = 0.0, 0.0
    return m, d, casadyn.Robot(path)


def random_state(m, rng):
    """qpos near qpos0 (unit quaternions for ball and free joints), qvel, qacc in [-1, 1]."""
    q = m.qpos0.copy()
    for j in range(m.njnt):
        a, t = m.jnt_qposadr[j], int(m.jnt_type[j])
        if t == int(mujoco.mjtJoint.mjJNT_FREE):
            q[a:a + 3] += rng.uniform(-1, 1, 3)
            quat = rng.normal(size=4)
            q[a + 3:a + 7] = quat / np.linalg.norm(quat)
        elif t == int(mujoco.mjtJoint.mjJNT_BALL):
            quat = rng.normal(size=4)
            q[a:a + 4] = quat / np.linalg.norm(quat)
        else:
            q[a] += rng.uniform(-1, 1)
    return q, rng.uniform(-1, 1, m.nv), rng.uniform(-1, 1, m.nv)


def samples(path: Path):
    m, _, _ = case(path)
    rng = np.random.default_rng(zlib.crc32(path.name.encode()))
    return [random_state(m, rng) for _ in range(N)]


def ids(paths):
    return [p.stem for p in paths]


def mj_at(m, d, q, v, a=None):
    d.qpos[:], d.qvel[:] = q, v
    d.qfrc_applied[:] = 0.0
    d.ctrl[:] = 0.0
    mujoco.mj_forward(m, d)
    if a is not None:
        d.qacc[:] = a
        mujoco.mj_inverse(m, d)
    return d


@pytest.mark.parametrize("path", MODELS, ids=ids(MODELS))
def test_layout(path):
    """q is qpos and v is qvel: the sizes and MuJoCo's bodies, joints and sites, in order."""
    m, _, robot = case(path)
    assert (robot.nq, robot.nv) == (m.nq, m.nv)
    names = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, i) or f"body{i}"
             for i in range(1, m.nbody)]
    assert [b["name"] for b in robot.bodies] == names
    assert [b["parent"] for b in robot.bodies] == [int(m.body_parentid[i]) - 1
                                                   for i in range(1, m.nbody)]
    kinds = {0: "free", 1: "ball", 2: "slide", 3: "hinge"}
    assert [j["type"] for j in robot.joints] == [kinds[int(t)] for t in m.jnt_type]
    assert [j["idx_q"] for j in robot.joints] == list(m.jnt_qposadr)
    assert [j["idx_v"] for j in robot.joints] == list(m.jnt_dofadr)
    frames = {f["name"] for f in robot.frames}
    assert set(names) <= frames


@pytest.mark.parametrize("path", MODELS, ids=ids(MODELS))
def test_mass_matrix_inverse_and_forward_dynamics(path):
    m, d, robot = case(path)
    for q, v, a in samples(path):
        mj_at(m, d, q, v, a)
        M = np.zeros((m.nv, m.nv))
        mujoco.mj_fullM(m, d, M)
        close(robot.mass_matrix(q), M)
        tau = d.qfrc_inverse.copy()
        close(robot.inverse_dynamics(q, v, a), tau)
        d.qfrc_applied[:] = tau
        mujoco.mj_forward(m, d)
        close(robot.forward_dynamics(q, v, tau), d.qacc)
        close(robot.forward_dynamics(q, v, tau), a, 1e-8)  # the round trip, through MuJoCo


@pytest.mark.parametrize("path", MODELS, ids=ids(MODELS))
def test_poses_and_jacobians(path):
    m, d, robot = case(path)
    jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    for q, v, _ in samples(path)[:2]:
        mj_at(m, d, q, v)
        for i, name in enumerate(b["name"] for b in robot.bodies):
            T = robot.pose(name, q)
            close(T[:3, 3], d.xpos[i + 1])
            close(T[:3, :3], d.xmat[i + 1].reshape(3, 3))
            mujoco.mj_jacBody(m, d, jacp, jacr, i + 1)
            close(robot.jacobian(name, q), np.vstack([jacp, jacr]))
        for s in range(m.nsite):
            name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_SITE, s) or f"site{s}"
            if name in {b["name"] for b in robot.bodies}:
                name += "_site"
            T = robot.pose(name, q)
            close(T[:3, 3], d.site_xpos[s])
            close(T[:3, :3], d.site_xmat[s].reshape(3, 3))
            mujoco.mj_jacSite(m, d, jacp, jacr, s)
            close(robot.jacobian(name, q), np.vstack([jacp, jacr]))


@pytest.mark.parametrize("path", MODELS, ids=ids(MODELS))
def test_integrate_and_difference(path):
    m, _, robot = case(path)
    for q, v, _ in samples(path):
        expected = q.copy()
        mujoco.mj_integratePos(m, expected, v, 1.0)
        q1 = robot.integrate(q, v)
        close(q1, expected)
        close(robot.difference(q, q1), v)


SYMBOLIC = [ASSETS / "ant.xml", ASSETS / "hopper.xml"] + \
    [p for p in MODELS if p.parent.name == "mjcf"][:2]


@pytest.mark.parametrize("path", SYMBOLIC, ids=ids(SYMBOLIC))
def test_symbolic_functions_and_external_forces(path):
    """The SX functions, and f_ext per MuJoCo body (body frame, about its origin) against
    MuJoCo's xfrc_applied (world frame, at the body's centre of mass)."""
    m, d, robot = case(path)
    rng = np.random.default_rng(5)
    fd = robot.function("forward_dynamics")
    idf = robot.function("inverse_dynamics_fext")
    for q, v, a in samples(path)[:2]:
        f_ext = rng.uniform(-1, 1, (6, m.nbody - 1))
        mj_at(m, d, q, v)
        d.xfrc_applied[:] = 0.0
        for b in range(1, m.nbody):
            R = d.xmat[b].reshape(3, 3)
            force, torque = R @ f_ext[:3, b - 1], R @ f_ext[3:, b - 1]
            # the same wrench about the centre of mass: n_com = n_origin + (origin - com) x f
            d.xfrc_applied[b, :3] = force
            d.xfrc_applied[b, 3:] = torque + np.cross(d.xpos[b] - d.xipos[b], force)
        d.qacc[:] = a
        mujoco.mj_inverse(m, d)  # qfrc_inverse leaves out xfrc_applied: subtract J^T f
        tau = d.qfrc_inverse.copy()
        jacp, jacr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        for b in range(1, m.nbody):
            mujoco.mj_jacBodyCom(m, d, jacp, jacr, b)
            tau -= jacp.T @ d.xfrc_applied[b, :3] + jacr.T @ d.xfrc_applied[b, 3:]
        d.xfrc_applied[:] = 0.0
        close(np.asarray(idf(q, v, a, f_ext)).ravel(), tau)
        close(robot.inverse_dynamics_fext(q, v, a, f_ext), tau)
        tau0 = robot.inverse_dynamics(q, v, a)
        close(np.asarray(fd(q, v, tau0)).ravel(), a, 1e-8)


DERIVATIVES = [ASSETS / "ant.xml", ASSETS / "half_cheetah.xml"] + \
    [p for p in MODELS if p.parent.name == "mjcf"][:2]


@pytest.mark.parametrize("path", DERIVATIVES, ids=ids(DERIVATIVES))
def test_tangent_derivatives_against_central_differences(path):
    m, _, robot = case(path)
    q, v, a = samples(path)[0]
    tau = robot.inverse_dynamics(q, v, a)
    h = 1e-6
    for name, args in [("inverse_dynamics", (q, v, a)), ("forward_dynamics", (q, v, tau))]:
        d = robot.evaluate(f"{name}:derivatives", *args)
        dq = np.column_stack([
            (robot.evaluate(name, robot.integrate(q, h * e), *args[1:])
             - robot.evaluate(name, robot.integrate(q, -h * e), *args[1:])) / (2 * h)
            for e in np.eye(m.nv)])
        close(d[0], dq, 1e-6)
        dv = np.column_stack([(robot.evaluate(name, q, v + h * e, args[2])
                               - robot.evaluate(name, q, v - h * e, args[2])) / (2 * h)
                              for e in np.eye(m.nv)])
        close(d[1], dv, 1e-6)


@pytest.mark.parametrize("path", MODELS, ids=ids(MODELS))
def test_passive_forces(path):
    """passive_forces against qfrc_spring + qfrc_damper (MuJoCo with its springs and dampers)."""
    m = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(m)
    _, _, robot = case(path)
    for q, v, _ in samples(path):
        d.qpos[:], d.qvel[:] = q, v
        mujoco.mj_forward(m, d)
        close(robot.passive_forces(q, v), d.qfrc_spring + d.qfrc_damper)


IDENTIFICATION = [ASSETS / "hopper.xml", ASSETS / "ant.xml", ASSETS / "humanoid.xml"] + \
    [p for p in MODELS if p.parent.name == "mjcf"][:3]


@pytest.mark.parametrize("path", IDENTIFICATION, ids=ids(IDENTIFICATION))
def test_inertial_parameters_and_regressors(path):
    """pi per MuJoCo body (its frame, about its origin: body_mass, mass times body_ipos), tau =
    Y pi + Ia a against MuJoCo's ID (with friction_parameters, Ia in pi: tau = Y pi plus the
    joint friction), the energy regressors, symbolic pi, and the base parameters."""
    m, d, robot = case(path)
    pi = robot.inertial_parameters
    assert pi.shape == (10 * (m.nbody - 1),)
    close(pi[0::10], m.body_mass[1:])
    close(np.c_[pi[1::10], pi[2::10], pi[3::10]], m.body_mass[1:, None] * m.body_ipos[1:])
    armature = m.dof_armature
    # friction_parameters' blocks [fv; fc; Ia] per hinge or slide joint, the model's values
    one_dof = [int(m.jnt_dofadr[j]) for j in range(m.njnt)
               if int(m.jnt_type[j]) in (int(mujoco.mjtJoint.mjJNT_HINGE),
                                         int(mujoco.mjtJoint.mjJNT_SLIDE))]
    rest = np.setdiff1d(np.arange(m.nv), one_dof)  # ball and free dofs keep the model's Ia
    pi_f = np.r_[pi, m.dof_damping[one_dof], m.dof_frictionloss[one_dof], armature[one_dof]]
    id_pi = robot.function("inverse_dynamics", symbolic_parameters=True)
    K = np.asarray(robot.base_parameters["matrix"])
    for q, v, a in samples(path)[:2]:
        mj_at(m, d, q, v, a)
        tau = d.qfrc_inverse.copy()
        close(robot.evaluate("regressor", q, v, a) @ pi + armature * a, tau)
        close(np.asarray(id_pi(q, v, a, pi)).ravel(), tau)
        Yf = robot.evaluate("regressor", q, v, a, friction_parameters=True)
        friction = m.dof_damping * v + m.dof_frictionloss * np.tanh(v / 0.01)
        friction[rest] = -armature[rest] * a[rest]  # no friction parameters there: not in Y pi
        close(Yf @ pi_f, tau + friction)
        close((robot.evaluate("kinetic_energy_regressor", q, v) @ pi).item()
              + 0.5 * armature @ (v * v), robot.kinetic_energy(q, v))
        close(robot.evaluate("base_regressor", q, v, a) @ (K @ pi) + armature * a, tau)


def test_generate_and_the_command_line(tmp_path):
    """generate on an MJCF model (the CLI): the manifest (format, MuJoCo's bodies with their
    joints, joints[].type, urdf_sha256 over the included files), the compiled library against
    MuJoCo, its jac_ symbol against the analytical derivatives; info --json; eval."""
    import json
    import os
    import subprocess
    cli = os.environ.get("CASADYN_BIN", str(ROOT / "build/casadyn"))
    path = ASSETS / "ant.xml"
    out = tmp_path / "gen"
    r = subprocess.run([cli, "generate", str(path), "--out", str(out), "--functions",
                        "forward_dynamics", "--max-second-order-nodes", "0"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["format"] == "mjcf" and manifest["urdf"] == str(path)
    assert [b["joints"] for b in manifest["bodies"][:3]] == [["root"], [], ["hip_1"]]
    assert manifest["bodies"][1]["joint"] is None  # welded to the torso
    assert [j["type"] for j in manifest["joints"]][:2] == ["free", "hinge"]
    assert (manifest["joints"][0]["nq"], manifest["joints"][0]["nv"]) == (7, 6)
    m, d, robot = case(path)
    fd = casadi.external("forward_dynamics", str(out / manifest["library"]))
    jac = fd.jacobian()
    for q, v, a in samples(path)[:2]:
        tau = robot.inverse_dynamics(q, v, a)
        mj_at(m, d, q, v)
        d.qfrc_applied[:] = tau
        mujoco.mj_forward(m, d)
        close(np.asarray(fd(q, v, tau)).ravel(), d.qacc)
        dq, dv, dtau = robot.evaluate("forward_dynamics:derivatives_raw", q, v, tau)
        J = [np.asarray(x) for x in jac(q, v, tau, 0)]  # d a / d q (raw), v, tau
        close(np.hstack(J), np.hstack([dq, dv, dtau]), 1e-8)
    info = json.loads(subprocess.run([cli, "info", str(path), "--json"], capture_output=True,
                                     text=True, check=True).stdout)
    assert info["format"] == "mjcf" and info["nq"] == 15 and len(info["bodies"]) == m.nbody - 1
    q, v, a = samples(path)[0]
    line = json.dumps({"q": list(q), "v": list(v), "a": list(a)})
    r = subprocess.run([cli, "eval", str(path), "--function", "inverse_dynamics"], input=line,
                       capture_output=True, text=True, check=True)
    close(np.asarray(json.loads(r.stdout)["tau"]), robot.inverse_dynamics(q, v, a), 1e-12)


def test_include_changes_the_hash(tmp_path):
    """urdf_sha256 (and so the cache key) covers the included files."""
    import json
    import shutil
    work = tmp_path / "model"
    shutil.copytree(ROOT / "tests/models/mjcf", work)
    hashes = []
    for k in range(2):
        if k:
            text = (work / "include/more/forearm.xml").read_text()
            (work / "include/more/forearm.xml").write_text(text + "\n<!-- changed -->\n")
        out = tmp_path / f"gen{k}"
        casadyn.Robot(work / "include_main.xml").generate(
            out, functions=["mass_matrix"], derivative_symbols=False, compile=False)
        hashes.append(json.loads((out / "manifest.json").read_text())["urdf_sha256"])
    assert hashes[0] != hashes[1]


LOCKS = [("hopper", {"thigh_joint": -0.3, "foot_joint": 0.2}),
         ("humanoid", {"right_hip_z": 0.25, "abdomen_y": -0.4, "left_shoulder2": 0.3})]


@pytest.mark.parametrize("name, lock", LOCKS, ids=[n for n, _ in LOCKS])
def test_locked_joints(name, lock):
    """lock: hinge joints held at values (the first, middle or last of a body's joints), against
    MuJoCo with those qpos and zero qvel, qacc there: M's remaining rows and columns, ID's, the
    bodies' poses."""
    path = ASSETS / f"{name}.xml"
    m, d, _ = case(path)
    robot = casadyn.Robot(path, lock=lock)
    locked = {int(m.jnt_dofadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j)]): value
              for j, value in lock.items()}
    free_v = [k for k in range(m.nv) if k not in locked]
    locked_q = {int(m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, j)]): value
                for j, value in lock.items()}
    free_q = [k for k in range(m.nq) if k not in locked_q]
    assert (robot.nq, robot.nv) == (len(free_q), len(free_v))
    assert all(j["name"] not in lock for j in robot.joints)
    for q, v, a in samples(path)[:2]:
        for k, value in locked_q.items():
            q[k] = value
        for k in locked:
            v[k] = a[k] = 0.0
        mj_at(m, d, q, v, a)
        M = np.zeros((m.nv, m.nv))
        mujoco.mj_fullM(m, d, M)
        close(robot.mass_matrix(q[free_q]), M[np.ix_(free_v, free_v)])
        close(robot.inverse_dynamics(q[free_q], v[free_v], a[free_v]), d.qfrc_inverse[free_v])
        for i, b in enumerate(robot.bodies):
            close(robot.pose(b["name"], q[free_q])[:3, 3], d.xpos[i + 1])


def test_lock_refuses_what_it_cannot_hold():
    with pytest.raises(casadyn.ModelError, match="no joint 'nope'"):
        casadyn.Robot(ASSETS / "hopper.xml", lock={"nope": 0.0})
    with pytest.raises(casadyn.ModelError, match="free; only hinge and slide"):
        casadyn.Robot(ASSETS / "ant.xml", lock={"root": 0.0})


def test_from_string():
    """Robot.from_string reads MJCF text as the file (the gymnasium models include nothing)."""
    path = ASSETS / "half_cheetah.xml"
    m, _, robot = case(path)
    text = casadyn.Robot.from_string(path.read_text())
    assert text.bodies == robot.bodies and text.joints == robot.joints
    q, v, a = samples(path)[0]
    close(text.inverse_dynamics(q, v, a), robot.inverse_dynamics(q, v, a), 0.0)


def test_floating_is_refused():
    with pytest.raises(casadyn.ModelError, match="MJCF"):
        casadyn.Robot(ASSETS / "hopper.xml", floating_base=True)


@pytest.mark.parametrize("doc", ["docs/mjcf.md", "README.md"])
def test_documented_snippet(doc, tmp_path):
    """The MJCF snippet of docs/mjcf.md and the README, run as written."""
    import subprocess
    import sys
    blocks = (ROOT / doc).read_text().split("```python\n")[1:]
    snippet = [b.split("```", 1)[0] for b in blocks if "mujoco.MjModel" in b][0]
    r = subprocess.run([sys.executable, "-c", snippet], cwd=tmp_path, capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["15", "14", "(14,", "14)"]
