#!/usr/bin/env python3
"""Instructions per call (valgrind --tool=callgrind), stable where wall time is noisy: casadyn
compiled (casadyn-bench) beside Pinocchio (casadyn-bench-pinocchio) on one robot, and with
--adam adam's functions (bench/workers/bench_adam.py in .venv-adam, compiled by casadyn-bench
--time-casadi with casadyn's flags); --peers pinocchio-casadi adds Pinocchio's algorithms on
casadi::SX (bench/workers/bench_pinocchio_casadi.py), compiled likewise; --peers pinocchio-cppadcg,
pinocchio-cppadcg-ofast Pinocchio's CppADCodeGen code (build/casadyn-bench-pinocchio-cppadcg),
compiled with casadyn's flags for the same function (casadyn-bench's manifest) or with -Ofast,
generated once outside valgrind and loaded with --reuse under it.

Each program runs twice under callgrind with the same samples and 1 and 1 + K timed passes;
the difference of the two totals over K * samples calls is the per-call count (set-up, URDF
parsing and sampling cancel out). per_call_by_function splits that count by function
(callgrind_annotate's own counts; bench/mujoco/bench_mujoco.py).

    .venv/bin/python bench/runners/bench_callgrind.py URDF [--floating] [--functions LIST]
        [--generated LIST] [--samples 20] [--extra 5] [--markdown] [--adam] [--peers LIST]
        [--numeric] [--per-instruction] [--json FILE [--resume]] [--peer-timeout S] [--march ARCH]

--per-instruction adds, per casadyn function, its machine instructions per CasADi instruction
(the per-call count over the manifest's n_instructions: how far the compiled code is from
one machine instruction per operation of the straight-line code).

--json FILE writes every row (counts, n_nodes and n_instructions where known, each peer's
generation wall time and why a cell is empty) to FILE, rewritten after each function so that a
run cut short keeps what it measured; --resume keeps FILE's rows and measures only the functions
it lacks (and the peers a row lacks, or had no worker for); --remeasure-casadyn LIST measures
casadyn's own count again for these functions (a newer casadyn: its n_nodes, n_instructions and
flags with it), keeping the row's Pinocchio and peer cells. Each row records the last commit of
casadyn's sources its casadyn count is of (casadyn_commit). --peer-timeout S stops a peer's generation and compile (outside valgrind: CppADCodeGen
takes minutes on the large robots) after S seconds of wall time, its process group killed; the
cell is then reported as timed out, with the time it ran.
"""
import argparse
import json
import os
import re
import signal
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.join(ROOT, "build")
DEFAULT = ("inverse_dynamics,forward_dynamics,mass_matrix,gravity,coriolis,"
           "inverse_dynamics_derivatives,forward_dynamics_derivatives")


