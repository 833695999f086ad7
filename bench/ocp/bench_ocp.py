#!/usr/bin/env python3
"""The optimiser benchmark: optimal control problems solved with IPOPT through each route a
user has to casadyn's dynamics (and to the peers), one row per (problem, route, Hessian), each
row in a fresh process.

Routes:
  compiled      casadyn's generated library: casadi.external with the derivative symbols
                (jac_, adj1_, jac_adj1_), the NLP an MX graph of calls into it
  sx            robot.function(...) (SX) in Opti, CasADi's AD in its virtual machine
  sx_expand     the same with Opti's expand=True (the NLP expanded into one SX graph)
  sx_jit        the expanded NLP compiled by CasADi's jit (gcc -O1), time-limited
  urdf2casadi   urdf2casadi 1.0.0 as its README uses it (URDFparser(), which jit-compiles its
                functions and their derivatives with -Ofast); fixed-base chains only
  pinocchio     Pinocchio's numeric aba in a casadi.Callback whose Jacobian is
                computeABADerivatives (limited-memory Hessian only); UR5 only

Problems (fixed here, posed as a user would; not tuned to any route):
  ur5_p2p       UR5 (models/paper) point to point in 2 s, RK4 multiple shooting on forward
                dynamics, least torque sum |tau|^2 dt, torques within the URDF's efforts, q within
                its limits, at rest at both ends; N intervals; initial guess q interpolated, v, tau 0
  panda_reach   Panda (example-robot-data, fingers locked) reaching a point 0.2 m off its start
                in each axis in 1.5 s with its hand's orientation within 0.1 rad (pose:panda_hand
                in the NLP), RK4 on forward dynamics, least torque, at rest at the end
  solo_stand    Solo12 (floating) rising 5 cm from a crouch in 1 s (examples/quadruped_stand.py):
                the feet's forces decision variables in a friction pyramid (mu = 0.7), passed to
                forward_dynamics_fext, the feet's positions held (pose:FOOT), semi-implicit
                Euler with `integrate`, least joint torque, at rest at both ends
  talos_squat   Talos (floating, 38 DOF) lowering its base 5 cm in 1 s, both soles held by 6-D
                wrenches (decision variables, friction pyramid, centre of pressure in the sole)
                on forward_dynamics_fext, the soles' poses held (--row only: not in the run,
                see ROWS)

    .venv/bin/python bench/ocp/bench_ocp.py --out docs/benchmarks/results/ocp.json [--timeout S]
    .venv/bin/python bench/ocp/bench_ocp.py --row PROBLEM ROUTE HESSIAN N   # one row, JSON
    .venv/bin/python bench/ocp/bench_ocp.py --render docs/benchmarks/results/ocp.json

Columns: setup (code generation, compilation, NLP set-up, seconds), first solve, warm solve
(a second solve() of the same NLP from the same initial guess, after every compilation),
iterations, seconds inside the NLP's functions (CasADi's t_wall_nlp_*), final cost.
"""
import argparse
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
# tests/ for the package `oracles` (tests/oracles/robot_data.py: example-robot-data's paths)
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT / "examples"))

import quadruped_stand  # noqa: E402  (its feet_functions: the same problem as the example)
from oracles import robot_data  # noqa: E402

UR5 = ROOT / "models/paper/ur5_mod.urdf"
PANDA = robot_data.robot_data("panda_description/urdf/panda.urdf")
SOLO = robot_data.robot_data("solo_description/robots/solo12.urdf")
TALOS = robot_data.robot_data("talos_data/robots/talos_reduced.urdf")
PANDA_LOCK = {"panda_finger_joint1": 0.0, "panda_finger_joint2": 0.0}
FEET = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]

# The rows of the run: (problem, route, hessian, N). urdf2casadi jit-compiles for minutes
# (fixed-base chains only: not Solo12; on the Panda its chain panda_link0 -> panda_hand would
# drop the fingers' inertia, another model); the NLP jit once, on the smallest problem.
ROWS = ([("ur5_p2p", r, "exact", 40)
         for r in ["compiled", "sx", "sx_expand", "sx_jit", "urdf2casadi"]] +
        [("ur5_p2p", r, "limited-memory", 40)
         for r in ["compiled", "sx", "sx_expand", "urdf2casadi", "pinocchio"]] +
        [("ur5_p2p", r, "exact", 100) for r in ["compiled", "sx", "sx_expand"]] +
        [("ur5_p2p", r, "limited-memory", 100)
         for r in ["compiled", "sx", "sx_expand", "pinocchio"]] +
        [(p, r, "exact", 40) for p in ["panda_reach", "solo_stand"]
         for r in ["compiled", "sx", "sx_expand"]])
