"""The cross-check code shared by tests/oracles/validate.py (the long validation) and the tests
(imported as `from oracles import crosscheck`; tests/peers/ are the CI versions of the checks):
where the robots and the built casadyn are, the shared random sampler, casadyn's command line
from Python, the comparison, and the Pinocchio and PyBullet models of a robot (for Pinocchio
also its analytical derivatives, q in the tangent space: PinocchioRobot.derivatives).

casadyn is called through its command line (`casadyn info --json`, `casadyn eval`), one
subprocess per (robot, function) with every sample on stdin. The peers are called in-process.
Joints are mapped by name (DESIGN.md "Conventions"): the peers order them differently, and
Pinocchio stores a continuous joint as (cos, sin) and a planar joint as (x, y, cos, sin).

The comparison measure, per sample: err = max |ours - theirs|, rel = err / (1 + max |theirs|);
a check reports the worst sample of each.

Environment: CASADYN_BIN (the casadyn binary; default build/casadyn), CASADYN_BUILD_DIR (the
build folder, for the generated chains; default build/), CASADYN_ROBOT_DATA (robot_data.py).
This module imports no pytest: validate.py imports it as a plain module.
"""
from __future__ import annotations

import dataclasses
import functools
import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np

from .robot_data import robot_data_dir

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("CASADYN_BUILD_DIR", ROOT / "build"))
CLI = Path(os.environ.get("CASADYN_BIN", BUILD / "casadyn"))
ROBOT_DATA = robot_data_dir()
CHAINS = BUILD / "models" / "chains"

# Agreement required of a peer, relative: |ours - theirs| <= TOL * (1 + max |theirs|).
TOL = 1e-9
# PyBullet's inertia import (Jacobi diagonalisation stopped at 1e-6, see
# test_pybullet_crosscheck.py): the robots whose file, as written, costs PyBullet more than
# TOL in M and tau (found by tests/oracles/validate.py, 1000 samples), and the bound asserted
# there.
PYBULLET_INERTIA_LIMITED = {"chain_9dof", "chain_35dof"}
PYBULLET_LIMITED_TOL = 1e-7


@dataclasses.dataclass(frozen=True)
class Robot:
    name: str          # the robot's label in the tables
    path: Path
    floating: bool = False
    # model options (info, eval): {joint: value} of --lock, as a tuple of pairs; --mimic
    lock: tuple = ()
    mimic: bool = False

    def options(self) -> list[str]:
        """The command-line model options of this robot."""
        lock = ["--lock", ",".join(f"{j}={v!r}" for j, v in self.lock)] if self.lock else []
        return lock + (["--mimic"] if self.mimic else [])


def chain(n: int) -> Robot:
    return Robot(f"chain_{n}dof", CHAINS / f"chain_{n}dof.urdf")


ROBOTS = [
    Robot("pantilt", ROOT / "models/paper/pantilt.urdf"),
    Robot("ur5_mod", ROOT / "models/paper/ur5_mod.urdf"),
    Robot("snake_robot", ROOT / "models/paper/snake_robot.urdf"),
    Robot("ur5", ROBOT_DATA / "ur_description/urdf/ur5_robot.urdf"),
    Robot("panda", ROBOT_DATA / "panda_description/urdf/panda.urdf"),
    Robot("talos", ROBOT_DATA / "talos_data/robots/talos_reduced.urdf"),
    Robot("talos_floating", ROBOT_DATA / "talos_data/robots/talos_reduced.urdf", True),
    Robot("baxter", ROBOT_DATA / "baxter_description/urdf/baxter.urdf"),
    Robot("double_pendulum", ROBOT_DATA / "double_pendulum_description/urdf/double_pendulum.urdf"),
    Robot("solo12_floating", ROBOT_DATA / "solo_description/robots/solo12.urdf", True),
    Robot("anymal_floating", ROBOT_DATA / "anymal_b_simple_description/robots/anymal.urdf", True),
    Robot("mixed_joints", ROOT / "tests/models/mixed_joints.urdf"),
]
CI_CHAINS = [1, 7, 30, 60]
ALL_CHAINS = list(range(1, 61))

# The catalogue functions that take no frame.
# What pinocchio_results compares, from casadyn's catalogue: every frame-less function but
# integrate and difference (tests/peers/test_pinocchio_configuration.py compares those), and
# every frame kind.
# The functions of inertial parameters (pi, theta inputs) and the base regressor are compared
# in tests/peers/test_pinocchio_regressor.py.
PARAMETER_FUNCTIONS = ("base_regressor", "pseudo_inertia", "inertial_parameters_from_log_cholesky")


def pinocchio_functions() -> list[str]:
    return [k for k, e in catalogue().items()
            if not e["per_frame"] and k not in ("integrate", "difference", *PARAMETER_FUNCTIONS)
            and not needs_function_options(e)]


def needs_function_options(entry: dict) -> bool:
    """A kind with an argument sized by a function option (f_frames by --fext-frames, lambda
    by --contacts): the catalogue gives it 0 rows or columns without the option."""
    return any(a["rows"] == 0 or a["cols"] == 0 for a in entry["inputs"] + entry["outputs"])


def frame_kinds() -> list[str]:
    return [k for k, e in catalogue().items() if e["per_frame"]]
FORWARD = {"forward_dynamics", "forward_dynamics_fext", "forward_dynamics_crba"}


def robot_by_name(name: str) -> Robot:
    for r in ROBOTS:
        if r.name == name:
            return r
    if name.startswith("chain_"):
        return chain(int(name[len("chain_"):-len("dof")]))
    raise KeyError(name)


# ----------------------------------------------------------------------------- casadyn CLI

class CliError(RuntimeError):
    pass


