"""examples/ur5_min_torque.py on casadyn and on urdf2casadi 1.0.0's inverse dynamics (the
peer): the same problem, so the same optimum (cost and iterations) on the short horizon."""
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def solve(backend: str, plot: Path) -> tuple:
    r = subprocess.run([sys.executable, str(ROOT / "examples/ur5_min_torque.py"), "--quick",
                        "--backend", backend, "--plot", str(plot)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    m = re.search(r"(\d+) iterations, Solve_Succeeded, cost ([0-9.]+)", r.stdout)
    assert m, r.stdout
    assert plot.stat().st_size > 0
    return int(m.group(1)), float(m.group(2))


def test_same_optimum_on_casadyn_and_urdf2casadi(tmp_path):
    iterations, cost = solve("casadyn", tmp_path / "casadyn.png")
    iterations_peer, cost_peer = solve("urdf2casadi", tmp_path / "urdf2casadi.png")
    assert iterations == iterations_peer
    assert abs(cost - cost_peer) <= 1e-6 * cost_peer, (cost, cost_peer)
