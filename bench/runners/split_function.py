#!/usr/bin/env python3
"""Splitting one SX function into K consecutive parts, each its own C function body, and
measuring the parts against the whole under a C compiler (issue 11: GCC's -O2 passes are
superlinear in the size of one function body).

  casadyn generate URDF --out DIR --floating --derivatives --no-compile --functions ...
  bench/runners/split_function.py DIR/inverse_dynamics_derivatives.casadi --parts 1,2,4,8 \\
      --configs cc:-O1,cc:-O2 [--callgrind] [--json FILE]

The split: the function's algorithm (instruction_id/input/output/constant) cut into K runs of
about n/K instructions; the work-vector locations live across a cut become an output of part k
and an input of part k+1 (one vector); each part's output instructions become one vector per
original output (the nonzeros it writes, in nonzero order); an MX wrapper calls the parts in
order and puts the pieces back into the original outputs (--parts 1: the function itself). The
split function is checked against the original at random points before anything is compiled.
CPU-heavy: run it alone, outside the tests. Results: docs/benchmarks/compilers.md."""
import argparse
import json
import pathlib
import re
import subprocess
import sys
import tempfile

import casadi as ca
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from bench_compilers import HARNESS, instructions_per_call, timed  # noqa: E402


def algorithm(f: ca.Function):
    return [(f.instruction_id(k), f.instruction_input(k), f.instruction_output(k),
             f.instruction_constant(k) if f.instruction_id(k) == ca.OP_CONST else None)
            for k in range(f.n_instructions())]


def split(f: ca.Function, parts: int, window: float = 0.25) -> ca.Function:
    """f as an MX function calling `parts` SX functions, each about n/parts instructions."""
    if parts <= 1:
        return f
    alg = algorithm(f)
    n = len(alg)

    def reads(op, inputs):
        return [] if op in (ca.OP_INPUT, ca.OP_CONST, ca.OP_PARAMETER) else inputs

    def writes(op, outputs):
        return [] if op == ca.OP_OUTPUT else outputs

    # the number of locations live before each instruction: each cut where it is smallest
    # within `window` of n/parts instructions of its even place
    live_count = [0] * (n + 1)
    live = set()
    for p in range(n - 1, -1, -1):
        op, i, o, _ = alg[p]
        live.difference_update(writes(op, o))
        live.update(reads(op, i))
        live_count[p] = len(live)
    step = n / parts
    bounds = [0]
    for k in range(1, parts):
        lo, hi = round(step * (k - window)), round(step * (k + window))
        bounds.append(min(range(max(lo, bounds[-1] + 1), hi + 1), key=lambda q: live_count[q]))
    bounds.append(n)

    # live_in[k]: the locations part k reads before writing them (set by an earlier part)
    live_in = [[] for _ in range(parts + 1)]
    for k in range(parts - 1, -1, -1):
        live = set(live_in[k + 1])
        for op, i, o, _ in reversed(alg[bounds[k]:bounds[k + 1]]):
            live.difference_update(writes(op, o))
            live.update(reads(op, i))
        live_in[k] = sorted(live)
    assert not live_in[0]

    x = [ca.SX.sym(f.name_in(i), f.sparsity_in(i)) for i in range(f.n_in())]
    x_nz = [[x[i].nz[j] for j in range(f.nnz_in(i))] for i in range(f.n_in())]
    functions, written = [], []
    for k in range(parts):
        carry_in = ca.SX.sym("carry", len(live_in[k]))
        w = {loc: carry_in[j] for j, loc in enumerate(live_in[k])}
        out = [[] for _ in range(f.n_out())]
        for op, i, o, c in alg[bounds[k]:bounds[k + 1]]:
            if op == ca.OP_INPUT:
                w[o[0]] = x_nz[i[0]][i[1]]
            elif op == ca.OP_OUTPUT:
                out[o[0]].append((o[1], w[i[0]]))
            elif op == ca.OP_CONST:
                w[o[0]] = ca.SX(c)
            elif len(i) == 2:
                w[o[0]] = ca.SX.binary(op, w[i[0]], w[i[1]])
            elif len(i) == 1:
                w[o[0]] = ca.SX.unary(op, w[i[0]])
            else:
                raise ValueError(f"instruction {op} with inputs {i}")
        for piece in out:
            piece.sort(key=lambda e: e[0])
        written.append([[nz for nz, _ in piece] for piece in out])
        carried = [w[loc] for loc in live_in[k + 1]]
        carry_out = ca.vertcat(*carried) if carried else ca.SX(0, 1)
        outputs = [ca.vertcat(*[v for _, v in piece]) if piece else ca.SX(0, 1) for piece in out]
        functions.append(ca.Function(
            f"{f.name()}_part{k}", x + ([carry_in] if k else []), outputs + [carry_out],
            [f.name_in(i) for i in range(f.n_in())] + (["carry_in"] if k else []),
            [f.name_out(j) for j in range(f.n_out())] + ["carry_out"]))
    X = [ca.MX.sym(f.name_in(i), f.sparsity_in(i)) for i in range(f.n_in())]
    pieces = [[] for _ in range(f.n_out())]
    carry = None
    for k, g in enumerate(functions):
        res = g(*(X + ([carry] if k else [])))
        res = res if isinstance(res, (list, tuple)) else [res]
        carry = res[-1]
        for j in range(f.n_out()):
            pieces[j].append(res[j])
    outputs = []
    for j in range(f.n_out()):
        order = [nz for k in range(parts) for nz in written[k][j]]
        assert sorted(order) == list(range(f.nnz_out(j))), "an output nonzero not written once"
        v = ca.vertcat(*pieces[j])
        inverse = np.argsort(order)
        if list(inverse) != list(range(len(order))):
            v = v[[int(q) for q in inverse]]
        outputs.append(ca.sparsity_cast(v, f.sparsity_out(j)))
    return ca.Function(f.name(), X, outputs, f.name_in(), f.name_out())


