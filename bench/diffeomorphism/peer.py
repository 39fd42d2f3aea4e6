#!/usr/bin/env python3
"""Side-by-side fit time: the greedy diffeomorphic fit of Perrin & Schlehuber-Caissier 2016 in
plain numpy against the Rust `skills::Diffeomorphism::fit`, on the same 3-D demonstration.

    python3 bench/diffeomorphism/peer.py            # from the repository root

The script creates a virtual environment next to itself (`.venv`, numpy only) on first use and
re-runs itself inside it. It then times the numpy fit (median over many runs), runs
`cargo bench -p skills --bench diffeomorphism -- fit_3d` for the Rust side, and prints both
medians and their ratio as one JSON line. Both sides use the same algorithm and parameters
(K = 150, beta = 0.5, mu = 0.6, rho cap 20, 20 golden-section steps, tolerance 1e-6, the final
translation sending Phi(0) to 0) on the same 10-waypoint minimum-jerk reach; the numpy fit's
largest residual is printed so that the two can be checked to do the same work.
"""

import json
import os
import re
import statistics
import subprocess
import sys
import time
import venv
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
VENV = HERE / ".venv"

K, BETA, MU, RHO_CAP, STEPS, TOL = 150, 0.5, 0.6, 20.0, 20, 1e-6
BOUND = 1.1658219907985628  # e^(1/2) / sqrt(2)


def ensure_venv():
    python = VENV / "bin" / "python"
    if Path(sys.prefix).resolve() == VENV.resolve():
        return
    if not python.exists():
        venv.create(VENV, with_pip=True)
        subprocess.run([str(python), "-m", "pip", "install", "--quiet", "numpy"], check=True)
    os.execv(str(python), [str(python), __file__, *sys.argv[1:]])


def reach(n=10):
    import numpy as np

    start, goal = np.array([0.45, 0.25, 0.30]), np.array([0.62, -0.10, 0.06])
    times = np.linspace(0.0, 2.0, n)
    s = times / 2.0
    progress = 10 * s**3 - 15 * s**4 + 6 * s**5
    lift = np.outer(np.sin(np.pi * progress), [0.0, 0.05, 0.12])
    return start + np.outer(progress, goal - start) + lift, times


def golden(f, low, high, steps):
    inv = 0.6180339887498949
    a, b = low, high
    c, d = b - inv * (b - a), a + inv * (b - a)
    fc, fd = f(c), f(d)
    best, best_cost = (c, fc) if fc <= fd else (d, fd)
    for _ in range(steps):
        if fc <= fd:
            b, d, fd = d, c, fc
            c = b - inv * (b - a)
            fc = f(c)
            if fc < best_cost:
                best, best_cost = c, fc
        else:
            a, c, fc = c, d, fd
            d = a + inv * (b - a)
            fd = f(d)
            if fd < best_cost:
                best, best_cost = d, fd
    return best


def fit(points, times):
    """Returns the translations (c, v, rho), goal, scale and the largest residual (metres)."""
    import numpy as np

    goal = points[-1]
    scale = points.std(axis=0).max()
    y = (points - goal) / scale
    tau = (times[-1] - times) / (times[-1] - times[0])
    z = np.outer(tau, y[0])
    translations = []

    def best(c, v):
        d = ((z - c) ** 2).sum(axis=1)
        r = z - y
        rr, rv, vv = (r * r).sum(), r @ v, v @ v
        cost = lambda rho: (rr + (np.exp(-rho * rho * d) * (2 * rv + np.exp(-rho * rho * d) * vv)).sum()) / len(z)
        upper = min(MU * BOUND / np.linalg.norm(v), RHO_CAP)
        return golden(cost, 0.0, upper, STEPS)

    def apply(c, v, rho, x):
        return x + np.outer(np.exp(-rho * rho * ((x - c) ** 2).sum(axis=1)), v)

    for _ in range(K):
        res = np.linalg.norm(z - y, axis=1)
        m = int(res.argmax())
        if res[m] <= TOL:
            break
        c, v = z[m].copy(), BETA * (y[m] - z[m])
        rho = best(c, v)
        z = apply(c, v, rho, z)
        translations.append((c, v, rho))
    origin = np.zeros((1, 3))
    for c, v, rho in translations:
        origin = apply(c, v, rho, origin)
    if np.any(origin != 0):
        c, v = origin[0].copy(), -origin[0]
        rho = best(c, v)
        z = apply(c, v, rho, z)
        translations.append((c, v, rho))
    return translations, goal, scale, float(np.linalg.norm(z - y, axis=1).max() * scale)


def rust_fit_median_us():
    """Runs the divan bench and returns fit_3d/10's median in microseconds."""
    out = subprocess.run(
        ["cargo", "bench", "-p", "skills", "--bench", "diffeomorphism", "--", "fit_3d"],
        cwd=ROOT, check=True, capture_output=True, text=True,
    ).stdout
    units = {"ns": 1e-3, "µs": 1.0, "us": 1.0, "ms": 1e3, "s": 1e6}
    for line in out.splitlines():
        if re.search(r"─ 10\s", line):
            cells = [c.strip() for c in line.split("│")]
            value, unit = cells[2].split()  # fastest | slowest | median | ...
            return float(value) * units[unit], line.strip()
    raise SystemExit("could not find fit_3d/10 in the divan output:\n" + out)


def main():
    ensure_venv()
    import numpy as np

    points, times = reach()
    translations, _, _, residual = fit(points, times)
    runs = []
    for _ in range(30):
        t0 = time.perf_counter()
        fit(points, times)
        runs.append(time.perf_counter() - t0)
    numpy_us = statistics.median(runs) * 1e6
    rust_us, rust_line = rust_fit_median_us()
    print(json.dumps({
        "demo": "3-D reach, 10 waypoints",
        "numpy_version": np.__version__,
        "numpy_fit_median_us": round(numpy_us, 1),
        "numpy_translations": len(translations),
        "numpy_max_residual_m": residual,
        "rust_fit_median_us": round(rust_us, 1),
        "rust_divan_line": rust_line,
        "ratio_numpy_over_rust": round(numpy_us / rust_us, 1),
    }))


if __name__ == "__main__":
    main()