def total_ir(cmd, by_function=False):
    """The instructions cmd executes under callgrind; by_function: {function: its own
    (exclusive) instructions} as callgrind_annotate names them ("file:function [object]")."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "cg.out")
        r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out] + cmd,
                           capture_output=True, text=True)
        m = re.search(r"Collected : (\d+)", r.stderr)
        if r.returncode != 0 or not m:
            raise RuntimeError("callgrind failed: %s\n%s" % (" ".join(cmd), r.stderr[-2000:]))
        if not by_function:
            return int(m.group(1))
        table = subprocess.run(["callgrind_annotate", "--threshold=100", out], check=True,
                               capture_output=True, text=True).stdout
    counts = {}
    for line in table.splitlines():
        f = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+(.+)$", line)
        if f and "PROGRAM TOTALS" not in line:
            counts[f.group(2)] = int(f.group(1).replace(",", ""))
    return counts


class PeerTimeout(Exception):
    pass


def run_limited(cmd, timeout):
    """subprocess.run(cmd) in its own process group, killed whole (the worker's gcc too) after
    timeout seconds (None: no limit)."""
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         start_new_session=True)
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        raise PeerTimeout()
    return subprocess.CompletedProcess(cmd, p.returncode, out, err)


def march_option(args):
    """casadyn-bench's --march for this run's --march (none without it)."""
    return ["--march", args.march] if args.march else []


def per_call(cmd, samples, extra):
    base = ["--samples", str(samples), "--max-seconds", "1e9"]
    a = total_ir(cmd + base + ["--repeats", "1"])
    b = total_ir(cmd + base + ["--repeats", str(1 + extra)])
    return (b - a) / (samples * extra)


def per_call_by_function(cmd, samples, extra):
    """per_call for each function's own instructions (where a call's instructions go):
    {function: instructions per call}; their sum is per_call's count."""
    base = ["--samples", str(samples), "--max-seconds", "1e9"]
    a = total_ir(cmd + base + ["--repeats", "1"], by_function=True)
    b = total_ir(cmd + base + ["--repeats", str(1 + extra)], by_function=True)
    return {f: (b.get(f, 0) - a.get(f, 0)) / (samples * extra) for f in set(a) | set(b)}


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
    ap.add_argument("--json", default="", help="write the rows to this file (after each function)")
    ap.add_argument("--resume", action="store_true",
                    help="keep --json's rows, measure only the functions it lacks")
    ap.add_argument("--remeasure-casadyn", default="",
                    help="with --resume: measure casadyn's count again for these functions "
                    "(comma-separated), keeping the row's other cells")
    ap.add_argument("--march", default="",
                    help="generate --march for casadyn's functions and the CasADi peers' "
                    "(CppADCodeGen: in the flags it takes from casadyn's manifest; -Ofast + it)")
    ap.add_argument("--peer-timeout", type=float, default=None,
                    help="wall-clock seconds for one peer's generation and compile")
    args = ap.parse_args()
    fl = ["--floating"] if args.floating else []
    march = march_option(args)
    args.urdf = os.path.abspath(args.urdf)  # the path is part of casadyn-bench's cache key
    gen = ["--functions", args.generated] if args.generated else []
    # Generate (or find in the cache) once, outside valgrind; --numeric alone needs no
    # generated code (casadyn-bench --libraries casadyn-numeric generates nothing).
    manifest = {}
    casadyn_generate_s = None
    tag = os.path.splitext(os.path.basename(args.urdf))[0] + ("-floating" if fl else "")
    if not args.numeric or args.per_instruction:
        t0 = time.time()
        subprocess.run([os.path.join(BUILD, "casadyn-bench"), args.urdf, "--quiet", "--samples",
                        "1", "--repeats", "1", "--libraries", "casadyn-compiled"] + gen + fl + march,
                       check=True, capture_output=True)
        casadyn_generate_s = time.time() - t0
        with open(os.path.join(BUILD, "bench-cache", tag, "manifest.json")) as fh:
            manifest = {f["name"]: f for f in json.load(fh)["functions"]}
    n_instructions = {name: f["n_instructions"] for name, f in manifest.items()}
    peers = (["adam"] if args.adam else []) + [x for x in args.peers.split(",") if x]
    doc = {"urdf": args.urdf, "robot": tag, "floating": args.floating, "samples": args.samples,
           "extra": args.extra, "method": "callgrind Ir, (runs with 1 + extra passes - runs with 1 "
           "pass) / (samples * extra)", "casadyn_generate_s": casadyn_generate_s, "rows": []}
    if args.json and args.resume and os.path.exists(args.json):
        with open(args.json) as fh:
            doc["rows"] = json.load(fh)["rows"]
    done = {r["function"]: r for r in doc["rows"]}
    remeasure = [x for x in args.remeasure_casadyn.split(",") if x]
    # The last commit of casadyn's sources (not HEAD: the results' own commits come after it).
    commit = subprocess.run(["git", "-C", ROOT, "log", "-1", "--format=%h", "--", "src", "include",
                             "bench", "cmake", "CMakeLists.txt"],
                            capture_output=True, text=True).stdout.strip() or None
    rows = []
    for f in args.functions.split(","):
        old = done.get(f)
        ours = "casadyn-numeric" if args.numeric else "casadyn-compiled"
        m = manifest.get(f, {})
        if old and f not in remeasure:
            # A kept row keeps the sizes and flags its casadyn count was measured with (the
            # manifest of this run may be of a newer casadyn).
            c, meta = old["casadyn"], {k: old.get(k) for k in
                                       ("n_nodes", "n_instructions", "cflags", "casadyn_commit")}
            if old.get("casadyn_before"):  # kept too (a later pass must not drop it)
                meta["casadyn_before"] = old["casadyn_before"]
        else:
            c = per_call(
                [os.path.join(BUILD, "casadyn-bench"), args.urdf, "--quiet", "--only", f,
                 "--libraries", ours] + gen + fl + march, args.samples, args.extra)
            meta = {"n_nodes": m.get("n_nodes"), "n_instructions": m.get("n_instructions"),
                    "cflags": m.get("cflags"), "casadyn_commit": commit}
            if old:
                meta["casadyn_before"] = {k: old.get(k) for k in
                                          ("casadyn", "n_nodes", "n_instructions", "cflags",
                                           "casadyn_commit")}
                if old.get("cflags") != m.get("cflags"):
                    print("warning: %s: casadyn's flags changed from %s to %s; the peers' cells "
                          "compiled with casadyn's flags were measured with the old ones"
                          % (f, old.get("cflags"), m.get("cflags")), flush=True)
        p = old["pinocchio"] if old else per_call(
            [os.path.join(BUILD, "casadyn-bench-pinocchio"), args.urdf, "--functions", f] + fl,
            args.samples, args.extra)
        others = dict(old["peers"]) if old else {}
        row = {"function": f, "casadyn": c, "pinocchio": p, **meta, "peers": others}

        def save():
            if args.json:
                doc["rows"] = [r for r in doc["rows"] if r["function"] != f] + [row]
                with open(args.json + ".tmp", "w") as fh:
                    json.dump(doc, fh, indent=1)
                os.replace(args.json + ".tmp", args.json)
        save()
        for peer in peers:
            t0 = time.time()
            if peer in others and not others[peer].get("missing_worker"):
                continue  # --resume: measured before
            if peer == "pinocchio-cppadcg-ofast" and \
                    (others.get("pinocchio-cppadcg") or {}).get("timed_out"):
                others[peer] = {"instructions": None, "timed_out": True, "generate_s": None,
                                "note": "not run: pinocchio-cppadcg's generation of the same "
                                "function ran past the limit"}
                save()  # (was not saved when it was the last function of the run)
                continue
            try:
                others[peer] = PEERS[peer](args, f, fl)
            except PeerTimeout:
                others[peer] = {"instructions": None, "timed_out": True,
                                "note": "generation and compile stopped after %.0f s of wall time"
                                % (time.time() - t0)}
            others[peer]["wall_s"] = time.time() - t0
            save()
        rows.append((f, c, p, {k: v["instructions"] for k, v in others.items()}))
        per_instruction = "  %d CasADi instr., %.2f per" % (row["n_instructions"],
                                                              c / row["n_instructions"]) \
            if args.per_instruction and row["n_instructions"] else ""
        if not args.markdown:
            print("%-32s casadyn %10.0f  pinocchio %10.0f  ratio %.2f" % (f, c, p, p / c)
                  + per_instruction
                  + "".join("  %s %s" % (peer, "-" if a is None else "%.0f ratio %.2f" % (a, a / c))
                            for peer, a in rows[-1][3].items()), flush=True)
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


