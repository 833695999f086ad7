#!/usr/bin/env python3
"""The ctest test bench_smoke (bench/ctest.cmake): a smoke run of casadyn-bench, not a
benchmark. Runs it on one robot with a few samples and checks what it promises:

- it exits with status 0;
- the JSON it writes (--json FILE) parses, names the robot, and skips no library;
- every library asked has a result for every function that all of them offer
  (inverse_dynamics, mass_matrix, where asked), the casadyn libraries one for every function
  asked, and no library one for a function not asked;
- every result has a finite, positive median and minimum time (min <= median), the number of
  samples asked and at least one, at most the asked number of, timed repeats.

    bench_smoke.py --bench BUILD/casadyn-bench --urdf URDF --robot NAME --out DIR
        --functions LIST --libraries LIST [--floating] [--peer-functions LIST]
        [--samples 5] [--repeats 2]
Exit status 0 when every check holds, 1 otherwise (each failure on stderr).
"""
from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
from pathlib import Path

CASADYN_LIBRARIES = {"casadyn-compiled", "casadyn-numeric", "casadyn-casadi-vm"}
EVERY_LIBRARY_HAS = {"inverse_dynamics", "mass_matrix"}  # the functions every peer times


def check(args) -> list[str]:
    functions = [f for f in args.functions.split(",") if f]
    libraries = [lib for lib in args.libraries.split(",") if lib]
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    json_file = out / "smoke.json"
    json_file.unlink(missing_ok=True)
    command = [args.bench, args.urdf] + (["--floating"] if args.floating else []) + ["--samples", str(args.samples), "--repeats",
               str(args.repeats), "--max-seconds", "0.5", "--functions", ",".join(functions),
               "--libraries", ",".join(libraries), "--cache", str(out / "cache"),
               "--json", str(json_file)]
    print("bench_smoke:", " ".join(command), flush=True)
    r = subprocess.run(command, capture_output=True, text=True, timeout=args.timeout)
    sys.stdout.write(r.stdout)
    sys.stderr.write(r.stderr)
    if r.returncode != 0:
        return [f"casadyn-bench exited with status {r.returncode}"]
    try:
        report = json.loads(json_file.read_text())
    except (OSError, ValueError) as e:
        return [f"{json_file}: no JSON: {e}"]

    errors = []
    if report.get("robot") != args.robot:
        errors.append(f"robot {report.get('robot')!r}, expected {args.robot!r}")
    skipped = report.get("machine", {}).get("skipped", {})
    if skipped:
        errors.append(f"libraries skipped: {skipped}")
    timed: dict[str, set] = {lib: set() for lib in libraries}
    for res in report.get("results", []):
        lib, fn = res.get("library"), res.get("function")
        where = f"{lib} {fn}"
        if lib not in timed:
            errors.append(f"{where}: a library not asked for")
            continue
        if fn not in functions:
            errors.append(f"{where}: a function not asked for")
        if fn in timed[lib]:
            errors.append(f"{where}: timed twice")
        timed[lib].add(fn)
        median, minimum = res.get("median_s"), res.get("min_s")
        for name, t in (("median_s", median), ("min_s", minimum)):
            if not isinstance(t, (int, float)) or not math.isfinite(t) or t <= 0:
                errors.append(f"{where}: {name} = {t!r}, not a finite positive time")
        if isinstance(median, (int, float)) and isinstance(minimum, (int, float)) \
                and minimum > median:
            errors.append(f"{where}: min_s {minimum} > median_s {median}")
        if res.get("samples") != args.samples:
            errors.append(f"{where}: {res.get('samples')} samples, asked {args.samples}")
        if not isinstance(res.get("repeats"), int) or not 1 <= res["repeats"] <= args.repeats:
            errors.append(f"{where}: {res.get('repeats')!r} repeats, asked {args.repeats}")
    for lib in libraries:
        expected = set(functions)
        if lib not in CASADYN_LIBRARIES:
            expected &= set(args.peer_functions.split(",")) if args.peer_functions \
                else EVERY_LIBRARY_HAS
        missing = sorted(expected - timed[lib])
        if missing:
            errors.append(f"{lib}: no result for {', '.join(missing)}")
    n = sum(len(v) for v in timed.values())
    print(f"bench_smoke: {n} results from {len(libraries)} libraries checked", flush=True)
    return errors


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bench", required=True)
    ap.add_argument("--urdf", required=True)
    ap.add_argument("--robot", required=True, help="the robot name the JSON must give")
    ap.add_argument("--out", required=True, help="folder for the JSON and the generated code")
    ap.add_argument("--functions", required=True)
    ap.add_argument("--libraries", required=True)
    ap.add_argument("--floating", action="store_true")
    ap.add_argument("--peer-functions", default="",
                    help="the functions every peer asked must time (default: %s)"
                    % ",".join(sorted(EVERY_LIBRARY_HAS)))
    ap.add_argument("--samples", type=int, default=5)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=280)
    errors = check(ap.parse_args())
    for e in errors:
        print(f"bench_smoke: FAIL: {e}", file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