def _run(args: list[str], stdin: str = "") -> str:
    if not CLI.exists():
        raise CliError(f"{CLI} does not exist: build it (cmake --build build --target casadyn_cli)")
    proc = subprocess.run([str(CLI), *args], input=stdin, capture_output=True, text=True,
                          timeout=600)
    if proc.returncode != 0:
        raise CliError(f"casadyn {' '.join(args)} exited {proc.returncode}: {proc.stderr.strip()}")
    return proc.stdout


@functools.lru_cache(maxsize=None)
def info(path: Path, floating: bool = False, options: tuple = ()) -> dict:
    return json.loads(_run(["info", str(path), "--json", *options]
                           + (["--floating"] if floating else [])))


def _jsonable(x):
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, (list, tuple)):
        return [_jsonable(y) for y in x]
    return x


def evaluate(path: Path, function: str, samples: list[dict], floating: bool = False,
             gravity=None, options=()) -> list[dict]:
    """casadyn eval on every sample (one subprocess); outputs as numpy arrays. `options`: more
    command-line arguments (Robot.options())."""
    args = ["eval", str(path), "--function", function, *options]
    if floating:
        args.append("--floating")
    if gravity is not None:
        args += ["--gravity", *(repr(float(g)) for g in gravity)]
    stdin = "".join(json.dumps({k: _jsonable(v) for k, v in s.items()}) + "\n" for s in samples)
    lines = _run(args, stdin).splitlines()
    if len(lines) != len(samples):
        raise CliError(f"casadyn {' '.join(args)}: {len(lines)} answers to {len(samples)} samples")
    return [{k: np.asarray(v, dtype=float) for k, v in json.loads(line).items()}
            for line in lines]


# ----------------------------------------------------------------------------- samples
# The shared sampler of the Python tests, validate.py and the benchmark's Python runners: seeded
# explicitly, numpy's Generator (PCG64), so the same seed gives the same samples everywhere.

def random_q(model_info: dict, rng: np.random.Generator, n: int | None = None) -> np.ndarray:
    """A configuration in casadyn's layout: 1-DOF joints within their limits (an angle in
    [-pi, pi] or a displacement in [-0.5, 0.5] where there are none, or where the limits are
    more than 2 pi apart: that window, within the limits), planar joints (x, y) in [-1, 1] and
    theta in [-pi, pi], floating joints a position in [-1, 1]^3 and a unit quaternion.

    model_info: `casadyn info --json` of the model, or {"nq": robot.nq, "joints": robot.joints}
    of a casadyn.Robot (the same joint entries). n: that many configurations, an (n, nq) array
    (each joint's draws for all n at once); None: one, an (nq,) array."""
    shape = () if n is None else (n,)
    q = np.zeros(shape + (model_info["nq"],))
    for j in model_info["joints"]:
        i, t = j["idx_q"], j["type"]
        if t in ("revolute", "prismatic", "continuous"):
            lo, hi = j.get("lower"), j.get("upper")
            default = (-math.pi, math.pi) if t != "prismatic" else (-0.5, 0.5)
            if lo is None or hi is None or not (hi > lo):
                lo, hi = default
            elif hi - lo > 2 * math.pi:
                w_lo, w_hi = max(lo, default[0]), min(hi, default[1])
                lo, hi = (w_lo, w_hi) if w_hi > w_lo else (lo, lo + 2 * math.pi)
            q[..., i] = rng.uniform(lo, hi, shape)
        elif t == "floating":
            quat = rng.normal(size=shape + (4,))
            q[..., i:i + 3] = rng.uniform(-1, 1, shape + (3,))
            q[..., i + 3:i + 7] = quat / np.linalg.norm(quat, axis=-1, keepdims=True)
        elif t == "planar":
            q[..., i:i + 2] = rng.uniform(-1, 1, shape + (2,))
            q[..., i + 2] = rng.uniform(-math.pi, math.pi, shape)
        else:
            raise ValueError(f"joint {j['name']}: unknown type {t}")
    return q


class Sampler:
    """Seeded random inputs for one model (`casadyn info --json` of it): q by random_q, the
    other inputs uniform in [-scale, scale]. sample() draws q, v, a, f_ext (and tau if asked),
    in that order, as numpy arrays; state() the same as JSON-ready lists, of the keys asked."""

    def __init__(self, model_info: dict, seed: int):
        self.info = model_info
        self.rng = np.random.default_rng(seed)

    def q(self) -> np.ndarray:
        return random_q(self.info, self.rng)

    def uniform(self, scale: float, shape) -> np.ndarray:
        return self.rng.uniform(-scale, scale, shape)

    def v(self, scale: float = 1.0) -> np.ndarray:
        return self.uniform(scale, self.info["nv"])

    def f_ext(self, scale: float = 1.0) -> np.ndarray:
        return self.uniform(scale, (len(self.info["bodies"]), 6))

    def sample(self, v: float = 2.0, a: float = 3.0, f_ext: float = 5.0,
               tau: float | None = None) -> dict:
        s = {"q": self.q(), "v": self.v(v), "a": self.v(a), "f_ext": self.f_ext(f_ext)}
        if tau is not None:
            s["tau"] = self.v(tau)
        return s

    def state(self, keys=("q", "v", "a"), scale: float = 1.0) -> dict:
        """q and the other keys asked (v, a, tau: nv entries; f_ext: nb x 6) in [-scale, scale]."""
        draw = {"q": self.q, "v": lambda: self.v(scale), "a": lambda: self.v(scale),
                "tau": lambda: self.v(scale), "f_ext": lambda: self.f_ext(scale)}
        return {k: draw[k]().tolist() for k in keys}