def worker_note(stdout, stderr, returncode):
    """Why a worker gave no result: its JSON's skipped, else the end of its stderr."""
    try:
        doc = json.loads(stdout[stdout.index("{"):])
        if doc.get("skipped"):
            return doc["skipped"], doc
    except ValueError:
        doc = None
    return ("exit %d: %s" % (returncode, " ".join(stderr.split())[-300:])) if returncode \
        else "no result", doc


def saved_casadi_per_call(args, function, fl, python, script, library, sizes_key):
    """A peer script's .casadi functions (`script --save-only --work DIR`) compiled with casadyn's
    flags by casadyn-bench --time-casadi, per call: {"instructions": count or None where the peer
    does not offer the function on this robot or differs from Pinocchio's numeric values (the
    script's check), "note": why, "n_nodes": the peer's, "generate_s": wall time of the script}."""
    with tempfile.TemporaryDirectory(prefix=library + "-callgrind-") as work:
        t0 = time.time()
        r = run_limited([python, os.path.join(ROOT, "bench", "workers", script), args.urdf,
                         "--save-only", "--work", work, "--functions", function] + fl,
                        args.peer_timeout)
        out = {"generate_s": time.time() - t0, "instructions": None, "n_nodes": None}
        note, doc = worker_note(r.stdout, r.stderr, r.returncode)
        sizes = ((doc or {}).get("versions") or {}).get(sizes_key) or {}
        out["n_nodes"] = (sizes.get(function) or {}).get("n_nodes")
        if r.returncode != 0 or not any(n.endswith(".casadi") for n in os.listdir(work)):
            out["note"] = note if note != "no result" else "not offered"
            return out
        cmd = [os.path.join(BUILD, "casadyn-bench"), "--time-casadi", work, "--library", library,
               args.urdf] + fl + march_option(args)
        # Once outside valgrind first: the first --time-casadi run in a fresh folder executes
        # about 100 000 instructions more than the later ones (it writes the .c, .o and .so
        # there the first time), which the difference of the two runs below would take off the
        # extra calls (chain 6 DOF FD: 4 438 per call instead of 7 385).
        subprocess.run(cmd + ["--samples", "1", "--repeats", "1"], check=True,
                       capture_output=True)
        # Ten times the extra passes: the in-process code generation of --time-casadi varies by
        # a few thousand instructions from run to run (about 130 per call over 30 calls).
        out["instructions"] = per_call(cmd, args.samples, 10 * args.extra)
        return out


