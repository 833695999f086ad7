"""Cart-pole swing-up: casadi.Opti + IPOPT on casadyn's forward dynamics (ABA).

The pole starts hanging (theta = pi) with the cart at rest at x = 0 and ends upright (theta = 0)
at rest at x = 0 after 3 s; the only actuator is the force on the cart (|u| <= the slider's effort
limit), the cart stays on its rail (the slider's limits), cost the sum of u^2 dt. Dynamics
x' = (v, forward_dynamics(q, v, [u, 0])), one RK4 step per interval (multiple shooting).

By default the dynamics are casadyn's compiled code (robot.generate: a casadi.external whose
derivatives, to second order, come from the same library); --symbolic uses the SX function
robot.function("forward_dynamics") instead, differentiated by CasADi.

    python examples/cartpole_swingup.py                # 60 intervals, compiled
    python examples/cartpole_swingup.py --symbolic     # the same on the SX function
    python examples/cartpole_swingup.py --quick        # 20 intervals (CI)

Prints the solve time and IPOPT's iterations; saves the plot (--plot, default cartpole_swingup.png).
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

import casadyn  # noqa: E402

URDF = Path(__file__).resolve().parent / "cartpole.urdf"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--intervals", type=int, default=60)
    p.add_argument("--quick", action="store_true", help="20 intervals")
    p.add_argument("--urdf", default=str(URDF))
    p.add_argument("--duration", type=float, default=3.0)
    p.add_argument("--plot", default="cartpole_swingup.png")
    p.add_argument("--symbolic", action="store_true",
                   help="the SX function instead of the compiled library")
    p.add_argument("--out", default=str(Path(tempfile.gettempdir()) / "casadyn-cartpole"),
                   help="folder of the generated library (reused while up to date)")
    args = p.parse_args()
    N = 20 if args.quick else args.intervals
    if N < 1:
        p.error("--intervals must be at least 1")

    robot = casadyn.Robot(args.urdf)
    assert robot.nq == robot.nv == 2, "the cart-pole: a slider then a hinge"
    slider = robot.joints[0]
    if args.symbolic:
        fd = robot.function("forward_dynamics")  # a = fd(q, v, tau), SX
    else:
        fd = robot.generate(args.out, functions=["forward_dynamics"])["forward_dynamics"]

    # one RK4 step of x = (q, v) under the cart force u
    x, u, h = cs.MX.sym("x", 4), cs.MX.sym("u"), cs.MX.sym("h")

    def rhs(x):
        return cs.vertcat(x[2:], fd(x[:2], x[2:], cs.vertcat(u, 0)))

    k1 = rhs(x)
    k2 = rhs(x + h / 2 * k1)
    k3 = rhs(x + h / 2 * k2)
    k4 = rhs(x + h * k3)
    step = cs.Function("step", [x, u, h], [x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)])

    dt = args.duration / N
    opti = cs.Opti()
    X, U = opti.variable(4, N + 1), opti.variable(1, N)
    opti.minimize(cs.sumsqr(U) * dt)
    opti.subject_to(X[:, 1:] == step.map(N)(X[:, :N], U, dt))
    opti.subject_to(X[:, 0] == cs.DM([0, np.pi, 0, 0]))
    opti.subject_to(X[:, N] == cs.DM([0, 0, 0, 0]))
    opti.subject_to(opti.bounded(-slider["effort"], U, slider["effort"]))
    opti.subject_to(opti.bounded(slider["lower"], X[0, :], slider["upper"]))
    opti.set_initial(X[1, :], np.linspace(np.pi, 0, N + 1))
    opti.solver("ipopt", {"print_time": False, "record_time": True},
                {"print_level": 0, "sb": "yes"})

    start = time.perf_counter()
    sol = opti.solve()
    wall = time.perf_counter() - start
    stats = sol.stats()
    functions = sum(v for k, v in stats.items() if k.startswith("t_wall_nlp_"))
    route = "symbolic" if args.symbolic else "compiled"
    print(f"cartpole_swingup ({route}): {N} intervals, solve {wall:.3f} s "
          f"(IPOPT {stats['t_wall_total']:.3f} s, {functions:.3f} s of it in the NLP's functions), "
          f"{stats['iter_count']} iterations, {stats['return_status']}, "
          f"cost {sol.value(opti.f):.6f}")

    t = np.linspace(0, args.duration, N + 1)
    Xs = sol.value(X)
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
    axes[0].plot(t, Xs[0])
    axes[0].set_ylabel("cart x [m]")
    axes[1].plot(t, Xs[1])
    axes[1].set_ylabel("pole theta [rad]")
    axes[2].step(t[:N], np.ravel(sol.value(U)), where="post")
    axes[2].set_ylabel("force u [N]")
    axes[2].set_xlabel("t [s]")
    axes[0].set_title(f"Cart-pole swing-up ({N} intervals)")
    fig.tight_layout()
    fig.savefig(args.plot)
    print(f"plot: {args.plot}")


if __name__ == "__main__":
    main()
