"""casadyn.urdf2casadi beside urdf2casadi 1.0.0 itself (the peer) on the paper's robots, and
beside Pinocchio on a tree, which urdf2casadi cannot do.

Every URDFparser function is compared at random samples (fixed seed) with gravity off, with a
tilted gravity and with external forces, to 1e-10 (relative to the values' size). urdf2casadi
runs without its JIT (func_opts {"jit": False}: the same expressions, no compiler). Its parser
(urdf_parser_py 0.0.4) needs an <origin> in every <inertial>: pan-tilt's have none, so the peer
reads the file with `<origin xyz="0 0 0"/>` added there (the URDF default); casadyn reads the
file as it is.
"""
from __future__ import annotations

import re
from pathlib import Path

import casadi as cs
import numpy as np
import pinocchio as pin  # the peer for the tree (setup.sh installs it): never skipped
import pytest
from urdf2casadi import urdfparser as reference  # the peer (setup.sh installs it): never skipped

from casadyn import urdf2casadi as ours

ROOT = Path(__file__).resolve().parents[2]
PAPER = ROOT / "models/paper"
SAMPLES = 10
GRAVITY = [0.7, -1.3, -9.6]  # tilted, so that every component counts

# (file, root, tip): the chains of the paper (models/paper/README.md)
CHAINS = [
    ("pantilt.urdf", "base_link", "tilt_link"),
    ("ur5_mod.urdf", "base_link", "tool0"),
    ("snake_robot.urdf", "base_link", "link16"),
]


def peer_text(path: Path) -> str:
    """The URDF with an <origin> in each <inertial> that has none (urdf_parser_py 0.0.4)."""

    def add_origin(m):
        body = m.group(1)
        if "<origin" in body:
            return m.group(0)
        return f'<inertial><origin xyz="0 0 0"/>{body}</inertial>'

    return re.sub(r"<inertial>(.*?)</inertial>", add_origin, path.read_text(), flags=re.S)


def parsers(path: Path):
    mine = ours.URDFparser()
    mine.from_file(str(path))
    peer = reference.URDFparser({"jit": False})
    peer.from_string(peer_text(path))
    return mine, peer


@pytest.fixture(scope="module", params=CHAINS, ids=[c[0].split(".")[0] for c in CHAINS])
def chain(request):
    file, root, tip = request.param
    mine, peer = parsers(PAPER / file)
    return mine, peer, root, tip


def assert_close(a, b, what):
    a, b = np.asarray(cs.DM(a).full()), np.asarray(cs.DM(b).full())
    assert a.shape == b.shape, what
    scale = max(1.0, float(np.abs(b).max()))
    diff = float(np.abs(a - b).max())
    assert diff <= 1e-10 * scale, f"{what}: max |diff| {diff:.3e}"


def samples(n, count, seed):
    rng = np.random.default_rng(seed)
    return [(rng.uniform(-np.pi, np.pi, n), rng.uniform(-2, 2, n), rng.uniform(-3, 3, n))
            for _ in range(count)]


def wrenches(n, seed):
    rng = np.random.default_rng(seed)
    return [rng.uniform(-5, 5, 6) for _ in range(n)]


def same_signature(f, g):
    assert f.name() == g.name()
    assert f.name_in() == g.name_in() and f.name_out() == g.name_out()
    assert [f.size_in(i) for i in range(f.n_in())] == [g.size_in(i) for i in range(g.n_in())]
    assert [f.size_out(i) for i in range(f.n_out())] == [g.size_out(i) for i in range(g.n_out())]


# (method, number of inputs, keyword arguments): every dynamics function of URDFparser
DYNAMICS = [
    ("get_inverse_dynamics_rnea", 3, {}),
    ("get_inverse_dynamics_rnea", 3, {"gravity": GRAVITY}),
    ("get_inverse_dynamics_rnea", 3, {"gravity": GRAVITY, "f_ext": "wrenches"}),
    ("get_inverse_dynamics_rnea", 3, {"f_ext": "wrenches"}),
    ("get_gravity_rnea", 1, {"gravity": GRAVITY}),
    ("get_gravity_rnea", 1, {"gravity": [0.0, 0.0, -9.81]}),
    ("get_coriolis_rnea", 2, {}),
    ("get_inertia_matrix_crba", 1, {}),
    ("get_forward_dynamics_crba", 3, {}),
    ("get_forward_dynamics_crba", 3, {"gravity": GRAVITY}),
    ("get_forward_dynamics_aba", 3, {}),
    ("get_forward_dynamics_aba", 3, {"gravity": GRAVITY}),
]


