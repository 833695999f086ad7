#!/usr/bin/env python3
"""Issue 12's peer tables and plots: callgrind instructions per call of casadyn's compiled code
beside Pinocchio's numeric library, Pinocchio on casadi::SX (pinocchio-casadi), Pinocchio's
CppADCodeGen code at casadyn's flags and at -Ofast, and adam where it runs, on UR5, Panda,
ANYmal floating, Talos floating and the 6..60 DOF chains, with the n_nodes of the CasADi peers.

    .venv/bin/python bench/runners/bench_peers.py --run [--robots TAG,...] [--peer-timeout 1500]
        [--peers LIST] [--functions LIST] [--remeasure-casadyn LIST]
    .venv/bin/python bench/runners/bench_peers.py --render

--run calls bench/runners/bench_callgrind.py once per robot (--json results/peers/<tag>.json
--resume: a robot cut short is resumed where it stopped, and a pass with other --peers adds
their cells; its log beside it, <tag>.log).
--render reads results/peers/*.json and writes results/peers/tables.md (the tables, the
instructions per CasADi instruction, the targets; the same between the markers of
docs/benchmarks/peers.md) and the plots peers_ratio.png and peers_sweep.png in docs/benchmarks/.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# tests/ for the package `oracles` (tests/oracles/robot_data.py: example-robot-data's paths)
sys.path.insert(0, os.path.join(ROOT, "tests"))
from oracles.robot_data import robot_data  # noqa: E402

DOCS = os.path.join(ROOT, "docs", "benchmarks")
RESULTS = os.path.join(DOCS, "results", "peers")
FUNCTIONS = ["inverse_dynamics", "forward_dynamics", "mass_matrix",
             "inverse_dynamics_derivatives", "forward_dynamics_derivatives"]
SHORT = {"inverse_dynamics": "ID", "forward_dynamics": "FD", "mass_matrix": "M",
         "inverse_dynamics_derivatives": "∇ID", "forward_dynamics_derivatives": "∇FD"}
PEERS = ["pinocchio-cppadcg", "pinocchio-cppadcg-ofast", "pinocchio-casadi", "adam"]
CASADI_PEERS = ["pinocchio-casadi", "adam"]  # the ones with n_nodes
EQUAL_FLAGS = ["pinocchio-cppadcg", "pinocchio-casadi", "adam"]  # compiled with casadyn's flags
SWEEP = [6, 12, 24, 36, 48, 60]
ROBOTS = [  # tag, label, URDF, floating
    ("ur5", "UR5", lambda: str(robot_data("ur_description/urdf/ur5_robot.urdf")), False),
    ("panda", "Panda", lambda: str(robot_data("panda_description/urdf/panda.urdf")), False),
    ("anymal-floating", "ANYmal (floating)",
     lambda: str(robot_data("anymal_b_simple_description/robots/anymal.urdf")), True),
    ("talos-floating", "Talos (floating)",
     lambda: str(robot_data("talos_data/robots/talos_reduced.urdf")), True),
] + [("chain_%ddof" % n, "chain %d DOF" % n,
      (lambda n=n: os.path.join(ROOT, "build", "models", "chains", "chain_%ddof.urdf" % n)), False)
     for n in SWEEP]
COLORS = {"pinocchio": "#d62728", "pinocchio-casadi": "#e377c2", "pinocchio-cppadcg": "#7f7f7f",
          "pinocchio-cppadcg-ofast": "#bcbd22", "adam": "#8c564b", "casadyn": "#1f77b4"}


def run(args):
    os.makedirs(RESULTS, exist_ok=True)
    wanted = [t for t in args.robots.split(",") if t]
    for tag, label, urdf, floating in ROBOTS:
        if wanted and tag not in wanted:
            continue
        out = os.path.join(RESULTS, tag + ".json")
        cmd = [sys.executable, os.path.join(ROOT, "bench", "runners", "bench_callgrind.py"), urdf(),
               "--functions", args.functions, "--generated", ",".join(FUNCTIONS),
               "--samples", str(args.samples), "--extra", str(args.extra),
               "--peers", ",".join(p for p in args.peers.split(",") if p != "adam"),
               "--per-instruction",
               "--json", out, "--resume", "--peer-timeout", str(args.peer_timeout),
               "--remeasure-casadyn", args.remeasure_casadyn] \
            + (["--floating"] if floating else []) \
            + (["--adam"] if "adam" in args.peers.split(",") else [])
        t = time.time()
        with open(os.path.join(RESULTS, tag + ".log"), "a") as log:
            log.write("# %s  %s\n# load %s\n" % (time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
                                                 " ".join(cmd[1:]), open("/proc/loadavg").read().strip()))
            log.flush()
            r = subprocess.run(cmd, stdout=log, stderr=log)
            log.write("# exit %d after %.0f s\n" % (r.returncode, time.time() - t))
        print("%-20s exit %d, %.0f s" % (tag, r.returncode, time.time() - t), flush=True)


# ----------------------------------------------------------------------------- render

def load():
    docs = {}
    for tag, label, _, _ in ROBOTS:
        path = os.path.join(RESULTS, tag + ".json")
        if os.path.exists(path):
            with open(path) as fh:
                docs[tag] = json.load(fh)
    return docs


def rows_of(doc):
    return {r["function"]: r for r in doc["rows"]}


def num(x, nd=0):
    return "–" if x is None else ("{:,.%df}" % nd).format(x).replace(",", " ")


def pct(x):
    """100 x with one decimal, two under 0.1 (a margin of 0.01% does not read "0.0%")."""
    return "%.1f" % (100 * x) if 100 * x >= 0.1 else "%.2f" % (100 * x)


def peer_cell(row, peer):
    p = row["peers"].get(peer)
    if p is None:
        return "not run", None
    if p.get("instructions") is None:
        if p.get("timed_out"):
            return "timeout", None
        return "–", None
    return num(p["instructions"]), p["instructions"] / row["casadyn"]


def fastest_peer(row):
    """(name, count) of the peer compiled at casadyn's flags with the fewest instructions
    (the target: at equal flags; Pinocchio numeric and cppadcg -Ofast not counted)."""
    best = None
    for peer in EQUAL_FLAGS:
        p = row["peers"].get(peer) or {}
        if p.get("instructions") is not None and (best is None or p["instructions"] < best[1]):
            best = (peer, p["instructions"])
    return best


def render(args):
    docs = load()
    label = {t: l for t, l, _, _ in ROBOTS}
    md = ["<!-- written by bench/runners/bench_peers.py --render from results/peers/*.json -->", ""]
    notes = []
    for tag, doc in docs.items():
        rows = rows_of(doc)
        # the commit of each row is in the JSON (casadyn_commit), not on the page (docs/design.md "Docs")
        md.append("**%s** (`%s`%s; %d samples, 1 and 1 + %d passes)\n"
                  % (label[tag], os.path.basename(doc["urdf"]), ", free flyer" if doc["floating"]
                     else "", doc["samples"], doc["extra"]))
        md.append("| function | casadyn compiled (flags) | Pinocchio | cppadcg | cppadcg -Ofast | "
                  "pinocchio-casadi | adam | fastest peer at equal flags / casadyn |")
        md.append("|---|---:|---:|---:|---:|---:|---:|---:|")
        for f in FUNCTIONS:
            r = rows.get(f)
            if r is None:
                md.append("| %s | not measured | | | | | | |" % SHORT[f])
                continue
            cells = []
            for peer in PEERS:
                text, ratio = peer_cell(r, peer)
                cells.append(text + ("" if ratio is None else " (%.2f)" % ratio))
                p = r["peers"].get(peer) or {}
                if p.get("instructions") is None and p.get("note"):
                    if p.get("note") != "not offered":
                        notes.append("- %s %s %s: %s%s" % (
                            label[tag], SHORT[f], peer, p["note"][:300],
                            "" if p.get("timed_out") or p.get("generate_s") is None
                            else " (%.0f s)" % p["generate_s"]))
            best = fastest_peer(r)
            md.append("| %s | %s (%s) | %s (%.2f) | %s | %s |" % (
                SHORT[f], num(r["casadyn"]), r.get("cflags") or "?", num(r["pinocchio"]),
                r["pinocchio"] / r["casadyn"], " | ".join(cells),
                "–" if best is None else "**%.3f** (%s)" % (best[1] / r["casadyn"], best[0])
                if best[1] < r["casadyn"] else "%.3f (%s)" % (best[1] / r["casadyn"], best[0])))
        md.append("")
    md.append("Instructions per call (callgrind); in brackets the ratio to casadyn's count "
              "(> 1: casadyn needs fewer); bold: under 1, the target missed. `–`: the peer "
              "does not offer the function here or failed its check against Pinocchio; "
              "`timeout`: its generation and compile ran past the limit, or it was stopped by hand before "
              "it finished (the notes below say which, and after how long).\n")
    if notes:
        md.append("Why cells are empty:\n")
        md += notes
        md.append("")

    # targets
    misses, met, ofast_misses, node_misses, node_met = [], 0, [], [], 0
    for tag, doc in docs.items():
        for f, r in rows_of(doc).items():
            best = fastest_peer(r)
            if best is not None:
                if best[1] < r["casadyn"]:
                    misses.append("%s %s: %s needs %s%% fewer instructions (%s against %s)" % (
                        label[tag], SHORT[f], best[0], pct(1 - best[1] / r["casadyn"]),
                        num(best[1]), num(r["casadyn"])))
                else:
                    met += 1
            o = (r["peers"].get("pinocchio-cppadcg-ofast") or {}).get("instructions")
            if o is not None and o < r["casadyn"]:
                ofast_misses.append("%s %s (%.2f)" % (label[tag], SHORT[f], o / r["casadyn"]))
            for peer in CASADI_PEERS:
                n = (r["peers"].get(peer) or {}).get("n_nodes")
                if n is not None:
                    if n < r["n_nodes"]:
                        node_misses.append("%s %s: %s %s nodes against casadyn's %s (%s%% fewer)"
                                           % (label[tag], SHORT[f], peer, num(n), num(r["n_nodes"]),
                                              pct(1 - n / r["n_nodes"])))
                    else:
                        node_met += 1
    md.append("### Targets\n")
    md.append("casadyn compiled needs no more instructions than the fastest peer at equal flags "
              "(cppadcg at casadyn's flags, pinocchio-casadi, adam) on %d of %d functions measured "
              "with at least one peer; missed on:\n" % (met, met + len(misses)))
    md += ["- " + m for m in misses] or ["- none"]
    md.append("\ncppadcg -Ofast (not equal flags) under casadyn's count: %s.\n"
              % (", ".join(ofast_misses) or "none"))
    md.append("n_nodes no larger than the CasADi peers' on %d of %d comparisons; missed on:\n"
              % (node_met, node_met + len(node_misses)))
    md += ["- " + m for m in node_misses] or ["- none"]
    md.append("")

    # n_nodes
    md.append("### n_nodes (CasADi SX with CSE) beside the CasADi peers\n")
    md.append("| robot | function | casadyn | pinocchio-casadi | / casadyn | adam | / casadyn |")
    md.append("|---|---|---:|---:|---:|---:|---:|")
    for tag, doc in docs.items():
        for f in FUNCTIONS:
            r = rows_of(doc).get(f)
            if r is None:
                continue
            cells = []
            for peer in CASADI_PEERS:
                n = (r["peers"].get(peer) or {}).get("n_nodes")
                cells.append("– | –" if n is None else "%s | %s%.2f%s" % (
                    num(n), "**" if n < r["n_nodes"] else "", n / r["n_nodes"],
                    "**" if n < r["n_nodes"] else ""))
            md.append("| %s | %s | %s | %s |" % (label[tag], SHORT[f], num(r["n_nodes"]),
                                                 " | ".join(cells)))
    md.append("\nBold: the peer's expression is smaller than casadyn's (the n_nodes "
              "target missed).\n")

    # physical limit
    md.append("### Machine instructions per CasADi instruction\n")
    md.append("| robot | function | casadyn instructions/call | CasADi n_instructions | per "
              "CasADi instruction | flags |")
    md.append("|---|---|---:|---:|---:|---|")
    for tag, doc in docs.items():
        for f in FUNCTIONS:
            r = rows_of(doc).get(f)
            if r is not None:
                md.append("| %s | %s | %s | %s | %.2f | %s |" % (
                    label[tag], SHORT[f], num(r["casadyn"]), num(r["n_instructions"]),
                    r["casadyn"] / r["n_instructions"], r.get("cflags") or "?"))
    md.append("")
    with open(os.path.join(RESULTS, "tables.md"), "w") as fh:
        fh.write("\n".join(md))
    # peers.md holds the same between its two markers
    page = os.path.join(DOCS, "peers.md")
    begin, end = "<!-- bench_peers.py tables begin -->", "<!-- bench_peers.py tables end -->"
    with open(page) as fh:
        text = fh.read()
    if begin in text and end in text:
        text = text[:text.index(begin) + len(begin)] + "\n" + "\n".join(md[2:]) + "\n" + \
            text[text.index(end):]
        with open(page, "w") as fh:
            fh.write(text)
    plot_ratio(docs, label, os.path.join(DOCS, "peers_ratio.png"))
    plot_sweep(docs, os.path.join(DOCS, "peers_sweep.png"))
    print("\n".join(md))


def plot_ratio(docs, label, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker  # noqa: F401
    import numpy as np
    tags = list(docs)
    libs = ["pinocchio"] + PEERS
    fig, axes = plt.subplots(1, len(FUNCTIONS), figsize=(3.6 * len(FUNCTIONS), 4.4), sharey=True)
    width = 0.8 / len(libs)
    for ax, f in zip(axes, FUNCTIONS):
        for k, lib in enumerate(libs):
            ys = []
            for t in tags:
                r = rows_of(docs[t]).get(f)
                v = None if r is None else (r["pinocchio"] if lib == "pinocchio" else
                                            (r["peers"].get(lib) or {}).get("instructions"))
                ys.append(np.nan if v is None else v / r["casadyn"])
            ax.bar(np.arange(len(tags)) + k * width, ys, width, label=lib, color=COLORS[lib])
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_yscale("log")
        ax.yaxis.set_major_formatter(matplotlib.ticker.FormatStrFormatter("%.3g"))
        ax.yaxis.set_minor_formatter(matplotlib.ticker.FormatStrFormatter("%.3g"))
        ax.tick_params(axis="y", which="minor", labelsize=6)
        ax.set_title(SHORT[f])
        ax.set_xticks(np.arange(len(tags)) + 0.4 - width / 2)
        ax.set_xticklabels([label[t] for t in tags], rotation=60, ha="right", fontsize=8)
        ax.grid(axis="y", which="both", alpha=0.3)
    axes[0].set_ylabel("peer / casadyn, instructions per call\n(> 1: casadyn needs fewer)")
    axes[-1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_sweep(docs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(FUNCTIONS), figsize=(3.6 * len(FUNCTIONS), 4))
    for ax, f in zip(axes, FUNCTIONS):
        for lib in ["casadyn", "pinocchio"] + PEERS:
            pts = []
            for n in SWEEP:
                r = rows_of(docs.get("chain_%ddof" % n, {"rows": []})).get(f)
                if r is None:
                    continue
                v = r[lib] if lib in ("casadyn", "pinocchio") else \
                    (r["peers"].get(lib) or {}).get("instructions")
                if v is not None:
                    pts.append((n, v))
            if pts:
                ns, vs = zip(*pts)
                ax.plot(ns, vs, "o-", ms=3, label=lib, color=COLORS[lib])
        ax.set_yscale("log")
        ax.set_title(SHORT[f] + " (chains)")
        ax.set_xlabel("DOF")
        ax.set_xlim(0, 62)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_ylabel("callgrind instructions per call")
    handles = {}
    for ax in axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(lab, h)
    axes[-1].legend(handles.values(), handles.keys(), fontsize=7, loc="upper left",
                    bbox_to_anchor=(1.02, 1))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--run", action="store_true")
    ap.add_argument("--render", action="store_true")
    ap.add_argument("--robots", default="", help="comma-separated tags (default: all)")
    ap.add_argument("--functions", default=",".join(FUNCTIONS))
    ap.add_argument("--peers", default=",".join(PEERS),
                    help="the peers of this pass (a later pass with --resume adds others)")
    ap.add_argument("--remeasure-casadyn", default="",
                    help="functions whose casadyn count is measured again (a newer casadyn), the "
                    "rows' other cells kept")
    ap.add_argument("--samples", type=int, default=10)
    ap.add_argument("--extra", type=int, default=3)
    ap.add_argument("--peer-timeout", type=float, default=1500)
    args = ap.parse_args()
    if args.run:
        run(args)
    if args.render:
        render(args)


if __name__ == "__main__":
    main()