def make_samples(model_info: dict, n: int, seed: int, tau: bool = False) -> list[dict]:
    """n samples of every input a catalogue function takes: v in [-2, 2], a in [-3, 3], f_ext
    in [-5, 5] (and tau in [-5, 5] if asked; else the caller sets it), dv in [-1, 1], q0 = q
    and another configuration q1."""
    sampler = Sampler(model_info, seed)
    # integrate's dv and difference's q0, q1 from a stream of their own (the others' numbers
    # stay those of before these functions existed)
    other = Sampler(model_info, seed + 1000)
    samples = []
    for _ in range(n):
        sample = sampler.sample(tau=5.0 if tau else None)
        sample.update({"dv": other.v(1.0), "q0": sample["q"], "q1": other.q()})
        samples.append(sample)
    return samples


@functools.lru_cache(maxsize=None)
def catalogue() -> dict:
    """casadyn's function catalogue by kind (`casadyn info --json`'s "catalogue": inputs and
    outputs by name), so that no list of functions is kept here."""
    r = subprocess.run([str(CLI), "info", str(ROOT / "models" / "paper" / "pantilt.urdf"), "--json"],
                       capture_output=True, text=True, check=True)
    return {entry["kind"]: entry for entry in json.loads(r.stdout)["catalogue"]}


def kind_of(function: str) -> str:
    """The kind of a plain name or KIND:FRAME spelling ("pose:tool0" -> "pose")."""
    return function.split(":")[0]


def inputs_of(function: str, sample: dict) -> dict:
    return {i["name"]: sample[i["name"]] for i in catalogue()[kind_of(function)]["inputs"]}


def output_of(function: str) -> str:
    """The name of the function's (first) output."""
    return catalogue()[kind_of(function)]["outputs"][0]["name"]


def frame_function(kind: str, frame: str) -> str:
    """The function of `kind` at link `frame`, in the spelling that reads one way only."""
    return f"{kind}:{frame}"


# ----------------------------------------------------------------------------- comparison

@dataclasses.dataclass
class Result:
    robot: str
    function: str
    peer: str
    n: int
    max_abs: float
    max_rel: float
    note: str = ""
    worst_sample: int = -1  # the index of the sample with max_rel (compare)

    def tolerance(self) -> float:
        if (self.peer == "pybullet" and self.robot in PYBULLET_INERTIA_LIMITED
                and self.function in ("inverse_dynamics", "mass_matrix")):
            return PYBULLET_LIMITED_TOL
        return TOL

    def ok(self, tol: float | None = None) -> bool:
        return self.max_rel <= (self.tolerance() if tol is None else tol)

    def __str__(self):
        worst = f" (worst: sample {self.worst_sample})" if self.worst_sample >= 0 else ""
        return (f"{self.robot} {self.function} vs {self.peer}: max |diff| {self.max_abs:.3e}, "
                f"max rel {self.max_rel:.3e} over {self.n} samples{worst} {self.note}")


def compare(robot: str, function: str, peer: str, ours: list, theirs: list,
            note: str = "") -> Result:
    assert len(ours) == len(theirs) and ours, "nothing compared"
    worst_abs = worst_rel = 0.0
    worst_sample = 0
    for k, (o, t) in enumerate(zip(ours, theirs)):
        o, t = np.asarray(o, float), np.asarray(t, float)
        if o.shape != t.shape:
            raise AssertionError(f"{robot} {function}: shape {o.shape} vs {peer}'s {t.shape}")
        err = float(np.max(np.abs(o - t))) if o.size else 0.0
        if not math.isfinite(err):
            err = math.inf
        scale = 1.0 + (float(np.max(np.abs(t))) if t.size else 0.0)
        if err / scale > worst_rel:
            worst_sample = k
        worst_abs, worst_rel = max(worst_abs, err), max(worst_rel, err / scale)
    return Result(robot, function, peer, len(ours), worst_abs, worst_rel, note, worst_sample)


# ----------------------------------------------------------------------------- Pinocchio

