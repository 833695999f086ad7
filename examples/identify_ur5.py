"""UR5 inertial parameters from simulated noisy torques: least squares, then a consistent NLP.

The arm follows an exciting trajectory (a finite Fourier series per joint, seed fixed); the
torques come from casadyn's `inverse_dynamics` at the URDF's parameters pi, plus Gaussian
noise. Then:

1. the base parameters pi_b = K pi by least squares on the stacked `base_regressor` (K from
   the manifest's `base_parameters`), first on the noise-free torques (asserted: pi_b to
   1e-8 relative), then on the noisy ones;
2. a physically consistent full pi by an NLP (casadi.Opti + IPOPT) over log-Cholesky variables
   theta (pi = `inertial_parameters_from_log_cholesky(theta)`): least squares on the torques
   (the full `regressor`) plus a small pull towards a prior (the URDF's pi with each body's
   10 parameters scaled by a random factor in [0.8, 1.2], itself consistent), which defines
   the part of pi the torques cannot see. The pseudo-inertias of the result are checked
   positive definite.

    python examples/identify_ur5.py               # 2000 samples over 10 s
    python examples/identify_ur5.py --quick       # 200 samples (CI)
    python examples/identify_ur5.py --samples 500 --noise 1.0

The functions come from the installed `casadyn` package where it has them, otherwise from the
CLI (`casadyn generate --no-compile`, its .casadi files); the CLI's manifest gives pi and K
(`--casadyn PATH`, default $CASADYN_BIN, then build/casadyn). Prints the errors, the solve
time and IPOPT's iterations; saves the plot (--plot, default identify_ur5.png). Every claim it
prints is asserted, so a run that finishes is a passing test.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import casadi as cs
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
URDF = REPO / "models/paper/ur5_mod.urdf"
FUNCTIONS = ["inverse_dynamics", "regressor", "base_regressor", "pseudo_inertia",
             "inertial_parameters_from_log_cholesky"]
HARMONICS = 5
BASE_FREQUENCY = 0.1  # Hz: the trajectory repeats every 10 s
PRIOR_WEIGHT = 1e-2  # the pull towards the prior in theta, against the mean squared residual
NOISE_FREE_TOLERANCE = 1e-8


def cli_path(given):
    for candidate in (given, os.environ.get("CASADYN_BIN"), REPO / "build/casadyn",
                      shutil.which("casadyn")):
        if candidate and Path(candidate).is_file():
            return str(candidate)
    sys.exit("error: no casadyn CLI found (give --casadyn PATH or set CASADYN_BIN)")


def load(urdf, cli, workdir):
    """The functions (package or CLI), the URDF's pi and K from `casadyn generate`'s manifest."""
    run = subprocess.run([cli, "generate", "--no-derivative-symbols", str(urdf), "--out", workdir,
                          "--no-compile", "--functions", ",".join(FUNCTIONS)],
                         stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        sys.exit(run.stderr.strip() or f"error: {cli} generate failed ({run.returncode})")
    manifest = json.loads((Path(workdir) / "manifest.json").read_text())
    try:
        import casadyn

        robot = casadyn.Robot(str(urdf))
        functions = {name: robot.function(name) for name in FUNCTIONS}
        source = "the casadyn package"
    except (ImportError, ValueError):  # a package without the identification functions
        functions = {name: cs.Function.load(str(Path(workdir) / f"{name}.casadi"))
                     for name in FUNCTIONS}
        source = "casadyn generate's .casadi files"
    pi = np.array(manifest["inertial_parameters"], dtype=float).reshape(-1)
    K = np.array(manifest["base_parameters"]["matrix"], dtype=float)
    return functions, pi, K, manifest, source


def fourier_trajectory(n, samples, duration, rng):
    """q, v, a (n x samples): q_j(t) = q0_j + sum_k (a_jk sin(k w t) + b_jk cos(k w t)) / (k w)."""
    t = np.linspace(0.0, duration, samples, endpoint=False)
    w = 2 * np.pi * BASE_FREQUENCY
    q0 = rng.uniform(-0.5, 0.5, n)
    A = rng.uniform(-0.6, 0.6, (n, HARMONICS))
    B = rng.uniform(-0.6, 0.6, (n, HARMONICS))
    q, v, a = np.tile(q0[:, None], samples), np.zeros((n, samples)), np.zeros((n, samples))
    for k in range(1, HARMONICS + 1):
        s, c = np.sin(k * w * t), np.cos(k * w * t)
        q += (A[:, k - 1:k] * s - B[:, k - 1:k] * c) / (k * w)
        v += A[:, k - 1:k] * c + B[:, k - 1:k] * s
        a += k * w * (-A[:, k - 1:k] * s + B[:, k - 1:k] * c)
    return t, q, v, a


def simulate(simulator, urdf, F, joints, q, v, a):
    """The true torques (n x samples): casadyn's inverse dynamics, or Pinocchio's RNEA."""
    if simulator == "casadyn":
        return np.array(F["inverse_dynamics"].map(q.shape[1])(q, v, a))
    import pinocchio

    model = pinocchio.buildModelFromUrdf(str(urdf))  # gravity -9.81 z, as casadyn's default
    data = model.createData()
    assert [model.names[j] for j in range(1, model.njoints)] == \
        joints, "Pinocchio orders the joints otherwise"
    return np.column_stack([pinocchio.rnea(model, data, q[:, k], v[:, k], a[:, k])
                            for k in range(q.shape[1])])


def stacked(f, q, v, a):
    """The regressor f at every sample, stacked: (n samples) x columns, sample-major rows."""
    n, N = q.shape
    Y = np.array(f.map(N)(q, v, a))  # n x (columns N)
    cols = Y.shape[1] // N
    return Y.reshape(n, N, cols).transpose(1, 0, 2).reshape(n * N, cols)


def log_cholesky(J):
    """theta of one body from its pseudo-inertia J = U U^T (U upper triangular, U_33 = e^alpha)."""
    P = np.eye(4)[::-1]
    U = P @ np.linalg.cholesky(P @ J @ P) @ P
    e = U[3, 3]
    return np.array([np.log(e), np.log(U[0, 0] / e), np.log(U[1, 1] / e), np.log(U[2, 2] / e),
                     U[0, 1] / e, U[1, 2] / e, U[0, 2] / e, U[0, 3] / e, U[1, 3] / e,
                     U[2, 3] / e])


def pseudo_inertias(f, pi):
    J = np.array(f(pi))
    return [J[:, 4 * b:4 * b + 4] for b in range(J.shape[1] // 4)]


def relative_error(x, reference):
    return float(np.linalg.norm(x - reference) / np.linalg.norm(reference))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--samples", type=int, default=2000)
    p.add_argument("--quick", action="store_true", help="200 samples")
    p.add_argument("--duration", type=float, default=10.0, help="s (one period: 10)")
    p.add_argument("--noise", type=float, default=0.5, help="torque noise std (N m)")
    p.add_argument("--seed", type=int, default=14)
    p.add_argument("--urdf", default=str(URDF))
    p.add_argument("--simulator", choices=["casadyn", "pinocchio"], default="casadyn",
                   help="who computes the true torques (pinocchio: an independent library)")
    p.add_argument("--casadyn", help="the casadyn CLI (default $CASADYN_BIN, build/casadyn)")
    p.add_argument("--plot", default="identify_ur5.png")
    args = p.parse_args()
    N = 200 if args.quick else args.samples
    if N < 10:
        p.error("--samples must be at least 10")
    if args.noise < 0 or args.duration <= 0:
        p.error("--noise must be >= 0 and --duration > 0")
    rng = np.random.default_rng(args.seed)

    with tempfile.TemporaryDirectory() as workdir:
        F, pi_true, K, manifest, source = load(args.urdf, cli_path(args.casadyn), workdir)
    n, nb = F["inverse_dynamics"].size1_in(0), pi_true.size // 10
    nbase = K.shape[0]
    pib_true = K @ pi_true
    print(f"{manifest['robot']}: nv {n}, {nb} bodies, {10 * nb} parameters, {nbase} base "
          f"parameters; functions from {source}")

    t, q, v, a = fourier_trajectory(n, N, args.duration, rng)
    tau_true = simulate(args.simulator, args.urdf, F, [j["name"] for j in manifest["joints"]],
                        q, v, a)  # n x N
    tau_meas = tau_true + args.noise * rng.standard_normal(tau_true.shape)
    Yb = stacked(F["base_regressor"], q, v, a)
    Y = stacked(F["regressor"], q, v, a)
    print(f"{N} samples over {args.duration:g} s, {HARMONICS} harmonics per joint, torques "
          f"from {args.simulator}; "
          f"cond(Y_b) = {np.linalg.cond(Yb):.3g}; noise {args.noise:g} N m")
    if np.linalg.matrix_rank(Yb) < nbase:
        sys.exit(f"error: {N} samples over {args.duration:g} s do not excite all {nbase} base "
                 "parameters (rank-deficient Y_b): take more samples")

    # 1. least squares on the base regressor
    pib_clean = np.linalg.lstsq(Yb, tau_true.T.reshape(-1), rcond=None)[0]
    err_clean = relative_error(pib_clean, pib_true)
    print(f"least squares, noise-free: |pi_b - K pi| / |K pi| = {err_clean:.3e}")
    assert err_clean < NOISE_FREE_TOLERANCE, f"noise-free base parameters off by {err_clean}"
    pib_ls = np.linalg.lstsq(Yb, tau_meas.T.reshape(-1), rcond=None)[0]
    err_ls = relative_error(pib_ls, pib_true)
    rms_ls = float(np.sqrt(np.mean((Yb @ pib_ls - tau_meas.T.reshape(-1))**2)))
    print(f"least squares, noisy: |pi_b - K pi| / |K pi| = {err_ls:.3e}, torque RMS residual "
          f"{rms_ls:.4f} N m")
    dof = n * N - nbase
    if args.noise > 0:  # the model explains everything but the noise (4 sigma of the RMS)
        expected = args.noise * np.sqrt(dof / (n * N))
        assert abs(rms_ls / expected - 1) < max(0.1, 4 / np.sqrt(2 * dof)), \
            f"residual {rms_ls} N m, expected {expected} N m from the noise alone"

    # 2. the consistent NLP over log-Cholesky variables
    scale = rng.uniform(0.8, 1.2, nb)
    pi_prior = pi_true * np.repeat(scale, 10)
    theta0 = np.concatenate([log_cholesky(J) for J in pseudo_inertias(F["pseudo_inertia"],
                                                                        pi_prior)])
    assert np.allclose(np.array(F["inertial_parameters_from_log_cholesky"](theta0)).ravel(),
                       pi_prior, rtol=1e-9, atol=1e-12), "log-Cholesky round trip"
    H, g = Y.T @ Y / N, Y.T @ tau_meas.T.reshape(-1) / N  # the mean squared residual, quadratic
    c0 = float(tau_meas.ravel() @ tau_meas.ravel()) / N
    opti = cs.Opti()
    theta = opti.variable(10 * nb)
    pi = F["inertial_parameters_from_log_cholesky"](theta)
    # the prior in theta: dimensionless (logarithms and ratios to e^alpha)
    opti.minimize(cs.bilin(H, pi, pi) - 2 * cs.dot(g, pi) + c0
                  + PRIOR_WEIGHT * cs.sumsqr(theta - theta0))
    opti.set_initial(theta, theta0)
    opti.solver("ipopt", {"record_time": True, "print_time": False},
                {"print_level": 0, "sb": "yes", "tol": 1e-10})
    start = time.perf_counter()
    sol = opti.solve()
    nlp_time = time.perf_counter() - start
    stats = sol.stats()
    status = stats["return_status"]
    print(f"IPOPT: {status}, {stats['iter_count']} iterations, solve {nlp_time:.2f} s "
          f"(IPOPT {stats['t_wall_total']:.2f} s)")
    assert status == "Solve_Succeeded", status
    pi_nlp = np.array(sol.value(pi)).ravel()
    eig = min(np.linalg.eigvalsh(J).min() for J in pseudo_inertias(F["pseudo_inertia"], pi_nlp))
    err_nlp_b = relative_error(K @ pi_nlp, pib_true)
    err_nlp = relative_error(pi_nlp, pi_true)
    err_prior = relative_error(pi_prior, pi_true)
    rms_nlp = float(np.sqrt(np.mean((Y @ pi_nlp - tau_meas.T.reshape(-1))**2)))
    print(f"NLP: |K pi - K pi_true| / |K pi_true| = {err_nlp_b:.3e}, |pi - pi_true| / "
          f"|pi_true| = {err_nlp:.3e} (prior {err_prior:.3e}), torque RMS residual "
          f"{rms_nlp:.4f} N m; smallest pseudo-inertia eigenvalue {eig:.3e}")
    assert eig > 0, "the NLP's parameters are not physically consistent"
    # as well as least squares, or down to the noise (few samples: least squares fits the noise)
    assert rms_nlp < max(1.1 * rms_ls, args.noise) + 1e-2, "the NLP does not fit the torques"

    fig = plt.figure(figsize=(11, 10))
    grid = fig.add_gridspec(4, 2)
    tau_nlp = (Y @ pi_nlp).reshape(N, n).T
    for j in range(n):
        ax = fig.add_subplot(grid[j // 2, j % 2])
        ax.plot(t, tau_meas[j], ".", ms=2, color="0.6", label="measured")
        ax.plot(t, tau_true[j], lw=1, label="true")
        ax.plot(t, tau_nlp[j], "--", lw=1, label="NLP fit")
        ax.set_ylabel(f"tau {j + 1} (N m)")
        if j == 0:
            ax.legend(fontsize=7, loc="upper right")
    ax = fig.add_subplot(grid[3, :])
    idx = np.arange(nbase)
    denominator = np.maximum(np.abs(pib_true), 1e-3 * np.abs(pib_true).max())
    ax.bar(idx - 0.2, np.abs(pib_ls - pib_true) / denominator, 0.4, label="least squares")
    ax.bar(idx + 0.2, np.abs(K @ pi_nlp - pib_true) / denominator, 0.4, label="NLP (consistent)")
    ax.set_yscale("log")
    ax.set_xlabel("base parameter")
    ax.set_ylabel("relative error")
    ax.legend(fontsize=7)
    fig.suptitle(f"UR5 identification: {N} samples, noise {args.noise:g} N m")
    fig.tight_layout()
    fig.savefig(args.plot, dpi=100)
    print(f"plot: {args.plot}")


if __name__ == "__main__":
    main()
