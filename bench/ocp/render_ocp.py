"""docs/benchmarks/ocp.md and ocp.png from bench_ocp.py's results JSON: the table of every row,
the ratios of the targets (compiled casadyn's warm solve against each route of the same problem
and Hessian, time to first solution against urdf2casadi and the jit), and the agreement of
routes with the same Hessian option (iterations, cost)."""
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "docs/benchmarks/ocp.md"
PLOT = ROOT / "docs/benchmarks/ocp.png"
ROUTES = ["compiled", "sx", "sx_expand", "sx_jit", "urdf2casadi", "pinocchio"]
ROUTE_NAMES = {"compiled": "casadyn compiled", "sx": "casadyn SX, Opti",
               "sx_expand": "casadyn SX, expand", "sx_jit": "casadyn SX, NLP jit",
               "urdf2casadi": "urdf2casadi 1.0.0", "pinocchio": "Pinocchio callback"}
TARGETS = {"sx": 5.0, "sx_expand": 3.0, "urdf2casadi": 3.0}


def fmt(x, digits=2):
    return "–" if x is None else f"{x:.{digits}f}"


def compiled_commit(rows):
    commits = sorted({r.get("commit", "?") for r in rows if r["route"] == "compiled"})
    return ", ".join(commits)


def problems(rows):
    seen = []
    for r in rows:
        key = (r["problem"], r["N"], r["hessian"])
        if key not in seen:
            seen.append(key)
    return seen