class PinocchioRobot:
    """A Pinocchio model of a robot with casadyn's layout mapped onto it by joint name."""

    def __init__(self, robot: Robot, gravity=(0.0, 0.0, -9.81)):
        import pinocchio as pin
        self.pin = pin
        self.robot = robot
        self.info = info(robot.path, robot.floating, tuple(robot.options()))
        path = str(robot.path)
        # mimic=False (the default, stated): mimic joints stay independent, as in casadyn;
        # Robot.mimic (--mimic): Pinocchio's mimic joints (nq = nv = 0, its target's indices)
        self.model = (pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer(), mimic=robot.mimic)
                      if robot.floating else pin.buildModelFromUrdf(path, mimic=robot.mimic))
        if robot.lock:  # --lock: Pinocchio's reduced model at q_ref (the neutral q elsewhere)
            m, q_ref = self.model, pin.neutral(self.model)
            for name, value in robot.lock:
                jid = m.getJointId(name)
                assert m.nqs[jid] == 1, f"{name}: only nq = 1 joints are locked here"
                q_ref[m.idx_qs[jid]] = value
            self.model = pin.buildReducedModel(m, [m.getJointId(j) for j, _ in robot.lock], q_ref)
        self.model.gravity = pin.Motion(np.array([*gravity, 0.0, 0.0, 0.0]))
        self.link_in_joint = {}  # Pinocchio joint id -> pose of the URDF link in its frame
        self._align_planar_joints()
        self.data = self.model.createData()
        m = self.model
        if m.nv != self.info["nv"]:
            raise AssertionError(f"{robot.name}: Pinocchio nv {m.nv}, casadyn {self.info['nv']}")
        self.v_map = np.zeros(m.nv, dtype=int)  # casadyn v index -> Pinocchio v index
        self.joints = []                        # (casadyn joint, Pinocchio joint id)
        for j in self.info["joints"]:
            jid = m.getJointId(j["name"])
            if jid >= m.njoints:
                raise AssertionError(f"{robot.name}: Pinocchio has no joint {j['name']}")
            if m.nvs[jid] != j["nv"]:
                raise AssertionError(f"{robot.name}: joint {j['name']} nv {j['nv']} vs "
                                     f"Pinocchio {m.nvs[jid]}")
            self.v_map[j["idx_v"]:j["idx_v"] + j["nv"]] = range(m.idx_vs[jid],
                                                                m.idx_vs[jid] + j["nv"])
            self.joints.append((j, jid))
        assert sorted(self.v_map) == list(range(m.nv))
        self.body_joint = [m.getJointId(b["joint"]) for b in self.info["bodies"]]

    def _align_planar_joints(self):
        """Pinocchio's URDF reader makes every planar joint move in its joint frame's x-y plane,
        whatever the URDF axis. DESIGN.md's planar joint moves in the plane normal to the axis
        n, basis e1 (the joint frame's x projected), e2 = n x e1. The two agree after a constant
        change of frame R0 = [e1 e2 n]: Pinocchio's joint frame becomes J R0 and everything
        carried by the joint (inertia, child joints, frames) is re-expressed by R0^T, so that
        the link frame stays the URDF's. Applied here for every planar joint of the URDF."""
        import xml.etree.ElementTree as ET
        pin, m = self.pin, self.model
        for joint in ET.parse(self.robot.path).getroot().iter("joint"):
            if joint.get("type") != "planar":
                continue
            ax = joint.find("axis")
            n = np.array([float(x) for x in (ax.get("xyz").split() if ax is not None
                                             else ["1", "0", "0"])])
            n /= np.linalg.norm(n)
            x = np.array([1.0, 0, 0])
            if np.linalg.norm(np.cross(x, n)) < 1e-12:
                x = np.array([0, 1.0, 0])
            e1 = x - n * (n @ x)
            e1 /= np.linalg.norm(e1)
            R0 = np.column_stack([e1, np.cross(n, e1), n])
            X0, X0inv = pin.SE3(R0, np.zeros(3)), pin.SE3(R0.T, np.zeros(3))
            jid = m.getJointId(joint.get("name"))
            m.jointPlacements[jid] = m.jointPlacements[jid] * X0
            self.link_in_joint[jid] = X0inv
            m.inertias[jid] = X0inv.act(m.inertias[jid])
            for k in range(1, m.njoints):
                if m.parents[k] == jid:
                    m.jointPlacements[k] = X0inv * m.jointPlacements[k]
            for f in m.frames:
                if f.parentJoint == jid:
                    f.placement = X0inv * f.placement

    # --- layout maps
    def q(self, q_cd: np.ndarray) -> np.ndarray:
        m, out = self.model, np.zeros(self.model.nq)
        for j, jid in self.joints:
            a, b, n_pin = j["idx_q"], m.idx_qs[jid], m.nqs[jid]
            if j["type"] == "continuous" or (j["nq"] == 1 and n_pin == 2):
                out[b:b + 2] = [math.cos(q_cd[a]), math.sin(q_cd[a])]
            elif j["type"] == "planar":
                x, y, th = q_cd[a:a + 3]
                out[b:b + 4] = [x, y, math.cos(th), math.sin(th)]
            else:
                assert n_pin == j["nq"], (j["name"], n_pin)
                out[b:b + n_pin] = q_cd[a:a + n_pin]
        return out

    def v(self, v_cd: np.ndarray) -> np.ndarray:
        out = np.zeros(self.model.nv)
        out[self.v_map] = v_cd
        return out

    def vec(self, x_pin: np.ndarray) -> np.ndarray:  # a Pinocchio nv-vector in casadyn order
        return np.asarray(x_pin)[self.v_map]

    def mat(self, m_pin: np.ndarray) -> np.ndarray:  # nv x nv
        m_pin = np.asarray(m_pin).reshape(self.model.nv, self.model.nv)  # nv = 1: 1-D
        return m_pin[np.ix_(self.v_map, self.v_map)]

    def cols(self, j_pin: np.ndarray) -> np.ndarray:  # k x nv
        return np.asarray(j_pin).reshape(-1, self.model.nv)[:, self.v_map]

    def fext(self, f_ext: np.ndarray):
        pin = self.pin
        forces = [pin.Force.Zero() for _ in range(self.model.njoints)]
        for b, jid in enumerate(self.body_joint):
            f = pin.Force(np.asarray(f_ext[b], float))  # in the link frame, about its origin
            forces[jid] = self.link_in_joint[jid].act(f) if jid in self.link_in_joint else f
        return forces

    def frame_id(self, link: str) -> int:
        fid = self.model.getFrameId(link, self.pin.BODY)
        if fid >= len(self.model.frames):
            raise AssertionError(f"{self.robot.name}: Pinocchio has no body frame {link}")
        return fid

    def contact_jacobian_and_drift(self, q, v, contacts):
        """Pinocchio's contact rows for `contacts` [(link, "3d" | "6d"), ...] at Pinocchio's q, v:
        J (the LOCAL_WORLD_ALIGNED frame Jacobian rows, Pinocchio's v order) and the drift
        gamma (their classical acceleration at a = 0), as forwardDynamics(q, v, tau, J, gamma)
        takes them."""
        pin, m, d = self.pin, self.model, self.data
        J = np.vstack([pin.computeFrameJacobian(m, d, q, self.frame_id(link),
                                                pin.LOCAL_WORLD_ALIGNED)[:int(dim[0])]
                       for link, dim in contacts])
        pin.forwardKinematics(m, d, q, v, np.zeros(m.nv))
        gamma = np.concatenate([pin.getFrameClassicalAcceleration(
            m, d, self.frame_id(link), pin.LOCAL_WORLD_ALIGNED).vector[:int(dim[0])]
            for link, dim in contacts])
        return J, gamma

    # --- the catalogue, Pinocchio's way, in casadyn's layout
    def evaluate(self, function: str, s: dict, frame: str | None = None) -> np.ndarray:
        pin, m, d = self.pin, self.model, self.data
        q = self.q(s["q"])
        if frame is not None:
            return self.evaluate_frame(function, s, frame)
        v = self.v(s["v"]) if "v" in s else None
        if function == "inverse_dynamics":
            return self.vec(pin.rnea(m, d, q, v, self.v(s["a"])))
        if function == "inverse_dynamics_fext":
            return self.vec(pin.rnea(m, d, q, v, self.v(s["a"]), self.fext(s["f_ext"])))
        if function in ("forward_dynamics", "forward_dynamics_crba"):
            return self.vec(pin.aba(m, d, q, v, self.v(s["tau"]), pin.Convention.LOCAL))
        if function == "forward_dynamics_fext":
            return self.vec(pin.aba(m, d, q, v, self.v(s["tau"]), self.fext(s["f_ext"]),
                                    pin.Convention.LOCAL))
        if function == "mass_matrix":
            M = np.asarray(pin.crba(m, d, q)).reshape(m.nv, m.nv)
            return self.mat(np.triu(M) + np.triu(M, 1).T)
        if function == "gravity":
            return self.vec(pin.computeGeneralizedGravity(m, d, q))
        if function == "coriolis":
            nle = pin.nonLinearEffects(m, d, q, v).copy()
            return self.vec(nle - pin.computeGeneralizedGravity(m, d, q))
        if function == "coriolis_matrix":
            return self.mat(pin.computeCoriolisMatrix(m, d, q, v))
        if function == "kinetic_energy":
            return np.array(pin.computeKineticEnergy(m, d, q, v))
        if function == "potential_energy":
            return np.array(pin.computePotentialEnergy(m, d, q))
        if function == "center_of_mass":
            return pin.centerOfMass(m, d, q, False).copy()
        if function == "center_of_mass_velocity":
            pin.centerOfMass(m, d, q, v, False)
            return d.vcom[0].copy()
        if function == "center_of_mass_jacobian":
            return self.cols(pin.jacobianCenterOfMass(m, d, q, False))
        if function == "centroidal_momentum":
            return pin.computeCentroidalMomentum(m, d, q, v).vector.copy()
        if function == "centroidal_momentum_matrix":
            return self.cols(pin.computeCentroidalMap(m, d, q))
        if function == "centroidal_momentum_matrix_dot":
            # Pinocchio 4.1.0's computeCentroidalMapTimeVariation reads data.vcom[0] without
            # computing it (centroidal.hxx; dccrba computes it): centerOfMass(q, v) sets it first
            pin.centerOfMass(m, d, q, v, False)
            pin.computeCentroidalMapTimeVariation(m, d, q, v)
            return self.cols(d.dAg)
        if function == "regressor":
            Y = pin.computeJointTorqueRegressor(m, d, q, v, self.v(s["a"]))
            return self.parameter_cols(np.asarray(Y).reshape(m.nv, -1)[self.v_map])  # nv = 1: 1-D
        if function == "kinetic_energy_regressor":
            return self.parameter_cols(pin.computeKineticEnergyRegressor(m, d, q, v))
        if function == "potential_energy_regressor":
            return self.parameter_cols(pin.computePotentialEnergyRegressor(m, d, q))
        if function == "nonlinear_effects":
            return self.vec(pin.nonLinearEffects(m, d, q, v))
        if function == "passive_forces":  # Pinocchio's model.damping is the URDF's <dynamics>
            return self.vec(-np.asarray(m.damping) * v)
        raise KeyError(function)

    # --- inertial parameters: 10 per body (casadyn's bodies order, link frame) against 10 per
    # Pinocchio joint (its joint frame: the link frame but for planar joints, see
    # _align_planar_joints, where Pinocchio's parameters are those re-expressed by R0^T)
    def parameter_map(self, b: int) -> np.ndarray:
        """T (10 x 10) with Pinocchio's block of body b = T casadyn's."""
        jid = self.body_joint[b]
        if jid not in self.link_in_joint:
            return np.eye(10)
        R = self.link_in_joint[jid].rotation
        T = np.zeros((10, 10))
        for k in range(10):
            e = np.zeros(10)
            e[k] = 1.0
            I = np.array([[e[4], e[5], e[7]], [e[5], e[6], e[8]], [e[7], e[8], e[9]]])
            h, RIR = R @ e[1:4], R @ I @ R.T
            T[:, k] = [e[0], *h, RIR[0, 0], RIR[0, 1], RIR[1, 1], RIR[0, 2], RIR[1, 2], RIR[2, 2]]
        return T

    def parameter_cols(self, Y_pin) -> np.ndarray:
        """A Pinocchio regressor (k x 10 (njoints - 1)) in casadyn's parameter layout."""
        Y_pin = np.asarray(Y_pin).reshape(-1, 10 * (self.model.njoints - 1))
        return np.hstack([Y_pin[:, 10 * (jid - 1):10 * jid] @ self.parameter_map(b)
                          for b, jid in enumerate(self.body_joint)])

    def inertial_parameters(self) -> np.ndarray:
        """The model's pi in casadyn's layout, from Pinocchio's inertias."""
        return np.concatenate([
            np.linalg.solve(self.parameter_map(b), self.model.inertias[jid].toDynamicParameters())
            for b, jid in enumerate(self.body_joint)])

    def evaluate_frame(self, kind: str, s: dict, frame: str) -> np.ndarray:
        """A frame kind at link `frame`: the unsuffixed kinds in LOCAL_WORLD_ALIGNED, the
        _local ones in LOCAL (DESIGN.md); accelerations are the classical ones."""
        pin, m, d = self.pin, self.model, self.data
        q, fid = self.q(s["q"]), self.frame_id(frame)
        ref = pin.LOCAL if kind.endswith("_local") else pin.LOCAL_WORLD_ALIGNED
        base = kind[:-len("_local")] if kind.endswith("_local") else kind
        if base == "pose":
            pin.framesForwardKinematics(m, d, q)
            return d.oMf[fid].homogeneous.copy()
        if base == "jacobian":
            return self.cols(pin.computeFrameJacobian(m, d, q, fid, ref))
        v = self.v(s["v"])
        if base == "velocity":
            pin.forwardKinematics(m, d, q, v)
            return pin.getFrameVelocity(m, d, fid, ref).vector.copy()
        if base == "acceleration":
            pin.forwardKinematics(m, d, q, v, self.v(s["a"]))
            return pin.getFrameClassicalAcceleration(m, d, fid, ref).vector.copy()
        if base == "jacobian_dot":
            pin.computeJointJacobiansTimeVariation(m, d, q, v)
            pin.updateFramePlacements(m, d)
            return self.cols(pin.getFrameJacobianTimeVariation(m, d, fid, ref))
        raise KeyError(kind)

    def tau(self, s: dict) -> np.ndarray:
        """A plausible torque for forward dynamics: Pinocchio's ID at the sample's a."""
        return self.evaluate("inverse_dynamics", s)

    # --- derivatives, Pinocchio's way, in casadyn's layout (q in the tangent space)
    def wrench_jacobian(self, q_cd: np.ndarray) -> np.ndarray:
        """W (nv x 6 nb): the generalized force of casadyn's f_ext is W vec(f_ext), column
        6 b + k for entry k of body b's wrench (in the link frame, about its origin), i.e.
        W = [J_0^T D_0, J_1^T D_1, ...] with J_b Pinocchio's LOCAL Jacobian of body b's joint
        and D_b the change of frame of fext() (the identity but for planar joints)."""
        pin, m, d = self.pin, self.model, self.data
        pin.computeJointJacobians(m, d, self.q(q_cd))
        blocks = []
        for jid in self.body_joint:
            J = self.cols(pin.getJointJacobian(m, d, jid, pin.LOCAL))
            D = (self.link_in_joint[jid].toDualActionMatrix() if jid in self.link_in_joint
                 else np.eye(6))
            blocks.append(J.T @ D)
        return np.hstack(blocks)

    def derivatives(self, function: str, s: dict) -> dict:
        """Pinocchio's analytical derivatives of a catalogue function at sample s, named as
        casadyn's `<function>_derivatives` outputs, nv x nv (nv x 6 nb for f_ext) in casadyn's
        order: computeRNEADerivatives (with fext for _fext, with a = 0 and gravity zero for
        coriolis), computeABADerivatives (with fext for _fext), the upper triangles of M and
        Minv mirrored, computeGeneralizedGravityDerivatives; d/df_ext from wrench_jacobian;
        dIntegrate and dDifference (ARG0, ARG1)."""
        pin, m, d = self.pin, self.model, self.data
        sym = lambda X: self.mat(np.triu(X) + np.triu(X, 1).T)  # noqa: E731
        if function in ("integrate", "difference"):
            if function == "integrate":
                q, dv = self.q(s["q"]), self.v(s["dv"])
                return {"dq_next_dq": self.mat(pin.dIntegrate(m, q, dv, pin.ARG0)),
                        "dq_next_ddv": self.mat(pin.dIntegrate(m, q, dv, pin.ARG1))}
            q0, q1 = self.q(s["q0"]), self.q(s["q1"])
            return {"ddv_dq0": self.mat(pin.dDifference(m, q0, q1, pin.ARG0)),
                    "ddv_dq1": self.mat(pin.dDifference(m, q0, q1, pin.ARG1))}
        q = self.q(s["q"])
        if function == "gravity":
            return {"dg_dq": self.mat(pin.computeGeneralizedGravityDerivatives(m, d, q))}
        v = self.v(s["v"])
        fext = function.endswith("_fext")
        extra = [self.fext(s["f_ext"])] if fext else []
        if function == "coriolis":
            gravity = m.gravity.copy()
            m.gravity = pin.Motion.Zero()
            try:
                pin.computeRNEADerivatives(m, d, q, v, np.zeros(m.nv))
            finally:
                m.gravity = gravity
            return {"dc_dq": self.mat(d.dtau_dq), "dc_dv": self.mat(d.dtau_dv)}
        if function in ("inverse_dynamics", "inverse_dynamics_fext"):
            pin.computeRNEADerivatives(m, d, q, v, self.v(s["a"]), *extra)
            out = {"dtau_dq": self.mat(d.dtau_dq), "dtau_dv": self.mat(d.dtau_dv),
                   "dtau_da": sym(d.M)}
            if fext:
                out["dtau_df_ext"] = -self.wrench_jacobian(s["q"])
            return out
        if function in ("forward_dynamics", "forward_dynamics_crba", "forward_dynamics_fext"):
            pin.computeABADerivatives(m, d, q, v, self.v(s["tau"]), *extra)
            out = {"da_dq": self.mat(d.ddq_dq), "da_dv": self.mat(d.ddq_dv),
                   "da_dtau": sym(d.Minv)}
            if fext:
                out["da_df_ext"] = out["da_dtau"] @ self.wrench_jacobian(s["q"])
            return out
        raise KeyError(function)


