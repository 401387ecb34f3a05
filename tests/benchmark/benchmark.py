#!/usr/bin/python3
"""Table, fits and chart of the dam-break benchmark run by tests/benchmark/run.

Usage: benchmark.py BENCH_DIR N [N ...]
Reads BENCH_DIR/<code>-N/{log,time}.sphFoam.t{1,2} for each code of
BENCH_SOLVERS (default "sph dfsph iisph"; sph is wcsph) and
BENCH_DIR/interFoam-N/time.interFoam.t1; writes BENCH_DIR/benchmark.csv
and BENCH_DIR/benchmark.png. Missing or failed runs show as '-'.
"""
import csv
import os
import subprocess
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.ticker

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from timefiles import grab, grab_all, elapsed, rss_mb, exit_ok  # noqa: E402

THREADS = tuple(int(t) for t in os.environ.get("BENCH_THREADS", "1 2").split())
SOLVERS = os.environ.get("BENCH_SOLVERS", "sph dfsph iisph").split()
TANK = os.environ.get("BENCH_TANK", "4")
SCENE = "3D, 4a tank a/2 deep" if TANK == "3d" else f"2D, {TANK}a tank"


def sph_run(d, code, N, t):
    log, tim = f"{d}/{code}-{N}/log.sphFoam.t{t}", f"{d}/{code}-{N}/time.sphFoam.t{t}"
    if not exit_ok(tim):
        return None
    r = dict(
        fluid=grab(log, r"SPH cloud \S+: (\d+) fluid particles", int),
        boundary=grab(log, r"fluid particles, (\d+) boundary particles", int),
        steps=grab(log, r"(?m)^Steps = (\d+)", int),
        wall=grab(log, r"(?m)^WallTime = (\S+) s"),
        total=elapsed(tim), rss=rss_mb(tim))
    if None in r.values():
        return None
    r["rate"] = r["fluid"]*r["steps"]/r["wall"]/1e6
    # Pressure iterations per step (dfsph: both solves); 0 for wcsph
    its = grab_all(log, r"iterations per step (\S+) \(density\) \+ (\S+) \(divergence\)")
    # isph: BiCGSTAB iterations of its one Poisson solve
    its = its or grab_all(log, r"Poisson iterations per step ([0-9.eE+-]+)")
    r["its"] = sum(its) if its else 0.0
    r["bpp"] = r["rss"]*2**20/(r["fluid"] + r["boundary"])
    return r


def interfoam_wall(d, N):
    tim = f"{d}/interFoam-{N}/time.interFoam.t1"
    ok = exit_ok(tim)
    return elapsed(tim) if ok else None


def fit(x, y):
    """Least-squares slope of log y against log x (None if < 2 points)."""
    return np.polyfit(np.log(x), np.log(y), 1)[0] if len(x) > 1 else None