# talos_squat is not in the run: with the limited-memory Hessian IPOPT stops at its 1000
# iterations unconverged (N = 10, compiled route), and the exact Hessian needs Talos'
# forward_dynamics_fext second order, which generate's default limit leaves out.
JIT_TIMEOUT = 600  # seconds for the sx_jit row


# --------------------------------------------------------------------------- dynamics providers
class Casadyn:
    """casadyn's functions for a route: compiled (externals) or SX."""

    def __init__(self, robot, route, functions, options=None):
        import casadyn  # noqa: F401

        self.functions = {}
        options = options or {}
        if route == "compiled":
            self.dir = tempfile.mkdtemp(prefix="casadyn-ocp-", dir=os.getcwd())
            lib = robot.generate(self.dir, functions=[f for f, _ in functions], **options)
            for name, key in functions:  # the plain name: pose:panda_hand is pose_panda_hand
                self.functions[key] = lib[name.replace(":", "_")]
        else:
            for name, key in functions:
                self.functions[key] = robot.function(name, **options)

    def __getitem__(self, key):
        return self.functions[key]


def rk4(f, x, u, dt):
    k1 = f(x, u)
    k2 = f(x + dt / 2 * k1, u)
    k3 = f(x + dt / 2 * k2, u)
    k4 = f(x + dt * k3, u)
    return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def urdf2casadi_parser(path):
    from urdf2casadi import urdfparser

    parser = urdfparser.URDFparser()  # its README's way: jit with -Ofast
    parser.from_file(str(path))
    return parser


def pinocchio_fd(path):
    """forward dynamics as a casadi.Callback on Pinocchio's aba, its Jacobian a Callback on
    computeABADerivatives (the callbacks are returned too: they must stay alive)."""
    import casadi as cs
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    n = model.nv

    class Numeric(cs.Callback):
        """numpy code as a casadi.Callback: its sparsities, its evaluation, its Jacobian."""

        def __init__(self, name, sparsity_in, sparsity_out, evaluate, jacobian=None):
            cs.Callback.__init__(self)
            self.sp_in, self.sp_out = sparsity_in, sparsity_out
            self.evaluate, self.jac = evaluate, jacobian
            self.construct(name, {"enable_fd": False})

        def get_n_in(self):
            return len(self.sp_in)

        def get_n_out(self):
            return len(self.sp_out)

        def get_sparsity_in(self, i):
            return self.sp_in[i]

        def get_sparsity_out(self, i):
            return self.sp_out[i]

        def eval(self, arg):
            return self.evaluate(*(np.array(a).ravel() for a in arg))

        def has_jacobian(self):
            return self.jac is not None

        def get_jacobian(self, name, inames, onames, opts):
            return self.jac

    def derivatives(q, v, tau, _out_a):
        pin.computeABADerivatives(model, data, q, v, tau)
        minv = np.triu(data.Minv)
        minv = minv + minv.T - np.diag(np.diag(minv))
        return [data.ddq_dq.copy(), data.ddq_dv.copy(), minv]

    vector = cs.Sparsity.dense(n, 1)
    jac = Numeric("pin_jac_fd", [vector] * 3 + [cs.Sparsity(n, 1)], [cs.Sparsity.dense(n, n)] * 3,
                  derivatives)
    f = Numeric("pin_fd", [vector] * 3, [vector],
                lambda q, v, tau: [pin.aba(model, data, q, v, tau).copy()], jac)
    return f, [f, jac]