def frames_to_check(model_info: dict, everything: bool) -> list[str]:
    """Every link (all frames, or a small model), or else the leaves, the root and the links of the first and last bodies."""
    frames = model_info["frames"]
    if everything or len(model_info["bodies"]) <= 10:
        return [f["name"] for f in frames]
    bodies = model_info["bodies"]
    has_child_body = {b["parent"] for b in bodies}
    leaves = [f["name"] for f in frames
              if f["body"] >= 0 and f["body"] not in has_child_body]
    # a leaf body's links, one per body (the first in file order), plus a merged link if any
    chosen, seen = [], set()
    for f in frames:
        if f["name"] in leaves and f["body"] not in seen:
            chosen.append(f["name"])
            seen.add(f["body"])
    chosen.insert(0, frames[0]["name"])
    merged = [f["name"] for f in frames if f["body"] >= 0 and f["name"] not in
              {b["name"] for b in bodies}]
    if merged and merged[0] not in chosen:
        chosen.append(merged[0])
    return list(dict.fromkeys(chosen))


def pinocchio_results(robot: Robot, n: int, seed: int = 1, all_frames: bool = False,
                      functions=None, kinds=None) -> list[Result]:
    """Every catalogue function of casadyn against Pinocchio on n samples (or `functions`, and
    the frame kinds `kinds`)."""
    pr = PinocchioRobot(robot)
    samples = make_samples(pr.info, n, seed)
    for s in samples:
        s["tau"] = pr.tau(s)
    results = []
    for fn in functions or pinocchio_functions():
        ours = evaluate(robot.path, fn, [inputs_of(fn, s) for s in samples], robot.floating,
                        options=robot.options())
        mine = [o[output_of(fn)] for o in ours]
        theirs = [pr.evaluate(fn, s) for s in samples]
        note = ""
        if fn == "forward_dynamics_crba":
            note = "(vs Pinocchio ABA)"
        results.append(compare(robot.name, fn, "pinocchio", mine, theirs, note))
        if fn in ("forward_dynamics", "forward_dynamics_fext"):
            # ID(FD(tau)) - tau, Pinocchio's ID on casadyn's accelerations: the measure that
            # does not depend on the conditioning of M.
            resid_fn = "inverse_dynamics" if fn == "forward_dynamics" else "inverse_dynamics_fext"
            back = [pr.evaluate(resid_fn, {**s, "a": a}) for s, a in zip(samples, mine)]
            results.append(compare(robot.name, f"{fn} residual ID(FD(tau))-tau", "pinocchio",
                                   back, [s["tau"] for s in samples]))
    for frame in frames_to_check(pr.info, all_frames):
        for kind in kinds or frame_kinds():
            fn = frame_function(kind, frame)
            ours = evaluate(robot.path, fn, [inputs_of(fn, s) for s in samples], robot.floating,
                        options=robot.options())
            theirs = [pr.evaluate(kind, s, frame) for s in samples]
            results.append(compare(robot.name, fn, "pinocchio",
                                   [o[output_of(kind)] for o in ours], theirs))
    return results


