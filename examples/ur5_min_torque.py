"""UR5 point to point in 2 s with the least torque: casadi.Opti + IPOPT, casadyn's inverse dynamics.

States q, v at N + 1 knots, accelerations a on the N intervals (constant on each: q and v
exact for that a), tau = inverse_dynamics(q_k, v_k, a_k) at the start of each interval, cost
the sum of (|tau|^2 + |v|^2) dt, torques within the URDF's effort limits, q within its joint
limits, at rest at both ends. There is no collision model: the least-torque answer lifts the
arm upright and folds the elbow on the way, where gravity costs least.

    python examples/ur5_min_torque.py                      # 50 intervals, casadyn compiled
    python examples/ur5_min_torque.py --symbolic           # casadyn's SX function instead
    python examples/ur5_min_torque.py --backend urdf2casadi # the same problem on urdf2casadi's RNEA
    python examples/ur5_min_torque.py --quick              # 10 intervals (CI)

casadyn's default route is its compiled code: robot.generate() writes and compiles the library,
and the casadi.external it returns carries its derivatives to second order (the library's
jac_, adj1_ and jac_adj1_ symbols), so IPOPT's exact Hessian runs compiled code too.

Prints the solve time and IPOPT's iterations; saves the plot (--plot, default ur5_min_torque.png).
"""
import argparse
import tempfile
import time
from pathlib import Path

import casadi as cs
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

URDF = Path(__file__).resolve().parents[1] / "models/paper/ur5_mod.urdf"
ROOT, TIP = "base_link", "tool0"
VELOCITY_WEIGHT = 1.0  # (N m s / rad)^2


def inverse_dynamics(backend, urdf, symbolic=False, out=None):
    """tau = ID(q, v, a), the joint limits and efforts, from casadyn (compiled, or its SX
    function where symbolic) or from urdf2casadi."""
    if backend == "casadyn":
        import casadyn

        robot = casadyn.Robot(str(urdf))
        lower = np.array([j["lower"] for j in robot.joints])
        upper = np.array([j["upper"] for j in robot.joints])
        effort = np.array([j["effort"] for j in robot.joints])
        if symbolic:
            return robot.function("inverse_dynamics"), lower, upper, effort
        lib = robot.generate(out, functions=["inverse_dynamics"])
        return lib["inverse_dynamics"], lower, upper, effort
    from urdf2casadi import urdfparser

    parser = urdfparser.URDFparser({"jit": False})  # SX like casadyn's: the same kind of function
    parser.from_file(str(urdf))
    _, _, upper, lower = parser.get_joint_info(ROOT, TIP)
    effort, _ = parser.get_dynamics_limits(ROOT, TIP)
    f = parser.get_inverse_dynamics_rnea(ROOT, TIP, gravity=[0.0, 0.0, -9.81])
    return f, np.array(lower), np.array(upper), np.array(effort)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--intervals", type=int, default=50)
    p.add_argument("--quick", action="store_true", help="10 intervals")
    p.add_argument("--backend", choices=["casadyn", "urdf2casadi"], default="casadyn")
    p.add_argument("--urdf", default=str(URDF))
    p.add_argument("--duration", type=float, default=2.0)
    p.add_argument("--plot", default="ur5_min_torque.png")
    p.add_argument("--symbolic", action="store_true",
                   help="casadyn's SX function instead of its compiled library")
    p.add_argument("--out", default=str(Path(tempfile.gettempdir()) / "casadyn-ur5"),
                   help="folder of the generated library (reused while up to date)")
    args = p.parse_args()
    N = 10 if args.quick else args.intervals
    if N < 1:
        p.error("--intervals must be at least 1")

    ID, lower, upper, effort = inverse_dynamics(args.backend, args.urdf, args.symbolic, args.out)
    n = ID.size1_in(0)
    dt = args.duration / N
    q_start = np.zeros(n)
    q_goal = np.array([1.2, -1.0, 1.5, -0.5, 1.0, 0.5])[:n]

    opti = cs.Opti()
    Q, V, A = opti.variable(n, N + 1), opti.variable(n, N + 1), opti.variable(n, N)
    tau = ID.map(N)(Q[:, :N], V[:, :N], A)
    # the velocities' small weight makes the answer unique where a joint moves nearly for free
    opti.minimize((cs.sumsqr(tau) + VELOCITY_WEIGHT * cs.sumsqr(V)) * dt)
    opti.subject_to(Q[:, 1:] == Q[:, :N] + dt * V[:, :N] + 0.5 * dt**2 * A)
    opti.subject_to(V[:, 1:] == V[:, :N] + dt * A)
    opti.subject_to(Q[:, 0] == q_start)
    opti.subject_to(Q[:, N] == q_goal)
    opti.subject_to(V[:, 0] == 0)
    opti.subject_to(V[:, N] == 0)
    for i in range(n):
        opti.subject_to(opti.bounded(-effort[i], tau[i, :], effort[i]))
        opti.subject_to(opti.bounded(lower[i], Q[i, :], upper[i]))
    opti.set_initial(Q, np.linspace(q_start, q_goal, N + 1).T)
    opti.solver("ipopt", {"print_time": False, "record_time": True},
                {"print_level": 0, "sb": "yes"})

    start = time.perf_counter()
    sol = opti.solve()
    wall = time.perf_counter() - start
    stats = sol.stats()
    functions = sum(v for k, v in stats.items() if k.startswith("t_wall_nlp_"))
    route = args.backend + (" symbolic" if args.symbolic else
                            " compiled" if args.backend == "casadyn" else "")
    print(f"ur5_min_torque ({route}): {N} intervals, solve {wall:.3f} s "
          f"(IPOPT {stats['t_wall_total']:.3f} s, {functions:.3f} s of it in the NLP's functions), "
          f"{stats['iter_count']} iterations, {stats['return_status']}, "
          f"cost {sol.value(opti.f):.6f}")

    t = np.linspace(0, args.duration, N + 1)
    fig, (ax_q, ax_tau) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    ax_q.plot(t, sol.value(Q).T)
    ax_q.set_ylabel("q [rad]")
    ax_tau.step(t[:N], np.atleast_2d(sol.value(tau)).T, where="post")
    ax_tau.set_ylabel("tau [N m]")
    ax_tau.set_xlabel("t [s]")
    ax_q.set_title(f"UR5 point to point, least torque ({route}, {N} intervals)")
    fig.tight_layout()
    fig.savefig(args.plot)
    print(f"plot: {args.plot}")


if __name__ == "__main__":
    main()
