#!/usr/bin/env python3
"""Expression size of casadyn beside urdf2casadi (the paper's library) on the paper's robots.

For each robot and each function (G, C, ID, M, FD by CRBA, FD by ABA) and its derivatives,
prints the SX `n_nodes` of urdf2casadi and of casadyn and their ratio, once without common
subexpression elimination and once with CasADi's `cse` applied to the outputs of both sides,
checks numerically that both sides compute the same values at random points, and writes the
table to docs/expression_size.md. With the other CasADi peers beside them (--no-peers leaves
them out): Pinocchio's algorithms on casadi::SX (pinocchio-casadi, through
bench/workers/bench_pinocchio_casadi.py and build/casadyn-bench-pinocchio-casadi) and adam (through
bench/workers/bench_adam.py in .venv-adam), their n_nodes as they build them (CSE on), each checked
against Pinocchio's numeric values by its script (bench/runners/peer_sizes.py).

Like with like:
  - same outputs: G = tau(q, 0, 0) with gravity [0, 0, -9.81]; C = C(q, v) v with gravity off;
    ID = tau(q, v, a) with gravity [0, 0, -9.81]; M; FD = a(q, v, tau) with that gravity;
  - derivatives: one dense Jacobian per input on both sides (casadyn's `<name>_derivatives`
    outputs d<out>_d<in>; on urdf2casadi's side `ca.jacobian` of its output expression with
    respect to each input, as one Function with one output per input);
  - CSE on neither side (casadyn generated with --no-cse), or `ca.cse` on both.

Run from the repository root (needs build/casadyn, i.e. `cmake --build build --target
casadyn_cli`):

    .venv/bin/python bench/runners/compare_urdf2casadi.py [--casadyn build/casadyn] [--out docs/expression_size.md]
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile

import casadi as ca
import numpy as np

try:
    from importlib.metadata import version as _pkg_version
except ImportError:  # pragma: no cover
    _pkg_version = None

from urdf2casadi import urdfparser
from urdf_parser_py.urdf import Pose

ROBOTS = [  # (label, URDF, root, tip)
    ("pan-tilt", "models/paper/pantilt.urdf", "base_link", "tilt_link"),
    ("UR5", "models/paper/ur5_mod.urdf", "base_link", "tool0"),
    ("snake", "models/paper/snake_robot.urdf", "base_link", "link16"),
]
GRAVITY = [0.0, 0.0, -9.81]
# (label, casadyn name)
FUNCTIONS = [
    ("G", "gravity"),
    ("C", "coriolis"),
    ("ID", "inverse_dynamics"),
    ("M", "mass_matrix"),
    ("FD (CRBA)", "forward_dynamics_crba"),
    ("FD (ABA)", "forward_dynamics"),
]
TARGET = 0.5
U2C_NOTES = [
    "- `URDFparser(func_opts={})` keeps the default `{'jit': True, 'jit_options': {'flags': "
    "'-Ofast'}}` (an empty dict is falsy); `func_opts={'jit': False}` is passed instead.",
    "- An `<inertial>` without `<origin>` (the pan-tilt's links) raises `AttributeError: "
    "'NoneType' object has no attribute 'xyz'`; the script sets the URDF default (identity) "
    "before building.",
    "- External forces are broken outside RNEA: `get_coriolis_rnea(..., f_ext=...)` and "
    "`get_forward_dynamics_crba(..., f_ext=...)` raise `NameError: name 'i_X_0' is not "
    "defined`; `get_forward_dynamics_aba(..., f_ext=...)` raises `TypeError: "
    "_apply_external_forces() missing 1 required positional argument: 'i_X_p'`. Not used "
    "here (no `_fext` functions in the table).",
    "- The inertial `rpy` is ignored (the paper robots' inertials have rpy 0, so the values "
    "agree); only serial chains root → tip; `get_forward_dynamics_crba` inverts M "
    "symbolically (`cs.solve(M, I)`), which is what makes its FD (CRBA) large.",
]
TOL = 1e-8


def urdf2casadi_functions(urdf, root, tip):
    """urdf2casadi's functions, by casadyn name, without JIT (1.0.0 takes func_opts; an empty
    dict would be ignored by its constructor, so jit is switched off explicitly)."""
    p = urdfparser.URDFparser(func_opts={"jit": False})
    p.from_file(urdf)
    # urdf2casadi 1.0.0 crashes on an <inertial> without <origin> (the pan-tilt's): it reads
    # link.inertial.origin.xyz, which urdf_parser_py leaves None. URDF's default is identity.
    for link in p.robot_desc.links:
        if link.inertial is not None and link.inertial.origin is None:
            link.inertial.origin = Pose(xyz=[0.0, 0.0, 0.0], rpy=[0.0, 0.0, 0.0])
    return {
        "gravity": p.get_gravity_rnea(root, tip, GRAVITY),
        "coriolis": p.get_coriolis_rnea(root, tip),
        "inverse_dynamics": p.get_inverse_dynamics_rnea(root, tip, gravity=GRAVITY),
        "mass_matrix": p.get_inertia_matrix_crba(root, tip),
        "forward_dynamics_crba": p.get_forward_dynamics_crba(root, tip, gravity=GRAVITY),
        "forward_dynamics": p.get_forward_dynamics_aba(root, tip, gravity=GRAVITY),
    }


def jacobian_function(f):
    """One dense Jacobian per input of a one-output function, as one Function (rows: the
    output's entries in column-major order, columns: the input's entries)."""
    xs = f.sx_in()
    y = f.call(xs)[0]
    jacs = [ca.densify(ca.jacobian(ca.vec(y), x)) for x in xs]
    return ca.Function(f.name() + "_derivatives", xs, jacs)


def with_cse(f):
    xs = f.sx_in()
    return ca.Function(f.name() + "_cse", xs, ca.cse(f.call(xs)))


def casadyn_help(exe):
    r = subprocess.run([exe, "generate", "--help"], capture_output=True, text=True)
    return r.stdout + r.stderr


def casadyn_functions(exe, urdf, no_cse):
    """casadyn's functions and derivatives, by name, from `casadyn generate --no-compile`."""
    names = [n for _, n in FUNCTIONS]
    with tempfile.TemporaryDirectory(prefix="casadyn_cmp_") as out:
        cmd = [exe, "generate", urdf, "--out", out, "--no-compile", "--derivatives",
               "--functions", ",".join(names)]
        if no_cse:
            cmd.append("--no-cse")
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit("failed: %s\n%s" % (" ".join(cmd), r.stderr))
        with open(os.path.join(out, "manifest.json")) as fh:
            manifest = json.load(fh)
        fs = {}
        for n in names:
            for s in (n, n + "_derivatives"):
                fs[s] = ca.Function.load(os.path.join(out, s + ".casadi"))
        manifest_nodes = {e["name"]: e["n_nodes"] for e in manifest.get("functions", [])}
        version = manifest.get("casadyn_version", "?")
    for s, f in fs.items():  # the manifest must agree with the serialised function
        if s in manifest_nodes and manifest_nodes[s] != f.n_nodes():
            print("warning: manifest n_nodes of %s is %d, the .casadi has %d"
                  % (s, manifest_nodes[s], f.n_nodes()), file=sys.stderr)
    return fs, version