# --------------------------------------------------------------------------- problems
def least_torque_rk4(fd, n, N, duration, q_start):
    """An Opti of x = (q, v) at N + 1 knots and torques on N intervals, RK4 multiple shooting
    on fd, least sum |tau|^2 dt, starting at rest at q_start: (opti, X, U)."""
    import casadi as cs

    dt = duration / N
    opti = cs.Opti()
    X, U = opti.variable(2 * n, N + 1), opti.variable(n, N)
    x, u = cs.MX.sym("x", 2 * n), cs.MX.sym("u", n)
    ode = cs.Function("ode", [x, u], [cs.vertcat(x[n:], fd(x[:n], x[n:], u))])
    step = cs.Function("step", [x, u], [rk4(ode, x, u, dt)]).map(N)
    opti.subject_to(X[:, 1:] == step(X[:, :N], U))
    opti.minimize(cs.sumsqr(U) * dt)
    opti.subject_to(X[:, 0] == np.concatenate([q_start, np.zeros(n)]))
    return opti, X, U


def within_limits(opti, robot, X, U):
    """Torques within the URDF's efforts, q within its joint limits."""
    for i, joint in enumerate(robot.joints):
        opti.subject_to(opti.bounded(-joint["effort"], U[i, :], joint["effort"]))
        opti.subject_to(opti.bounded(joint["lower"], X[i, :], joint["upper"]))


def ur5_p2p(route, N, fd=None):
    """fd: a forward-dynamics function to use instead of the route's (analytical_jacobian.py)."""
    import casadyn

    robot = casadyn.Robot(UR5)
    n, T = 6, 2.0
    keep = []
    if fd is None and route == "urdf2casadi":
        fd = urdf2casadi_parser(UR5).get_forward_dynamics_aba("base_link", "tool0",
                                                              gravity=[0, 0, -9.81])
    elif fd is None and route == "pinocchio":
        fd, keep = pinocchio_fd(UR5)
    elif fd is None:
        fd = Casadyn(robot, route, [("forward_dynamics", "fd")])["fd"]
    q_start, q_goal = np.zeros(n), np.array([1.2, -1.0, 1.5, -0.5, 1.0, 0.5])
    opti, X, U = least_torque_rk4(fd, n, N, T, q_start)
    opti.subject_to(X[:, N] == np.concatenate([q_goal, np.zeros(n)]))
    within_limits(opti, robot, X, U)
    opti.set_initial(X[:n, :], np.linspace(q_start, q_goal, N + 1).T)
    return opti, keep


def panda_reach(route, N):
    import casadi as cs
    import casadyn

    robot = casadyn.Robot(PANDA, lock=PANDA_LOCK)
    n, T = 7, 1.5
    q0 = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
    T0 = np.array(robot.evaluate("pose:panda_hand", q0)).reshape(4, 4, order="F")
    target = T0[:3, 3] + 0.2
    if route == "urdf2casadi":
        parser = urdf2casadi_parser(PANDA)
        fd = parser.get_forward_dynamics_aba("panda_link0", "panda_hand", gravity=[0, 0, -9.81])
        pose = parser.get_forward_kinematics("panda_link0", "panda_hand")["T_fk"]
    else:
        f = Casadyn(robot, route, [("forward_dynamics", "fd"), ("pose:panda_hand", "pose")])
        fd, pose = f["fd"], f["pose"]
    opti, X, U = least_torque_rk4(fd, n, N, T, q0)
    opti.subject_to(X[n:, N] == 0)
    hand = cs.densify(pose(X[:n, N]))
    opti.subject_to(hand[:3, 3] == target)
    # orientation within 0.1 rad of the start's: trace(R0^T R) >= 1 + 2 cos(0.1)
    opti.subject_to(cs.trace(cs.mtimes(T0[:3, :3].T, hand[:3, :3])) >= 1 + 2 * np.cos(0.1))
    within_limits(opti, robot, X, U)
    opti.set_initial(X[:n, :], np.tile(q0, (N + 1, 1)).T)
    return opti, []


