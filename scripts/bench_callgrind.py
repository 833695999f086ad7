#!/usr/bin/env python3
"""Instructions per call (valgrind --tool=callgrind), stable where wall time is noisy: casadyn
compiled (casadyn-bench) beside Pinocchio (casadyn-bench-pinocchio) on one robot, and with
--adam adam's functions (scripts/bench_adam.py in .venv-adam, compiled by casadyn-bench
--time-casadi with casadyn's flags); --peers pinocchio-casadi adds Pinocchio's algorithms on
casadi::SX (scripts/bench_pinocchio_casadi.py), compiled likewise; --peers pinocchio-cppadcg,
pinocchio-cppadcg-ofast Pinocchio's CppADCodeGen code (build/casadyn-bench-pinocchio-cppadcg),
compiled with casadyn's flags for the same function (casadyn-bench's manifest) or with -Ofast,
generated once outside valgrind and loaded with --reuse under it.

Each program runs twice under callgrind with the same samples and 1 and 1 + K timed passes;
the difference of the two totals over K * samples calls is the per-call count (set-up, URDF
parsing and sampling cancel out).

    .venv/bin/python scripts/bench_callgrind.py URDF [--floating] [--functions LIST]
        [--generated LIST] [--samples 20] [--extra 5] [--markdown] [--adam] [--peers LIST]
        [--numeric] [--per-instruction]

--per-instruction adds, per casadyn function, its machine instructions per CasADi instruction
(the per-call count over the manifest's n_instructions: how far the compiled code is from
one machine instruction per operation of the straight-line code).
"""
import argparse
import json
import os
import re
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.path.join(ROOT, "build")
DEFAULT = ("inverse_dynamics,forward_dynamics,mass_matrix,gravity,coriolis,"
           "inverse_dynamics_derivatives,forward_dynamics_derivatives")


def total_ir(cmd):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "cg.out")
        r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out] + cmd,
                           capture_output=True, text=True)
        m = re.search(r"Collected : (\d+)", r.stderr)
        if r.returncode != 0 or not m:
            raise RuntimeError("callgrind failed: %s\n%s" % (" ".join(cmd), r.stderr[-2000:]))
        return int(m.group(1))


def per_call(cmd, samples, extra):
    base = ["--samples", str(samples), "--max-seconds", "1e9"]
    a = total_ir(cmd + base + ["--repeats", "1"])
    b = total_ir(cmd + base + ["--repeats", str(1 + extra)])
    return (b - a) / (samples * extra)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("urdf")
    ap.add_argument("--floating", action="store_true")
    ap.add_argument("--functions", default=DEFAULT)
    ap.add_argument("--generated", default="",
                    help="casadyn-bench --functions: the generated set (its cache), default its own")
    ap.add_argument("--samples", type=int, default=20)
    ap.add_argument("--extra", type=int, default=5)
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--adam", action="store_true", help="adam's compiled functions too")
    ap.add_argument("--numeric", action="store_true",
                    help="casadyn's numeric path (casadyn-numeric) instead of its compiled code")
    ap.add_argument("--per-instruction", action="store_true",
                    help="casadyn's instructions per call over its manifest's n_instructions")
    ap.add_argument("--peers", default="",
                    help="also these, comma-separated: " + ",".join(PEERS))
    args = ap.parse_args()
    fl = ["--floating"] if args.floating else []
    args.urdf = os.path.abspath(args.urdf)  # the path is part of casadyn-bench's cache key
    gen = ["--functions", args.generated] if args.generated else []
    # Generate (or find in the cache) once, outside valgrind; --numeric alone needs no
    # generated code (casadyn-bench --libraries casadyn-numeric generates nothing).
    n_instructions = {}
    if not args.numeric or args.per_instruction:
        subprocess.run([os.path.join(BUILD, "casadyn-bench"), args.urdf, "--quiet", "--samples",
                        "1", "--repeats", "1", "--libraries", "casadyn-compiled"] + gen + fl,
                       check=True, capture_output=True)
        tag = os.path.splitext(os.path.basename(args.urdf))[0] + ("-floating" if fl else "")
        with open(os.path.join(BUILD, "bench-cache", tag, "manifest.json")) as fh:
            n_instructions = {f["name"]: f["n_instructions"] for f in json.load(fh)["functions"]}
    peers = (["adam"] if args.adam else []) + [x for x in args.peers.split(",") if x]
    rows = []
    for f in args.functions.split(","):
        ours = "casadyn-numeric" if args.numeric else "casadyn-compiled"
        c = per_call([os.path.join(BUILD, "casadyn-bench"), args.urdf, "--quiet", "--only", f,
                      "--libraries", ours] + gen + fl, args.samples, args.extra)
        p = per_call([os.path.join(BUILD, "casadyn-bench-pinocchio"), args.urdf, "--functions", f]
                     + fl, args.samples, args.extra)
        others = {peer: PEERS[peer](args, f, fl) for peer in peers}
        rows.append((f, c, p, others))
        per_instruction = "  %d CasADi instr., %.2f per" % (n_instructions[f], c / n_instructions[f]) \
            if args.per_instruction else ""
        if not args.markdown:
            print("%-32s casadyn %10.0f  pinocchio %10.0f  ratio %.2f" % (f, c, p, p / c)
                  + per_instruction
                  + "".join("  %s %s" % (peer, "-" if a is None else "%.0f ratio %.2f" % (a, a / c))
                            for peer, a in others.items()), flush=True)
    if args.markdown:
        pi = args.per_instruction
        print("| function | casadyn compiled (instructions/call) |"
              + (" CasADi instructions | per CasADi instruction |" if pi else "")
              + " Pinocchio | Pinocchio / casadyn |"
              + "".join(" %s | %s / casadyn |" % (peer, peer) for peer in peers))
        print("|---|---:|" + ("---:|---:|" if pi else "") + "---:|---:|" + "---:|---:|" * len(peers))
        for f, c, p, others in rows:
            cells = "".join(" - | - |" if a is None else " %.0f | %.2f |" % (a, a / c)
                            for a in others.values())
            print("| `%s` | %.0f |" % (f, c)
                  + (" %d | %.2f |" % (n_instructions[f], c / n_instructions[f]) if pi else "")
                  + " %.0f | %.2f |" % (p, p / c) + cells)