def main(d, Ns):
    runs = {(c, N, t): sph_run(d, c, N, t) for c in SOLVERS for N in Ns for t in THREADS}
    ifoam = {N: interfoam_wall(d, N) for N in Ns}
    try:
        rev = subprocess.run(["git", "-C", os.path.dirname(__file__),
                              "describe", "--always", "--dirty"],
                             capture_output=True, text=True).stdout.strip()
    except OSError:
        rev = "?"
    end = grab(f"{d}/{SOLVERS[0]}-{Ns[0]}/system/caseParameters",
               r"(?m)^endTime\s+(\S+);", str)

    print(f"""
Dam-break benchmark ({SCENE}, endTime {end} s, one write at the end)
  git {rev}, {os.cpu_count()} cores
  (timings are only comparable on an otherwise idle machine)
  wall_s         sphFoam's WallTime: its time loop, first step to the final
                 write; excludes start-up (reading the case, building the
                 cloud). total_s: the whole process, start-up included.
  Mpart-steps/s  fluid particles x steps / wall_s / 1e6 (time-loop rate)
  bytes/particle peak RSS / (fluid + boundary particles); includes the mesh
                 and OpenFOAM's own memory, so overstates small cases
  its/step       pressure iterations per step (dfsph: density + divergence)
  wall_s/sim_s   wall_s per simulated second
  interFoam_wall_s  interFoam's whole process, 1 process, 12 N^2 cells (same N)
""")
    cols = ["solver", "N", "fluid", "boundary", "steps", "its/step", "threads", "wall_s",
            "wall_s/sim_s", "total_s", "Mpart-steps/s", "peakRSS_MB", "bytes/particle",
            "interFoam_wall_s"]
    # Column formats: width from the header, then precision
    fmts = ["s", "d", "d", "d", "d", ".1f", "d", ".3f", ".1f", ".3f", ".3f", ".1f", ".0f", ".3f"]
    widths = [max(len(c), 6) + 2 for c in cols]
    print("".join(f"{c:>{w}}" for c, w in zip(cols, widths)))
    rows = []
    name = {"sph": "wcsph"}
    for c in SOLVERS:
      for N in Ns:
        for t in THREADS:
            r = runs[(c, N, t)] or {}
            row = [name.get(c, c), N, r.get("fluid"), r.get("boundary"), r.get("steps"),
                   r.get("its"), t, r.get("wall"),
                   r["wall"]/float(end) if r else None, r.get("total"), r.get("rate"),
                   r.get("rss"), r.get("bpp"), ifoam[N] if t == THREADS[0] else None]
            rows.append(row)
            print("".join(f"{'-' if v is None else format(v, f):>{w}}"
                          for v, f, w in zip(row, fmts, widths)))

    with open(f"{d}/benchmark.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        w.writerows([["" if v is None else v for v in row] for row in rows])

    print("\nCost exponent p: wall_s/steps ~ fluid^p "
          "(least squares over the sizes; 1 = linear)")
    fig, ax = plt.subplots(figsize=(6, 4))
    for c in SOLVERS:
      for t in THREADS:
        ok = [runs[(c, N, t)] for N in Ns if runs[(c, N, t)]]
        x = [r["fluid"] for r in ok]
        p = fit(x, [r["wall"]/r["steps"] for r in ok])
        print(f"  {name.get(c, c)}, {t} thread(s): p = " + ("-" if p is None else f"{p:.3f}")
              + f"  ({len(ok)} sizes)")
        ax.plot(x, [r["rate"] for r in ok], "o-", label=f"{name.get(c, c)}, {t} thread(s)")
      for N in Ns:
        a, b = runs.get((c, N, 1)), runs.get((c, N, 2))
        if a and b:
            print(f"  {name.get(c, c)} N = {N}: 2-thread speed-up {a['wall']/b['wall']:.2f}x")
    # Wall time per simulated second against wcsph's, same N and threads
    for c in SOLVERS[1:]:
        for N in Ns:
            for t in THREADS:
                a, b = runs.get((SOLVERS[0], N, t)), runs[(c, N, t)]
                if a and b:
                    print(f"  N = {N}, {t} thread(s): {name.get(c, c)} takes "
                          f"{b['wall']/a['wall']:.2f}x {name.get(SOLVERS[0], SOLVERS[0])}'s wall time")
    # Marginal memory: slope of peak RSS against particles, free of the
    # fixed libraries/mesh share that inflates bytes/particle
    ok = [runs[(SOLVERS[0], N, 1)] for N in Ns if runs.get((SOLVERS[0], N, 1))]
    if len(ok) > 1:
        n = [r["fluid"] + r["boundary"] for r in ok]
        s = np.polyfit(n, [r["rss"]*2**20 for r in ok], 1)[0]
        print(f"  marginal memory ({name.get(SOLVERS[0], SOLVERS[0])}, 1 thread, slope of peak RSS): "
              f"{s:.0f} bytes/particle")

    ax.set_xscale("log")
    # Tick the sizes themselves: the range is too narrow for decade ticks
    sizes = sorted({r["fluid"] for r in runs.values() if r})
    ax.set_xticks(sizes, [str(n) for n in sizes])
    ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
    ax.set_xlabel("fluid particles")
    ax.set_ylabel("million particle-steps / s (time loop)")
    ax.set_yscale("log")
    ax.set_title(f"sphFoam dam break ({SCENE}), endTime {end} s")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{d}/benchmark.png", dpi=120)
    print(f"\nWrote {d}/benchmark.csv and {d}/benchmark.png")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], [int(n) for n in sys.argv[2:]])