def pinocchio_gravity_results(robot: Robot, n: int, gravity, seed: int = 2) -> list[Result]:
    """inverse_dynamics and potential_energy under a non-default gravity (--gravity)."""
    pr = PinocchioRobot(robot, gravity)
    samples = make_samples(pr.info, n, seed)
    results = []
    for fn in ("inverse_dynamics", "gravity", "potential_energy"):
        ours = evaluate(robot.path, fn, [inputs_of(fn, s) for s in samples], robot.floating,
                        gravity=gravity)
        theirs = [pr.evaluate(fn, s) for s in samples]
        results.append(compare(robot.name, f"{fn} g={list(gravity)}", "pinocchio",
                               [o[output_of(fn)] for o in ours], theirs))
    return results


def derivative_functions() -> list[str]:
    """The catalogue functions with analytical derivatives, which casadyn's numeric path (eval)
    answers on double; PinocchioRobot.derivatives has a reference for each, and for integrate
    and difference (generated only)."""
    return [k for k, e in catalogue().items() if e["analytical_derivatives"]]


def pinocchio_derivative_results(robot: Robot, n: int, seed: int = 5, functions=None,
                                 ours=None, samples=None) -> list[Result]:
    """casadyn's `<fn>_derivatives` against PinocchioRobot.derivatives on n samples
    (make_samples, tau in [-5, 5]), one Result per output (function "<fn>_derivatives.<out>").
    ours(fn, inputs) -> one dict of outputs per input dict: by default casadyn eval on
    "<fn>_derivatives" (the numeric path); the tests pass the generated functions instead."""
    pr = PinocchioRobot(robot)
    if samples is None:
        samples = make_samples(pr.info, n, seed, tau=True)
    if ours is None:
        def ours(fn, inputs):
            return evaluate(robot.path, f"{fn}_derivatives", inputs, robot.floating,
                            options=robot.options())
    results = []
    for fn in functions or derivative_functions():
        mine = ours(fn, [inputs_of(fn, s) for s in samples])
        theirs = [pr.derivatives(fn, s) for s in samples]
        if set(mine[0]) != set(theirs[0]):
            raise AssertionError(f"{robot.name} {fn}_derivatives: outputs {sorted(mine[0])}, "
                                 f"Pinocchio's {sorted(theirs[0])}")
        for out in theirs[0]:
            results.append(compare(robot.name, f"{fn}_derivatives.{out}", "pinocchio",
                                   [o[out] for o in mine], [t[out] for t in theirs]))
    return results


