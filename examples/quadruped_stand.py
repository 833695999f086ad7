"""Solo12 rising from a crouch with its feet on the ground: casadi.Opti + IPOPT on casadyn's
floating-base forward dynamics with external forces (forward_dynamics_fext).

What it models: the four feet are held by point forces, decision variables in world axes at
each foot (FL_FOOT ... frames), passed to the dynamics as f_ext on the lower legs; the feet are
held in place by constraints on their positions at every knot, the forces kept in a friction
pyramid (mu = 0.7, normal force >= 0). No impacts, no slipping, no complementarity: the feet
never leave the ground. (casadyn's forward_dynamics_contact would instead give the forces of
rigid contacts from the state and torques; here they are the optimiser's.) The base (floating
joint, quaternion) rises by --rise metres in --duration seconds, starting and ending at rest.
The cost is the joint torques squared only, so the answer stretches the legs on the way (the
base rises above its goal, where the legs hold it with less torque, and comes back). Time
stepping: semi-implicit Euler, v' = v + dt a, q' = integrate(q, dt v') (casadyn's
`integrate`: the quaternion on the manifold).

By default every casadyn function is compiled (robot.generate: casadi.external objects whose
derivatives to second order come from the same library); --symbolic uses the SX functions.

    python examples/quadruped_stand.py               # 40 intervals, compiled
    python examples/quadruped_stand.py --symbolic    # the same on the SX functions
    python examples/quadruped_stand.py --quick       # 10 intervals (CI)

Prints the solve time and IPOPT's iterations; saves the plot (--plot, default quadruped_stand.png).
"""
import argparse
import sysconfig
import tempfile
import time
from pathlib import Path

import casadi as cs
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import casadyn  # noqa: E402

URDF = (Path(sysconfig.get_paths()["purelib"]) /
        "cmeel.prefix/share/example-robot-data/robots/solo_description/robots/solo12.urdf")
FEET = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]
MU = 0.7
# crouched: base 0.2 m up, legs FL FR HL HR (HAA, HFE, KFE)
Q_LEGS = [0, 1.0, -2.0, 0, 1.0, -2.0, 0, -1.0, 2.0, 0, -1.0, 2.0]