def render(results_path: Path):
    results = json.loads(results_path.read_text())
    rows = results["rows"]
    lines = [f"# Optimal control through each route (`bench/ocp/bench_ocp.py`)", "",
             f"Measured {results['date']} on {results['machine']}; casadyn's compiled rows "
             f"at {compiled_commit(rows)} (every row's commit is in the JSON; the other "
             "routes do not run casadyn's generated code); one "
             "process per row, rows one after another (`load` is the 1-minute load average "
             "when the row ended). Seconds of wall time. Written by "
             "`bench/ocp/bench_ocp.py --render`; the problems and routes are described in the "
             "script's header.", "",
             "| problem | N | Hessian | route | setup s | first solve s | warm solve s | "
             "iterations | NLP functions s (warm) | cost | time to first solution s | load |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for key in problems(rows):
        for route in ROUTES:
            for r in rows:
                if (r["problem"], r["N"], r["hessian"]) != key or r["route"] != route:
                    continue
                if "iterations" not in r:
                    lines.append(f"| {key[0]} | {key[1]} | {key[2]} | {ROUTE_NAMES[route]} | "
                                 f"{r['status']} | | | | | | | {fmt(r.get('load_average'))} |")
                    continue
                lines.append(
                    f"| {key[0]} | {key[1]} | {key[2]} | {ROUTE_NAMES[route]} | "
                    f"{fmt(r['setup_s'])} | {fmt(r['first_solve_s'], 3)} | "
                    f"{fmt(r['warm_solve_s'], 3)} | {r['iterations']} | {fmt(r['warm_nlp_s'], 3)} "
                    f"| {r['cost']:.10g} | {fmt(r['time_to_first_solution_s'])} | "
                    f"{fmt(r.get('load_average'))} |")
    lines += ["", "## Targets", "",
              "Compiled casadyn's warm solve against each route of the same problem and Hessian "
              "(ratio = the route's warm solve / compiled's; target in brackets), and its time "
              "to first solution against the routes that compile at solve time.", "",
              "| problem | N | Hessian | route | warm-solve ratio | target | first-solution "
              "ratio | iterations and cost agree |", "|---|---|---|---|---|---|---|---|"]
    for key in problems(rows):
        group = {r["route"]: r for r in rows if (r["problem"], r["N"], r["hessian"]) == key}
        base = group.get("compiled")
        if not base or "iterations" not in base:
            continue
        for route in ROUTES[1:]:
            r = group.get(route)
            if r is None:
                continue
            if "iterations" not in r:
                first = (f"≥ {r['wall_s'] / base['time_to_first_solution_s']:.1f} "
                         f"({r['status']})" if "did not finish" in r["status"] else "–")
                lines.append(f"| {key[0]} | {key[1]} | {key[2]} | {ROUTE_NAMES[route]} | – | "
                             f"{TARGETS.get(route, '≥ 1')} | {first} | – |")
                continue
            ratio = r["warm_solve_s"] / base["warm_solve_s"]
            target = TARGETS.get(route, 1.0)
            met = "met" if ratio >= target else f"missed by {100 * (1 - ratio / target):.0f} %"
            first = ""
            if route in ("urdf2casadi", "sx_jit"):
                f = r["time_to_first_solution_s"] / base["time_to_first_solution_s"]
                first = f"{f:.1f} ({'met' if f >= 20 else 'missed'}, target 20)"
            agree = (r["iterations"] == base["iterations"] and
                     abs(r["cost"] - base["cost"]) <= 1e-8 * abs(base["cost"]))
            lines.append(f"| {key[0]} | {key[1]} | {key[2]} | {ROUTE_NAMES[route]} | "
                         f"{ratio:.1f} | {target:g} ({met}) | {first} | "
                         f"{'yes' if agree else 'no: %d against %d iterations, cost %.10g' % (r['iterations'], base['iterations'], r['cost'])} |")
    lines += analytical_jacobian_lines(rows)
    PAGE.write_text("\n".join(lines) + "\n" + notes_text())
    plot(rows)


def analytical_jacobian_lines(rows):
    """The symbolic route with casadyn's analytical Jacobian (analytical_jacobian.py's JSON)."""
    path = ROOT / "docs/benchmarks/results/ocp_analytical_jacobian.json"
    if not path.exists():
        return []
    compiled = [r for r in rows if (r["problem"], r["route"], r["hessian"], r["N"]) ==
                ("ur5_p2p", "compiled", "exact", 40) and "warm_solve_s" in r]
    out = ["", "## The symbolic route with casadyn's analytical Jacobian", "",
           "`bench/ocp/analytical_jacobian.py`: ur5_p2p, N = 40, exact Hessian; forward "
           "dynamics as the SX function (CasADi's AD of its graph) or as an MX function calling "
           "it whose Jacobian is casadyn's analytical one (CasADi's `custom_jacobian`), in plain "
           "`Opti` and with `expand=True` (which inlines the SX graph, so the custom Jacobian "
           "is not used). Warm solve seconds; the compiled route of the table above beside them.",
           "", "| forward dynamics | Opti | warm solve s | iterations | cost | against the SX "
           "function | compiled is faster by |", "|---|---|---|---|---|---|---|"]
    data = json.loads(path.read_text())["rows"]
    base = {r["expand"]: r for r in data if r["fd"] == "sx" and "warm_solve_s" in r}
    for r in data:
        if "warm_solve_s" not in r:
            continue
        ratio = base[r["expand"]]["warm_solve_s"] / r["warm_solve_s"]
        faster = (f"{r['warm_solve_s'] / compiled[0]['warm_solve_s']:.1f}" if compiled else "–")
        out.append(f"| {'SX function' if r['fd'] == 'sx' else 'custom Jacobian'} | "
                   f"{'expand' if r['expand'] else 'plain'} | {r['warm_solve_s']:.3f} | "
                   f"{r['iterations']} | {r['cost']:.10g} | {ratio:.2f} | {faster} |")
    return out


def notes_text():
    path = Path(__file__).with_name("ocp_notes.md")
    return "\n" + path.read_text() if path.exists() else ""


def plot(rows):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = [k for k in problems(rows)]
    fig, ax = plt.subplots(figsize=(10, 4.5))
    width = 0.8 / len(ROUTES)
    for j, route in enumerate(ROUTES):
        xs, ys = [], []
        for i, key in enumerate(keys):
            for r in rows:
                if (r["problem"], r["N"], r["hessian"]) == key and r["route"] == route \
                        and "warm_solve_s" in r:
                    xs.append(i + j * width)
                    ys.append(r["warm_solve_s"])
        if xs:
            ax.bar(xs, ys, width, label=ROUTE_NAMES[route])
    ax.set_yscale("log")
    ax.set_xticks([i + 0.4 - width / 2 for i in range(len(keys))])
    ax.set_xticklabels([f"{p}\nN={n}, {h}" for p, n, h in keys], fontsize=7)
    ax.set_ylabel("warm solve [s]")
    ax.legend(fontsize=7)
    ax.set_title("IPOPT warm solve per route (lower is better)")
    fig.tight_layout()
    fig.savefig(PLOT, dpi=110)