def solo_stand(route, N):
    """examples/quadruped_stand.py's problem: the feet held by point forces (decision variables,
    world axes, friction pyramid mu = 0.7) passed to forward_dynamics_fext, the feet's positions
    fixed, the base rising 5 cm in 1 s from a crouch, at rest at both ends, least joint torque."""
    import casadi as cs
    import casadyn

    robot = casadyn.Robot(SOLO, floating_base=True)
    nq, nv, T, mu = robot.nq, robot.nv, 1.0, 0.7
    frames = {f["name"]: f for f in robot.frames}
    feet = [frames[name] for name in FEET]
    names = (["forward_dynamics_fext", "integrate"] + [f"pose:{f['name']}" for f in feet] +
             [f"pose:{robot.bodies[f['body']]['name']}" for f in feet])
    f = Casadyn(robot, route, [(name, name) for name in names])
    fd, integrate = f["forward_dynamics_fext"], f["integrate"]
    foot_pose = [f[f"pose:{g['name']}"] for g in feet]
    body_pose = [f[f"pose:{robot.bodies[g['body']]['name']}"] for g in feet]
    f_ext, feet_at = quadruped_stand.feet_functions(robot, feet, foot_pose, body_pose)
    q = cs.MX.sym("q", nq)
    q0 = np.concatenate([[0, 0, 0.2, 0, 0, 0, 1], [0, 1.0, -2.0] * 2 + [0, -1.0, 2.0] * 2])
    feet0 = feet_at(q0).full()
    dt = T / N
    opti = cs.Opti()
    Q, V = opti.variable(nq, N + 1), opti.variable(nv, N + 1)
    U, F = opti.variable(nv - 6, N), opti.variable(3 * len(feet), N)
    v, u, fk = cs.MX.sym("v", nv), cs.MX.sym("u", nv - 6), cs.MX.sym("f", 3 * len(feet))
    a = fd(q, v, cs.vertcat(cs.MX(6, 1), u), f_ext(q, cs.reshape(fk, 3, len(feet))))
    v_next = v + dt * a
    step = cs.Function("step", [q, v, u, fk], [integrate(q, dt * v_next), v_next]).map(N)
    Q_next, V_next = step(Q[:, :N], V[:, :N], U, F)
    opti.subject_to(Q[:, 1:] == Q_next)
    opti.subject_to(V[:, 1:] == V_next)
    opti.subject_to(Q[:, 0] == q0)
    opti.subject_to(V[:, 0] == 0)
    opti.subject_to(V[:, N] == 0)
    opti.subject_to(Q[:7, N] == np.array([0, 0, 0.25, 0, 0, 0, 1]))
    opti.subject_to(feet_at.map(N)(Q[:, 1:]) == np.tile(feet0, (1, N)))
    for k in range(len(feet)):
        fx, fy, fz = F[3 * k, :], F[3 * k + 1, :], F[3 * k + 2, :]
        opti.subject_to(fz >= 0)
        opti.subject_to(opti.bounded(-mu * fz, fx, mu * fz))
        opti.subject_to(opti.bounded(-mu * fz, fy, mu * fz))
    opti.minimize(cs.sumsqr(U) * dt)
    weight = 9.81 * sum(b["mass"] for b in robot.bodies)
    opti.set_initial(Q, np.tile(q0, (N + 1, 1)).T)
    opti.set_initial(F, np.tile([0, 0, weight / len(feet)] * len(feet), (N, 1)).T)
    return opti, []