def direct_outputs(c: str) -> str:
    """The wrapper's C with each part writing its pieces of the outputs straight into res
    (CasADi's MX code has each part write into the work vector, then copies: ~5 instructions
    per output entry, 27 000 a call on Talos mass_matrix_derivatives). Only for pieces the
    wrapper copies whole (the parts write each output's nonzeros in order)."""
    copies = {}

    def drop(m):
        copies[m.group(2)] = (m.group(4), m.group(5) or "")
        return ""
    c = re.sub(r"\n  (if \(res\[\d+\]\) )?casadi_copy\((w(\d+)), \d+, res\[(\d+)\](\+\d+)?\);",
               lambda m: drop(m) if m.group(2) else m.group(0), c)
    for w, (j, off) in copies.items():
        c, n = re.subn(rf"res1\[(\d+)\]={w};", rf"res1[\1]=res[{j}] ? res[{j}]{off} : 0;", c)
        assert n == 1, (w, n)
    return c


def check(a: ca.Function, b: ca.Function, points: int = 3, seed: int = 1):
    rng = np.random.default_rng(seed)
    for _ in range(points):
        args = [ca.DM(a.sparsity_in(i), rng.uniform(-1, 1, a.nnz_in(i))) for i in range(a.n_in())]
        ra, rb = a(*args), b(*args)
        ra = ra if isinstance(ra, (list, tuple)) else [ra]
        rb = rb if isinstance(rb, (list, tuple)) else [rb]
        for o, (u, v) in enumerate(zip(ra, rb)):
            u, v = np.array(u.nonzeros()), np.array(v.nonzeros())
            err = np.max(np.abs(u - v)) if u.size else 0.0
            if not err <= 1e-9 * (1 + np.max(np.abs(u))):
                sys.exit(f"split {a.name()} differs in output {o} by {err}")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("casadi", type=pathlib.Path, help="a .casadi file (one SX function)")
    p.add_argument("--parts", default="1,2,4,8")
    p.add_argument("--configs", default="cc:-O1,cc:-O2", help="comma-separated COMPILER:FLAGS")
    p.add_argument("--callgrind", action="store_true")
    p.add_argument("--direct", action="store_true",
                   help="the parts write the outputs in place (no wrapper copies; C edited)")
    p.add_argument("--keep", type=pathlib.Path, help="keep the generated C here")
    p.add_argument("--json", type=pathlib.Path)
    p.add_argument("--timeout", type=int, default=600, help="wall seconds per compile")
    args = p.parse_args()
    f = ca.Function.load(str(args.casadi))
    symbol = f.name()
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(args.keep or tmp)
        tmp.mkdir(parents=True, exist_ok=True)
        (tmp / "harness.c").write_text(HARNESS)
        for parts in [int(k) for k in args.parts.split(",")]:
            g = split(f, parts)
            check(f, g)
            sizes = [h.n_instructions() for h in g.find_functions()] or [f.n_instructions()]
            print(f"parts {parts}: instructions {sizes} (sum {sum(sizes)})", flush=True)
            unit = f"{symbol}_{parts}"
            cg = ca.CodeGenerator(unit, {"with_header": False})
            cg.add(g)
            cg.generate(str(tmp) + "/")
            if args.direct and parts > 1:
                c = tmp / f"{unit}.c"
                c.write_text(direct_outputs(c.read_text()))
            bodies = (tmp / f"{unit}.c").read_text().count(", casadi_real* w, int mem) {")
            for config in args.configs.split(","):
                compiler, flags = config.split(":", 1)
                obj = tmp / f"{unit}.o"
                r = timed([compiler, "-c", "-fPIC", *flags.split(), "-o", str(obj),
                           str(tmp / f"{unit}.c")], args.timeout)
                if r is None:
                    print(f"| `{symbol}` | {parts} | {compiler} {flags} | > {args.timeout} s wall "
                          f"(stopped) | | | |", flush=True)
                    results.append({"function": symbol, "parts": parts, "compiler": compiler,
                                    "flags": flags, "stopped_after_wall_s": args.timeout})
                    continue
                so = tmp / f"{unit}.so"
                subprocess.run(["cc", "-shared", "-o", str(so), str(obj), "-lm"], check=True)
                check(f, ca.external(symbol, str(so)))  # the compiled split against f
                syms = subprocess.run(["nm", str(obj)], capture_output=True, text=True).stdout
                part_syms = sum(1 for line in syms.splitlines() if re.search(r" t \S+_f\d+", line))
                ir = None
                if args.callgrind:
                    exe = tmp / "harness"
                    subprocess.run(["cc", "-O2", f"-DFN={symbol}", "-o", str(exe),
                                    str(tmp / "harness.c"), str(obj), "-lm"], check=True)
                    ir = instructions_per_call(exe, symbol)
                row = {"function": symbol, "parts": parts, "direct": args.direct,
                       "compiler": compiler, "flags": flags,
                       "n_instructions": f.n_instructions(), "c_bodies": bodies,
                       "part_symbols": part_syms, **r, "instructions_per_call": ir}
                results.append(row)
                print(f"| `{symbol}` | {parts} | {compiler} {flags} | {r['cpu_s']:.1f} | "
                      f"{r['rss_mb']:.0f} | {ir if ir else '-'} | bodies {bodies}, "
                      f"part symbols {part_syms} |", flush=True)
    if args.json:
        args.json.write_text(json.dumps(results, indent=1) + "\n")


if __name__ == "__main__":
    main()