def feet_functions(robot, feet, foot_pose, body_pose):
    """f_ext(q, F) (6 x nb, [f; n] in each body's frame about its origin) from world forces F
    (3 x feet) at the feet, and feet_at(q) (3 x feet), the feet's positions; foot_pose and
    body_pose are each foot's and its body's pose functions."""
    q, forces = cs.MX.sym("q", robot.nq), cs.MX.sym("F", 3, len(feet))
    columns = [cs.MX.zeros(6, 1) for _ in range(robot.nb)]
    for k, foot in enumerate(feet):
        f_body = cs.mtimes(cs.densify(body_pose[k](q))[:3, :3].T, forces[:, k])
        columns[foot["body"]] += cs.vertcat(f_body, cs.cross(cs.DM(foot["xyz"]), f_body))
    f_ext = cs.Function("f_ext", [q, forces], [cs.horzcat(*columns)])
    feet_at = cs.Function("feet_at", [q],
                          [cs.horzcat(*[cs.densify(T(q))[:3, 3] for T in foot_pose])])
    return f_ext, feet_at


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--intervals", type=int, default=40)
    p.add_argument("--quick", action="store_true", help="10 intervals")
    p.add_argument("--urdf", default=str(URDF))
    p.add_argument("--duration", type=float, default=1.0)
    p.add_argument("--rise", type=float, default=0.05)
    p.add_argument("--plot", default="quadruped_stand.png")
    p.add_argument("--symbolic", action="store_true",
                   help="the SX functions instead of the compiled library")
    p.add_argument("--out", default=str(Path(tempfile.gettempdir()) / "casadyn-solo12"),
                   help="folder of the generated library (reused while up to date)")
    args = p.parse_args()
    N = 10 if args.quick else args.intervals
    if N < 1:
        p.error("--intervals must be at least 1")

    robot = casadyn.Robot(args.urdf, floating_base=True)
    nq, nv = robot.nq, robot.nv
    frames = {f["name"]: f for f in robot.frames}
    feet = [frames[name] for name in FEET]
    # a = fd(q, v, tau, f_ext), q_next = integrate(q, dv), the feet's and lower legs' poses
    names = (["forward_dynamics_fext", "integrate"] + [f"pose:{f['name']}" for f in feet] +
             [f"pose:{robot.bodies[f['body']]['name']}" for f in feet])
    if args.symbolic:
        functions = [robot.function(name) for name in names]
    else:
        lib = robot.generate(args.out, functions=names)
        functions = [lib[name.replace(":", "_")] for name in names]
    fd, integrate = functions[:2]
    foot_pose, body_pose = functions[2:2 + len(feet)], functions[2 + len(feet):]

    f_ext, feet_at = feet_functions(robot, feet, foot_pose, body_pose)

    q0 = np.concatenate([[0, 0, 0.2, 0, 0, 0, 1], Q_LEGS])
    feet0 = feet_at(q0).full()
    q_goal_base = np.array([0, 0, 0.2 + args.rise, 0, 0, 0, 1])
    dt = args.duration / N

    opti = cs.Opti()
    Q, V = opti.variable(nq, N + 1), opti.variable(nv, N + 1)
    U, F = opti.variable(nv - 6, N), opti.variable(3 * len(feet), N)
    tau = cs.vertcat(cs.MX.zeros(6, N), U)
    forces_k = [cs.reshape(F[:, k], 3, len(feet)) for k in range(N)]
    A = cs.horzcat(*[fd(Q[:, k], V[:, k], tau[:, k], f_ext(Q[:, k], forces_k[k]))
                     for k in range(N)])
    opti.subject_to(V[:, 1:] == V[:, :N] + dt * A)
    opti.subject_to(Q[:, 1:] == integrate.map(N)(Q[:, :N], dt * V[:, 1:]))
    opti.subject_to(Q[:, 0] == q0)
    opti.subject_to(V[:, 0] == 0)
    opti.subject_to(V[:, N] == 0)
    opti.subject_to(Q[:7, N] == q_goal_base)
    for k in range(1, N + 1):
        opti.subject_to(feet_at(Q[:, k]) == feet0)
    for k in range(N):
        fx, fy, fz = forces_k[k][0, :], forces_k[k][1, :], forces_k[k][2, :]
        opti.subject_to(fz >= 0)
        opti.subject_to(opti.bounded(-MU * fz, fx, MU * fz))
        opti.subject_to(opti.bounded(-MU * fz, fy, MU * fz))
    opti.minimize(cs.sumsqr(U) * dt)
    weight = 9.81 * sum(b["mass"] for b in robot.bodies)
    opti.set_initial(Q, np.tile(q0, (N + 1, 1)).T)
    opti.set_initial(F, np.tile([0, 0, weight / len(feet)] * len(feet), (N, 1)).T)
    opti.solver("ipopt", {"print_time": False, "record_time": True},
                {"print_level": 0, "sb": "yes"})

    start = time.perf_counter()
    sol = opti.solve()
    wall = time.perf_counter() - start
    stats = sol.stats()
    functions = sum(v for k, v in stats.items() if k.startswith("t_wall_nlp_"))
    route = "symbolic" if args.symbolic else "compiled"
    print(f"quadruped_stand ({route}): {N} intervals, solve {wall:.3f} s "
          f"(IPOPT {stats['t_wall_total']:.3f} s, {functions:.3f} s of it in the NLP's functions), "
          f"{stats['iter_count']} iterations, {stats['return_status']}, "
          f"cost {sol.value(opti.f):.6f}")
    Qs, Fs = sol.value(Q), sol.value(F)
    drift = max(float(np.abs(feet_at(Qs[:, k]).full() - feet0).max()) for k in range(N + 1))
    print(f"base height {Qs[2, 0]:.3f} -> {Qs[2, N]:.3f} m, feet moved at most {drift:.1e} m, "
          f"normal forces {Fs[2::3].sum(axis=0).min():.2f} .. {Fs[2::3].sum(axis=0).max():.2f} N "
          f"(weight {weight:.2f} N)")

    t = np.linspace(0, args.duration, N + 1)
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
    axes[0].plot(t, Qs[2])
    axes[0].set_ylabel("base z [m]")
    axes[1].step(t[:N], np.atleast_2d(sol.value(U)).T, where="post")
    axes[1].set_ylabel("joint torques [N m]")
    for k, name in enumerate(FEET):
        axes[2].step(t[:N], np.atleast_1d(Fs[3 * k + 2]), where="post", label=name)
    axes[2].set_ylabel("normal force [N]")
    axes[2].legend(fontsize="small")
    axes[2].set_xlabel("t [s]")
    axes[0].set_title(f"Solo12 rising, feet held by point forces ({N} intervals)")
    fig.tight_layout()
    fig.savefig(args.plot)
    print(f"plot: {args.plot}")


if __name__ == "__main__":
    main()