def talos_squat(route, N):
    """Talos (floating, 38 DOF) lowering its base 5 cm in 1 s and coming to rest, both soles held
    by 6-D wrenches (decision variables in the sole frames: normal force >= 0, friction pyramid
    mu = 0.7, centre of pressure within 5 x 10 cm) passed to forward_dynamics_fext on the ankle
    links, the soles' poses held (pose:left_sole_link, pose:right_sole_link), semi-implicit
    Euler with `integrate`, least joint torque."""
    import casadi as cs
    import casadyn

    robot = casadyn.Robot(TALOS, floating_base=True)
    nq, nv, nb, T, mu = robot.nq, robot.nv, robot.nb, 1.0, 0.7
    frames = {f["name"]: f for f in robot.frames}
    soles = [frames["left_sole_link"], frames["right_sole_link"]]
    names = (["forward_dynamics_fext", "integrate"] + [f"pose:{f['name']}" for f in soles])
    f = Casadyn(robot, route, [(name, name) for name in names])
    fd, integrate = f["forward_dynamics_fext"], f["integrate"]
    sole_pose = [f[f"pose:{s['name']}"] for s in soles]
    q, w = cs.MX.sym("q", nq), cs.MX.sym("w", 12)
    columns = [cs.MX.zeros(6, 1) for _ in range(nb)]
    for k, sole in enumerate(soles):  # the sole frames' axes are their bodies' (rpy 0)
        force, moment = w[6 * k:6 * k + 3], w[6 * k + 3:6 * k + 6]
        columns[sole["body"]] += cs.vertcat(force,
                                            moment + cs.cross(cs.DM(sole["xyz"]), force))
    f_ext = cs.Function("f_ext", [w], [cs.horzcat(*columns)])

    def sole_error(q, reference):  # position, and the skew part of R0^T R
        errors = []
        for P, (p0, R0) in zip(sole_pose, reference):
            T_ = cs.densify(P(q))
            M = cs.mtimes(R0.T, T_[:3, :3])
            errors += [T_[:3, 3] - p0, cs.vertcat(M[2, 1] - M[1, 2], M[0, 2] - M[2, 0],
                                                  M[1, 0] - M[0, 1])]
        return cs.vertcat(*errors)

    joints = {j["name"]: j for j in robot.joints}
    q0 = np.zeros(nq)
    q0[6] = 1.0
    for side in ("left", "right"):
        for name, value in (("3", -0.4), ("4", 0.8), ("5", -0.4)):
            q0[joints[f"leg_{side}_{name}_joint"]["idx_q"]] = value
    z = min(np.array(robot.evaluate("pose:" + s["name"], q0)).reshape(4, 4, order="F")[2, 3]
            for s in soles)
    q0[2] = -z
    reference = []
    for s in soles:
        T0 = np.array(robot.evaluate("pose:" + s["name"], q0)).reshape(4, 4, order="F")
        reference.append((T0[:3, 3], T0[:3, :3]))
    dt = T / N
    opti = cs.Opti()
    Q, V = opti.variable(nq, N + 1), opti.variable(nv, N + 1)
    U, W = opti.variable(nv - 6, N), opti.variable(12, N)
    v, u, wk = cs.MX.sym("v", nv), cs.MX.sym("u", nv - 6), cs.MX.sym("wk", 12)
    a = fd(q, v, cs.vertcat(cs.MX(6, 1), u), f_ext(wk))
    v_next = v + dt * a
    step = cs.Function("step", [q, v, u, wk], [integrate(q, dt * v_next), v_next]).map(N)
    Q_next, V_next = step(Q[:, :N], V[:, :N], U, W)
    held = cs.Function("held", [q], [sole_error(q, reference)]).map(N)
    opti.subject_to(Q[:, 1:] == Q_next)
    opti.subject_to(V[:, 1:] == V_next)
    opti.subject_to(held(Q[:, 1:]) == 0)
    opti.subject_to(Q[:, 0] == q0)
    opti.subject_to(V[:, 0] == 0)
    opti.subject_to(V[:, N] == 0)
    opti.subject_to(Q[2, N] == q0[2] - 0.05)
    for k in range(2):
        fx, fy, fz = W[6 * k, :], W[6 * k + 1, :], W[6 * k + 2, :]
        nx, ny = W[6 * k + 3, :], W[6 * k + 4, :]
        opti.subject_to(fz >= 0)
        opti.subject_to(opti.bounded(-mu * fz, fx, mu * fz))
        opti.subject_to(opti.bounded(-mu * fz, fy, mu * fz))
        opti.subject_to(opti.bounded(-0.025 * fz, nx, 0.025 * fz))
        opti.subject_to(opti.bounded(-0.05 * fz, ny, 0.05 * fz))
    opti.minimize(cs.sumsqr(U) * dt)
    weight = 9.81 * sum(b["mass"] for b in robot.bodies)
    opti.set_initial(Q, np.tile(q0, (N + 1, 1)).T)
    opti.set_initial(W, np.tile([0, 0, weight / 2, 0, 0, 0] * 2, (N, 1)).T)
    return opti, []


PROBLEMS = {"talos_squat": talos_squat, "ur5_p2p": ur5_p2p, "panda_reach": panda_reach, "solo_stand": solo_stand}


# --------------------------------------------------------------------------- one row
def nlp_seconds(stats):
    return sum(v for k, v in stats.items() if k.startswith("t_wall_nlp_"))