def saved_casadi_per_call(args, function, fl, python, script, library):
    """A peer script's .casadi functions (`script --save-only --work DIR`) compiled with casadyn's
    flags by casadyn-bench --time-casadi, per call; None where the peer does not offer the
    function on this robot or differs from Pinocchio's numeric values (the script's check)."""
    with tempfile.TemporaryDirectory(prefix=library + "-callgrind-") as work:
        r = subprocess.run([python, os.path.join(ROOT, "scripts", script), args.urdf,
                            "--save-only", "--work", work, "--functions", function] + fl,
                           capture_output=True, text=True)
        if r.returncode != 0 or not any(n.endswith(".casadi") for n in os.listdir(work)):
            return None
        return per_call([os.path.join(BUILD, "casadyn-bench"), "--time-casadi", work, "--library",
                         library, args.urdf] + fl, args.samples, args.extra)


def adam_per_call(args, function, fl):
    """adam's compiled function per call (scripts/bench_adam.py in .venv-adam)."""
    return saved_casadi_per_call(args, function, fl,
                                 os.path.join(ROOT, ".venv-adam", "bin", "python"),
                                 "bench_adam.py", "adam-compiled")


def pinocchio_casadi_per_call(args, function, fl):
    """Pinocchio's algorithm on casadi::SX compiled with casadyn's flags."""
    return saved_casadi_per_call(args, function, fl, os.path.join(ROOT, ".venv", "bin", "python"),
                                 "bench_pinocchio_casadi.py", "pinocchio-casadi")


def cppadcg_per_call(args, function, fl, variant):
    """Pinocchio's CppADCodeGen function, or None where the worker does not offer it or it
    differs from Pinocchio's numeric values (the worker's check)."""
    worker = os.path.join(BUILD, "casadyn-bench-pinocchio-cppadcg")
    if not os.path.exists(worker):
        return None
    if variant == "pinocchio-cppadcg-ofast":
        flags = ["--cflags", "-Ofast"]
    else:  # the flags casadyn-bench compiled casadyn's own function with
        tag = os.path.splitext(os.path.basename(args.urdf))[0] + ("-floating" if fl else "")
        flags = ["--casadyn-manifest", os.path.join(BUILD, "bench-cache", tag, "manifest.json")]
    with tempfile.TemporaryDirectory(prefix=variant + "-callgrind-") as work:
        cmd = [worker, args.urdf, "--work", work, "--library", variant, "--functions", function] \
            + flags + fl
        r = subprocess.run(cmd + ["--samples", "1", "--repeats", "1"], capture_output=True,
                           text=True)
        if r.returncode != 0 or not json.loads(r.stdout[r.stdout.index("{"):])["results"]:
            return None
        return per_call(cmd + ["--reuse"], args.samples, args.extra)


PEERS = {"adam": adam_per_call, "pinocchio-casadi": pinocchio_casadi_per_call,
         "pinocchio-cppadcg": lambda a, f, fl: cppadcg_per_call(a, f, fl, "pinocchio-cppadcg"),
         "pinocchio-cppadcg-ofast":
             lambda a, f, fl: cppadcg_per_call(a, f, fl, "pinocchio-cppadcg-ofast")}


if __name__ == "__main__":
    main()