# ----------------------------------------------------------------------------- PyBullet

class BulletRobot:
    """A fixed-base PyBullet body of a robot, casadyn's layout mapped onto it by joint name."""

    def __init__(self, robot: Robot, gravity=(0.0, 0.0, -9.81)):
        import pybullet as p
        self.p = p
        self.robot = robot
        self.info = info(robot.path, False)
        self.client = p.connect(p.DIRECT)
        p.setGravity(*gravity, physicsClientId=self.client)
        self.body = p.loadURDF(str(robot.path), useFixedBase=True,
                               flags=p.URDF_USE_INERTIA_FROM_FILE, physicsClientId=self.client)
        # PyBullet's q/v: the movable joints in its own (URDF) joint index order.
        names = []
        for k in range(p.getNumJoints(self.body, physicsClientId=self.client)):
            ji = p.getJointInfo(self.body, k, physicsClientId=self.client)
            if ji[2] in (p.JOINT_REVOLUTE, p.JOINT_PRISMATIC):
                names.append(ji[1].decode())
            elif ji[2] != p.JOINT_FIXED:
                raise AssertionError(f"{robot.name}: PyBullet joint type {ji[2]}")
        index = {name: i for i, name in enumerate(names)}
        if len(names) != self.info["nv"]:
            raise AssertionError(f"{robot.name}: PyBullet has {len(names)} movable joints, "
                                 f"casadyn nv = {self.info['nv']}")
        self.v_map = np.array([index[j["name"]] for j in self.info["joints"]])

    def close(self):
        self.p.disconnect(self.client)

    def _b(self, x):  # casadyn order -> PyBullet order
        out = np.zeros(len(x))
        out[self.v_map] = x
        return out.tolist()

    def inverse_dynamics(self, s):
        tau = self.p.calculateInverseDynamics(self.body, self._b(s["q"]), self._b(s["v"]),
                                              self._b(s["a"]), physicsClientId=self.client)
        return np.asarray(tau)[self.v_map]

    def mass_matrix(self, s):
        M = np.asarray(self.p.calculateMassMatrix(self.body, self._b(s["q"]),
                                                  physicsClientId=self.client))
        return M[np.ix_(self.v_map, self.v_map)]

    def gravity(self, s):
        z = np.zeros(len(s["q"]))
        return self.inverse_dynamics({"q": s["q"], "v": z, "a": z})