@pytest.mark.parametrize("method,n_in,kwargs", DYNAMICS,
                         ids=[f"{m}-{'-'.join(k) or 'plain'}" for m, _, k in DYNAMICS])
def test_dynamics_equal_urdf2casadi(chain, method, n_in, kwargs):
    mine, peer, root, tip = chain
    n = peer.get_n_joints(root, tip)
    assert mine.get_n_joints(root, tip) == n
    kwargs = {k: (wrenches(n, 3) if v == "wrenches" else v) for k, v in kwargs.items()}
    f, g = getattr(mine, method)(root, tip, **kwargs), getattr(peer, method)(root, tip, **kwargs)
    same_signature(f, g)
    for k, s in enumerate(samples(n, SAMPLES, seed=11)):
        assert_close(f(*s[:n_in]), g(*s[:n_in]), f"{method} sample {k}")


def test_forward_kinematics_equal_urdf2casadi(chain):
    mine, peer, root, tip = chain
    f, g = mine.get_forward_kinematics(root, tip), peer.get_forward_kinematics(root, tip)
    assert set(f) == set(g)
    for key in ("joint_names", "upper", "lower"):
        assert f[key] == g[key], key
    assert [j.name for j in f["joint_list"]] == [j.name for j in g["joint_list"]]
    assert f["q"].shape == g["q"].shape and str(f["q"]) == str(g["q"])
    for key in ("T_fk", "quaternion_fk", "dual_quaternion_fk"):
        same_signature(f[key], g[key])
        for k, (q, _, _) in enumerate(samples(len(f["joint_names"]), SAMPLES, seed=12)):
            assert_close(f[key](q), g[key](q), f"{key} sample {k}")


def test_joint_info_equal_urdf2casadi(chain):
    mine, peer, root, tip = chain
    joints, names, upper, lower = mine.get_joint_info(root, tip)
    joints_p, names_p, upper_p, lower_p = peer.get_joint_info(root, tip)
    assert (names, upper, lower) == (names_p, upper_p, lower_p)
    assert len(joints) == len(joints_p)
    for j, p in zip(joints, joints_p):
        assert (j.name, j.type, j.parent, j.child) == (p.name, p.type, p.parent, p.child)
        assert np.allclose(j.origin.xyz, p.origin.xyz) and np.allclose(j.origin.rpy, p.origin.rpy)
        if p.axis is not None:
            assert np.allclose(j.axis, p.axis)
        parts = (("limit", ("lower", "upper", "effort", "velocity")),
                 ("dynamics", ("damping", "friction")))
        for part, fields in parts:
            a, b = getattr(j, part), getattr(p, part)
            assert (a is None) == (b is None), f"{j.name}.{part}"
            if b is not None:
                values = [getattr(a, x) for x in fields]
                assert values == [getattr(b, x) for x in fields], f"{j.name}.{part}"
    assert mine.get_dynamics_limits(root, tip) == peer.get_dynamics_limits(root, tip)
    assert mine.robot_desc.get_root() == peer.robot_desc.get_root()
    assert set(mine.robot_desc.link_map) == set(peer.robot_desc.link_map)
    assert set(mine.robot_desc.joint_map) == set(peer.robot_desc.joint_map)
    assert mine.robot_desc.get_chain(root, tip) == peer.robot_desc.get_chain(root, tip)


def test_external_forces_where_urdf2casadi_fails(chain):
    """urdf2casadi 1.0.0 raises on f_ext in coriolis and both forward dynamics (NameError,
    TypeError): ours invert its own inverse dynamics with f_ext."""
    mine, peer, root, tip = chain
    n = peer.get_n_joints(root, tip)
    fe = wrenches(n, 5)
    tau = peer.get_inverse_dynamics_rnea(root, tip, gravity=GRAVITY, f_ext=fe)
    tau0 = peer.get_inverse_dynamics_rnea(root, tip, f_ext=fe)
    aba = mine.get_forward_dynamics_aba(root, tip, gravity=GRAVITY, f_ext=fe)
    crba = mine.get_forward_dynamics_crba(root, tip, gravity=GRAVITY, f_ext=fe)
    coriolis = mine.get_coriolis_rnea(root, tip, f_ext=fe)
    for q, v, a in samples(n, SAMPLES, seed=13):
        t = tau(q, v, a)
        assert_close(aba(q, v, t), a, "forward_dynamics_aba with f_ext")
        assert_close(crba(q, v, t), a, "forward_dynamics_crba with f_ext")
        assert_close(coriolis(q, v), tau0(q, v, np.zeros(n)), "coriolis with f_ext")
    with pytest.raises(Exception):
        peer.get_forward_dynamics_aba(root, tip, f_ext=fe)