def row(problem, route, hessian, N):
    start = time.perf_counter()
    opti, keep = PROBLEMS[problem](route, N)
    ipopt = {"print_level": 0, "sb": "yes", "max_iter": 1000, "hessian_approximation": hessian}
    options = {"print_time": False, "expand": route in ("sx_expand", "sx_jit")}
    if route == "sx_jit":
        options.update({"jit": True, "compiler": "shell",
                        "jit_options": {"flags": ["-O1"], "verbose": False}})
    opti.solver("ipopt", options, ipopt)
    setup = time.perf_counter() - start
    out = {"problem": problem, "route": route, "hessian": hessian, "N": N, "setup_s": setup}
    start = time.perf_counter()
    sol = opti.solve_limited()
    out["first_solve_s"] = time.perf_counter() - start
    stats = opti.stats()
    out.update({"iterations": stats["iter_count"], "status": stats["return_status"],
                "cost": float(opti.debug.value(opti.f)),
                "first_nlp_s": nlp_seconds(stats)})
    start = time.perf_counter()
    opti.solve_limited()
    out["warm_solve_s"] = time.perf_counter() - start
    stats = opti.stats()
    out.update({"warm_iterations": stats["iter_count"], "warm_nlp_s": nlp_seconds(stats),
                "warm_cost": float(opti.debug.value(opti.f))})
    out["time_to_first_solution_s"] = out["setup_s"] + out["first_solve_s"]
    del sol, keep
    return out


# --------------------------------------------------------------------------- the run
def run_all(out_path, timeout, only=None, routes=None):
    results = json.loads(Path(out_path).read_text()) if Path(out_path).exists() else {"rows": []}
    done = {(r["problem"], r["route"], r["hessian"], r["N"]) for r in results["rows"]}
    for key in ROWS:
        if (only and key[0] not in only) or (routes and key[1] not in routes):
            continue
        if key in done:
            continue
        print("row", *key, flush=True)
        start = time.perf_counter()
        try:
            limit = min(timeout, JIT_TIMEOUT) if key[1] == "sx_jit" else timeout
            # its own process group (a timeout ends the compilers it started too), in a scratch
            # folder (CasADi's jit and urdf2casadi write their C files into the current one)
            scratch = tempfile.mkdtemp(prefix="casadyn-ocp-row-")
            p = subprocess.Popen([sys.executable, __file__, "--row", *map(str, key)],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                 start_new_session=True, cwd=scratch)
            try:
                stdout, stderr = p.communicate(timeout=limit)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, 9)
                p.communicate()
                raise
            if p.returncode == 0:
                r = json.loads(stdout.strip().splitlines()[-1])
            else:
                r = dict(zip(("problem", "route", "hessian", "N"), key),
                         status="failed: " + (stderr.strip().splitlines() or ["?"])[-1][:300])
        except subprocess.TimeoutExpired:
            r = dict(zip(("problem", "route", "hessian", "N"), key),
                     status=f"did not finish in {limit:.0f} s")
        shutil.rmtree(scratch, ignore_errors=True)
        r["wall_s"] = time.perf_counter() - start
        r["load_average"] = os.getloadavg()[0]
        r["commit"] = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                                     capture_output=True, text=True).stdout.strip()
        print(json.dumps(r), flush=True)
        results["rows"].append(r)
        results["machine"] = f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores"
        results["date"] = time.strftime("%Y-%m-%d")
        results["commit"] = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short",
                                            "HEAD"], capture_output=True, text=True).stdout.strip()
        Path(out_path).write_text(json.dumps(results, indent=1) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--row", nargs=4, metavar=("PROBLEM", "ROUTE", "HESSIAN", "N"))
    ap.add_argument("--out", help="results JSON (rows already in it are kept)")
    ap.add_argument("--only", nargs="*", help="problems to run")
    ap.add_argument("--routes", nargs="*", help="routes to run")
    ap.add_argument("--timeout", type=float, default=900, help="seconds per row")
    ap.add_argument("--render", help="write docs/benchmarks/ocp.md and ocp.png from this JSON")
    args = ap.parse_args()
    if args.row:
        p, r, h, n = args.row
        print(json.dumps(row(p, r, h, int(n))))
    elif args.out:
        run_all(args.out, args.timeout, args.only, args.routes)
    elif args.render:
        import render_ocp

        render_ocp.render(Path(args.render))
    else:
        ap.error("--row, --out or --render")


if __name__ == "__main__":
    main()