def adam_per_call(args, function, fl):
    """adam's compiled function per call (bench/workers/bench_adam.py in .venv-adam)."""
    return saved_casadi_per_call(args, function, fl,
                                 os.path.join(ROOT, ".venv-adam", "bin", "python"),
                                 "bench_adam.py", "adam-compiled", "adam_sizes")


def pinocchio_casadi_per_call(args, function, fl):
    """Pinocchio's algorithm on casadi::SX compiled with casadyn's flags."""
    return saved_casadi_per_call(args, function, fl, os.path.join(ROOT, ".venv", "bin", "python"),
                                 "bench_pinocchio_casadi.py", "pinocchio-casadi",
                                 "pinocchio_casadi_sizes")


def cppadcg_per_call(args, function, fl, variant):
    """Pinocchio's CppADCodeGen function: as saved_casadi_per_call, instructions None where the
    worker does not offer it or it differs from Pinocchio's numeric values (the worker's check)."""
    # CASADYN_BENCH_CPPADCG_WORKER: another build of the worker (e.g. one linked with only some
    # of the generators, beside the build's own).
    worker = os.environ.get("CASADYN_BENCH_CPPADCG_WORKER") or \
        os.path.join(BUILD, "casadyn-bench-pinocchio-cppadcg")
    if not os.path.exists(worker):
        return {"instructions": None, "note": "no " + worker, "missing_worker": True}
    if variant == "pinocchio-cppadcg-ofast":
        flags = ["--cflags", "-Ofast" + (" -march=" + args.march if args.march else "")]
    else:  # the flags casadyn-bench compiled casadyn's own function with
        tag = os.path.splitext(os.path.basename(args.urdf))[0] + ("-floating" if fl else "")
        flags = ["--casadyn-manifest", os.path.join(BUILD, "bench-cache", tag, "manifest.json")]
    with tempfile.TemporaryDirectory(prefix=variant + "-callgrind-") as work:
        cmd = [worker, args.urdf, "--work", work, "--library", variant, "--functions", function] \
            + flags + fl
        t0 = time.time()
        r = run_limited(cmd + ["--samples", "1", "--repeats", "1"], args.peer_timeout)
        out = {"generate_s": time.time() - t0, "instructions": None}
        note, doc = worker_note(r.stdout, r.stderr, r.returncode)
        m = re.search(r"%s: ([^;)]*)" % function, (doc or {}).get("version", ""))
        out["cflags"] = m.group(1) if m else None
        if r.returncode != 0 or not doc or not doc["results"]:
            out["note"] = note
            # A worker built without this generator (SMOKE, or linked by hand): measured again
            # by --resume with a worker that has it, as a missing worker is.
            if ": not built" in str(note):
                out["missing_worker"] = True
            return out
        out["instructions"] = per_call(cmd + ["--reuse"], args.samples, args.extra)
        return out


PEERS = {"adam": adam_per_call, "pinocchio-casadi": pinocchio_casadi_per_call,
         "pinocchio-cppadcg": lambda a, f, fl: cppadcg_per_call(a, f, fl, "pinocchio-cppadcg"),
         "pinocchio-cppadcg-ofast":
             lambda a, f, fl: cppadcg_per_call(a, f, fl, "pinocchio-cppadcg-ofast")}


if __name__ == "__main__":
    main()