def test_smaller_or_equal_expressions(chain):
    """casadyn's expressions beside urdf2casadi's (the inverse dynamics and the mass matrix)."""
    mine, peer, root, tip = chain
    methods = ("get_inverse_dynamics_rnea", "get_inertia_matrix_crba", "get_forward_dynamics_aba")
    for method in methods:
        f, g = getattr(mine, method)(root, tip), getattr(peer, method)(root, tip)
        assert f.n_nodes() <= g.n_nodes(), f"{method}: {f.n_nodes()} > {g.n_nodes()}"


def test_bad_input():
    parser = ours.URDFparser()
    with pytest.raises(ValueError, match="not loaded"):
        parser.get_inverse_dynamics_rnea("base_link", "tool0")
    parser.from_file(str(PAPER / "ur5_mod.urdf"))
    with pytest.raises(ValueError, match="no link named 'nowhere'"):
        parser.get_n_joints("base_link", "nowhere")
    with pytest.raises(ValueError, match="not below"):
        parser.get_n_joints("tool0", "base_link")
    with pytest.raises(ValueError, match="f_ext"):
        parser.get_inverse_dynamics_rnea("base_link", "tool0", f_ext=[np.zeros(6)])
    with pytest.raises(ValueError, match="gravity"):
        parser.get_gravity_rnea("base_link", "tool0", [0.0, -9.81])
    with pytest.raises(ValueError, match="malformed XML"):
        ours.URDFparser().from_string("<robot><link name='a'>")
    with pytest.raises(NotImplementedError):
        parser.from_server()
    planar = ours.URDFparser()
    planar.from_string(
        "<robot name='p'><link name='a'/><link name='b'><inertial><mass value='1'/>"
        "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link>"
        "<joint name='j' type='planar'><parent link='a'/><child link='b'/>"
        "<axis xyz='0 0 1'/></joint></robot>"
    )
    with pytest.raises(ValueError, match="joint 'j' is planar"):
        planar.get_inverse_dynamics_rnea("a", "b")


# -- a tree: Panda's arm and both fingers -------------------------------------------------------


def robot_data() -> Path:
    from oracles import crosscheck  # tests/oracles/crosscheck.py

    return Path(crosscheck.ROBOT_DATA)


def test_chain_of_a_tree_equals_urdf2casadi():
    """On a tree, one chain (arm and left finger) is what urdf2casadi computes: the right finger
    is not in the model."""
    mine, peer = parsers(robot_data() / "panda_description/urdf/panda.urdf")
    root, tip = "panda_link0", "panda_leftfinger"
    assert mine.get_n_joints(root, tip) == peer.get_n_joints(root, tip) == 8
    for method in ("get_inverse_dynamics_rnea", "get_forward_dynamics_aba"):
        f = getattr(mine, method)(root, tip, gravity=[0, 0, -9.81])
        g = getattr(peer, method)(root, tip, gravity=[0, 0, -9.81])
        for s in samples(8, SAMPLES, seed=14):
            assert_close(f(*s), g(*s), method)


def test_tree_equals_pinocchio():
    """tip as a list of tips, a subtree (urdf2casadi takes one chain): Panda's arm and both
    fingers, the whole robot, beside Pinocchio's model of the file."""
    path = robot_data() / "panda_description/urdf/panda.urdf"
    parser = ours.URDFparser()
    parser.from_file(str(path))
    root, tips = "panda_link0", ["panda_leftfinger", "panda_rightfinger"]
    _, names, _, _ = parser.get_joint_info(root, tips)
    assert len(names) == parser.get_n_joints(root, tips) == 9
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    idx = [model.joints[model.getJointId(name)].idx_v for name in names]
    assert sorted(idx) == list(range(model.nv))
    gravity = [0.4, 0.2, -9.81]
    model.gravity.linear = np.array(gravity)
    rnea = parser.get_inverse_dynamics_rnea(root, tips, gravity=gravity)
    mass = parser.get_inertia_matrix_crba(root, tips)
    aba = parser.get_forward_dynamics_aba(root, tips, gravity=gravity)
    for q, v, a in samples(9, SAMPLES, seed=15):
        qp, vp, ap = (np.zeros(9) for _ in range(3))
        qp[idx], vp[idx], ap[idx] = q, v, a
        assert_close(rnea(q, v, a), pin.rnea(model, data, qp, vp, ap)[idx], "rnea")
        assert_close(mass(q), pin.crba(model, data, qp)[np.ix_(idx, idx)], "mass matrix")
        tau = pin.rnea(model, data, qp, vp, ap)
        assert_close(aba(q, v, tau[idx]), a, "aba")