def bullet_supports(robot: Robot) -> str:
    """Why PyBullet cannot represent the robot as casadyn does ('' if it can)."""
    if robot.floating:
        return "floating base: calculateInverseDynamics is compared with useFixedBase only"
    kinds = {j["type"] for j in info(robot.path, False)["joints"]}
    if kinds - {"revolute", "continuous", "prismatic"}:
        return f"joint types {sorted(kinds - {'revolute', 'continuous', 'prismatic'})}"
    return ""


def _rpy_of(R: np.ndarray) -> tuple:
    pitch = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    return math.atan2(R[2, 1], R[2, 2]), pitch, math.atan2(R[1, 0], R[0, 0])


def _rotation_of_rpy(r, p, y) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = (math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y),
                              math.sin(y))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


@functools.lru_cache(maxsize=None)
def principal_axes_urdf(path: Path) -> Path:
    """The same robot with every inertia tensor written in its principal axes (the inertial
    origin's rpy turned to the eigenvectors, the tensor diagonal), visuals and collisions
    replaced by boxes. Bullet diagonalises each tensor itself with a Jacobi iteration that stops at a
    relative threshold of 1e-6 (BulletUrdfImporter::getMassAndInertia: threshold 1.0e-6, 30
    iterations); on this file it has nothing left to do."""
    import tempfile
    import xml.etree.ElementTree as ET
    tree = ET.parse(path)
    for link in tree.getroot().findall("link"):
        for e in link.findall("visual"):
            link.remove(e)
        for e in link.findall("collision"):  # a box instead of a mesh (no mesh paths here);
            geometry = e.find("geometry")     # PyBullet wants the collision shapes kept
            if geometry is not None:
                for g in list(geometry):
                    geometry.remove(g)
                ET.SubElement(geometry, "box", size="0.01 0.01 0.01")
        inertial = link.find("inertial")
        if inertial is None or inertial.find("inertia") is None:
            continue
        origin = inertial.find("origin")
        if origin is None:
            origin = ET.SubElement(inertial, "origin")
        rpy = [float(x) for x in origin.get("rpy", "0 0 0").split()]
        e = inertial.find("inertia")
        g = {k: float(e.get(k, "0")) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
        inertia = np.array([[g["ixx"], g["ixy"], g["ixz"]], [g["ixy"], g["iyy"], g["iyz"]],
                            [g["ixz"], g["iyz"], g["izz"]]])
        R0 = _rotation_of_rpy(*rpy)
        w, V = np.linalg.eigh(R0 @ inertia @ R0.T)
        if np.linalg.det(V) < 0:
            V[:, 0] = -V[:, 0]
        origin.set("rpy", " ".join(repr(float(x)) for x in _rpy_of(V)))
        for k, val in zip(("ixx", "iyy", "izz"), w):
            e.set(k, repr(float(val)))
        for k in ("ixy", "ixz", "iyz"):
            e.set(k, "0")
    out = Path(tempfile.mkdtemp(prefix="casadyn-principal-")) / path.name
    tree.write(out)
    return out


def bullet_results(robot: Robot, n: int, seed: int = 3, principal: bool = False) -> list[Result]:
    """PyBullet on the URDF as written, or (principal) on principal_axes_urdf(robot.path),
    casadyn on the same file."""
    if principal:
        robot = Robot(robot.name + " (principal axes)", principal_axes_urdf(robot.path))
    br = BulletRobot(robot)
    try:
        samples = make_samples(br.info, n, seed)
        results = []
        for fn, theirs_of in (("inverse_dynamics", br.inverse_dynamics),
                              ("mass_matrix", br.mass_matrix), ("gravity", br.gravity)):
            ours = evaluate(robot.path, fn, [inputs_of(fn, s) for s in samples])
            results.append(compare(robot.name, fn, "pybullet", [o[output_of(fn)] for o in ours],
                                   [theirs_of(s) for s in samples]))
        return results
    finally:
        br.close()