def max_rel_diff(fa, fb, args):
    """max over outputs of ||a - b||_inf / (1 + ||b||_inf)."""
    ra, rb = fa.call(args), fb.call(args)
    worst = 0.0
    for a, b in zip(ra, rb):
        a, b = np.array(ca.DM(a)), np.array(ca.DM(b))
        if a.shape != b.shape:
            return float("inf")
        worst = max(worst, np.max(np.abs(a - b)) / (1.0 + np.max(np.abs(b))))
    return worst


def fmt_ratio(r):
    s = "%.3f" % r
    return "**%s**" % s if r > TARGET else s


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--casadyn", default="build/casadyn")
    ap.add_argument("--out", default="docs/expression_size.md")
    ap.add_argument("--samples", type=int, default=5)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--no-peers", action="store_true",
                    help="without the pinocchio-casadi and adam columns")
    args = ap.parse_args()

    have_no_cse = "--no-cse" in casadyn_help(args.casadyn)
    rng = np.random.default_rng(args.seed)
    rows = []  # (robot, label, u_plain, c_plain, u_cse, c_cse)
    checks = []  # (robot, function, max_rel_diff)
    casadyn_version = "?"
    for robot, urdf, root, tip in ROBOTS:
        u = urdf2casadi_functions(urdf, root, tip)
        c_cse, casadyn_version = casadyn_functions(args.casadyn, urdf, no_cse=False)
        c_plain = casadyn_functions(args.casadyn, urdf, no_cse=True)[0] if have_no_cse else None
        for label, name in FUNCTIONS:
            fu = u[name]
            for deriv in (False, True):
                s = name + ("_derivatives" if deriv else "")
                lab = label + (" derivatives" if deriv else "")
                gu = jacobian_function(fu) if deriv else fu
                gc = c_cse[s]
                if gu.n_in() != gc.n_in() or gu.n_out() != gc.n_out():
                    sys.exit("%s %s: urdf2casadi has %d->%d, casadyn %d->%d" % (
                        robot, s, gu.n_in(), gu.n_out(), gc.n_in(), gc.n_out()))
                # numerical agreement at random points
                worst = 0.0
                for _ in range(args.samples):
                    xs = [ca.DM(rng.uniform(-1.0, 1.0, gu.size1_in(i)))
                          for i in range(gu.n_in())]
                    worst = max(worst, max_rel_diff(gu, gc, xs))
                checks.append((robot, lab, worst))
                u_plain = gu.n_nodes()
                u_cse = with_cse(gu).n_nodes()
                c_cse_n = with_cse(c_plain[s] if c_plain else gc).n_nodes()
                c_plain_n = c_plain[s].n_nodes() if c_plain else None
                rows.append((robot, lab, u_plain, c_plain_n, u_cse, c_cse_n))
                print("%-8s %-24s u2c %7d  casadyn %7s  |  cse: u2c %7d casadyn %7d  (diff %.1e)"
                      % (robot, lab, u_plain, c_plain_n, u_cse, c_cse_n, worst), flush=True)

    # ---- markdown
    def v(name):
        try:
            return _pkg_version(name)
        except Exception:
            return "?"

    lines = []
    lines.append("# Expression size: casadyn beside urdf2casadi")
    lines.append("")
    lines.append("Generated by `bench/runners/compare_urdf2casadi.py`; do not edit by hand. Rerun from "
                 "the repository root:")
    lines.append("")
    lines.append("<!-- docs-test: skip (heavy: rebuilds the CLI in build/ and rewrites this page) -->")
    lines.append("```sh")
    lines.append("cmake --build build -j2 --target casadyn_cli")
    lines.append(".venv/bin/python bench/runners/compare_urdf2casadi.py   # prints the table, writes this file")
    lines.append("```")
    lines.append("")
    lines.append("Versions: casadyn %s, urdf2casadi %s, casadi %s, numpy %s, Python %s." % (
        casadyn_version, v("urdf2casadi"), ca.__version__, np.__version__,
        platform.python_version()))
    lines.append("")
    lines.append("Robots: the urdf2casadi paper's pan-tilt (`models/paper/pantilt.urdf`, "
                 "base_link → tilt_link), UR5 (`ur5_mod.urdf`, base_link → tool0) and 16-DOF "
                 "snake (`snake_robot.urdf`, base_link → link16). Numbers are CasADi "
                 "`Function.n_nodes()` of the SX functions; ratio = casadyn / urdf2casadi, "
                 "target ≤ %.1f (misses in **bold**)." % TARGET)
    lines.append("")
    lines.append("Like with like: G = gravity torque with g = [0, 0, −9.81]; C = Coriolis vector "
                 "C(q, v)·v with gravity off; ID = τ(q, v, a) with that gravity; M = mass "
                 "matrix; FD = a(q, v, τ) with that gravity (urdf2casadi "
                 "`get_forward_dynamics_crba` / `_aba`, casadyn `forward_dynamics_crba` / "
                 "`forward_dynamics`). Derivatives: one dense Jacobian per input on both sides "
                 "(casadyn's `<name>_derivatives`; on urdf2casadi's expressions "
                 "`ca.densify(ca.jacobian(vec(out), in))` for each input, one Function). "
                 "urdf2casadi is built with `func_opts={'jit': False}`.")
    lines.append("")
    if have_no_cse:
        lines.append("\"no CSE\": urdf2casadi's functions as built, casadyn's from `casadyn "
                     "generate --no-cse`. \"CSE\": `ca.cse` applied to the output expressions "
                     "of both (`ca.Function(name, f.sx_in(), ca.cse(f.call(f.sx_in())))`).")
    else:
        lines.append("**`casadyn generate` had no `--no-cse` option when this was generated**: "
                     "the \"no CSE\" column of casadyn is left out; \"CSE\" is `ca.cse` applied "
                     "to urdf2casadi's output expressions and to casadyn's (already CSE'd) "
                     "functions.")
    lines.append("")
    lines.append("| robot | function | urdf2casadi | casadyn | ratio | urdf2casadi (CSE) | "
                 "casadyn (CSE) | ratio (CSE) |")
    lines.append("|---|---|---:|---:|---:|---:|---:|---:|")
    misses = []
    for robot, lab, up, cp, uc, cc in rows:
        rp = cp / up if cp is not None else None
        rc = cc / uc
        if (rp is not None and rp > TARGET) or rc > TARGET:
            misses.append((robot, lab, rp, rc))
        lines.append("| %s | %s | %d | %s | %s | %d | %d | %s |" % (
            robot, lab, up, cp if cp is not None else "–",
            fmt_ratio(rp) if rp is not None else "–", uc, cc, fmt_ratio(rc)))
    lines.append("")
    lines.append("Target ≤ %.1f× met in %d of %d rows (both columns)." % (
        TARGET, len(rows) - len(misses), len(rows)))
    lines.append("")
    if not args.no_peers:
        lines.extend(peers_section(rows))
    lines.append("## Numerical agreement")
    lines.append("")
    lines.append("Each pair of functions (and derivatives) evaluated at %d random points "
                 "(uniform in [−1, 1], seed %d): max over points and outputs of "
                 "‖casadyn − urdf2casadi‖∞ / (1 + ‖urdf2casadi‖∞); tolerance %.0e."
                 % (args.samples, args.seed, TOL))
    lines.append("")
    lines.append("| robot | function | max rel. difference | |")
    lines.append("|---|---|---:|---|")
    bad = 0
    for robot, lab, worst in checks:
        ok = worst <= TOL
        bad += not ok
        lines.append("| %s | %s | %.1e | %s |" % (robot, lab, worst, "ok" if ok else "**MISMATCH**"))
    lines.append("")
    lines.append("## urdf2casadi 1.0.0: what this comparison had to work around")
    lines.append("")
    lines.extend(U2C_NOTES)
    lines.append("")
    text = "\n".join(lines)
    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    with open(args.out, "w") as fh:
        fh.write(text)
    print()
    print(text)
    if bad:
        print("\n%d function(s) disagree beyond %.0e" % (bad, TOL), file=sys.stderr)
        return 1
    return 0


# (label, derivative) -> the peers' function names (bench/runners/peer_sizes.py)
PINOCCHIO_CASADI = {("ID", False): "inverse_dynamics", ("FD (ABA)", False): "forward_dynamics",
                    ("M", False): "mass_matrix", ("ID", True): "inverse_dynamics_derivatives",
                    ("FD (ABA)", True): "forward_dynamics_derivatives"}
ADAM = {("M", False): "mass_matrix", ("C", False): "coriolis", ("G", False): "gravity"}


def peers_section(rows):
    """The table beside pinocchio-casadi and adam (n_nodes as each builds its functions)."""
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    from peer_sizes import adam_sizes, pinocchio_casadi_sizes
    sizes, errors = {}, []
    for robot, urdf, _, _ in ROBOTS:
        for peer, get in (("pinocchio-casadi", pinocchio_casadi_sizes), ("adam", adam_sizes)):
            try:
                got, skipped = get(urdf, False)
            except Exception as e:  # the peer's script failed on this robot
                got, skipped = {}, "%s" % e
            sizes[robot, peer] = {k: v["n_nodes"] for k, v in got.items()}
            if skipped:
                errors.append("%s on %s: %s" % (peer, robot, skipped))
    out = ["## Beside the other CasADi peers", "",
           "n_nodes of the peers' functions as they build them (CSE on; both check their values "
           "against Pinocchio's numeric ones: `bench/runners/peer_sizes.py`) beside casadyn's and "
           "urdf2casadi's with CSE from the table above; ratio = casadyn / peer. "
           "pinocchio-casadi: Pinocchio 4.1's `rnea`, `aba`, `crba`, `computeRNEADerivatives`, "
           "`computeABADerivatives` on `casadi::SX` (its derivatives are its analytical ones, "
           "like casadyn's); adam: M, C v, g (on a fixed base adam has no ID or FD). The peers "
           "parse the whole URDF (the paper's robots are the chains root → tip).", "",
           "| robot | function | casadyn (CSE) | urdf2casadi (CSE) | pinocchio-casadi | ratio | "
           "adam | ratio |", "|---|---|---:|---:|---:|---:|---:|---:|"]
    for robot, lab, _, _, uc, cc in rows:
        deriv = lab.endswith(" derivatives")
        key = (lab[:-len(" derivatives")] if deriv else lab, deriv)
        cells = []
        for peer, names in (("pinocchio-casadi", PINOCCHIO_CASADI), ("adam", ADAM)):
            n = sizes[robot, peer].get(names.get(key))
            cells += ["–", "–"] if n is None else ["%d" % n, "%.3f" % (cc / n)]
        if all(c == "–" for c in cells):
            continue
        out.append("| %s | %s | %d | %d | %s |" % (robot, lab, cc, uc, " | ".join(cells)))
    out.append("")
    if errors:
        out.append("Where a peer failed or differed from Pinocchio: " + "; ".join(errors) + ".")
        out.append("")
    return out


if __name__ == "__main__":
    sys.exit(main())
