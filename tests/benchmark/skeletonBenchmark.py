#!/usr/bin/python3
"""Tori and the table, fit and chart of the skeleton benchmark run by
tests/benchmark/skeleton.

Usage: skeletonBenchmark.py torus TRIANGLES FILE.stl
           Binary STL of an n x m grid torus, 2 n m = TRIANGLES triangles:
           centre 0, axis (0 1 0) (standing on its rim in the x-z plane:
           its Reeb graph along z has one loop), R = 1, r = 0.3;
           n around the axis, m around the tube, n/m near R/r (triangles
           about equilateral).
       skeletonBenchmark.py report BENCH_DIR
           Reads BENCH_DIR/runs.txt (lines "tag triangles model K", written
           by the script) with each run's log.<tag> and time.<tag>; prints
           the table, the exponent fit at K = 64 and the loop check; writes
           BENCH_DIR/skeleton.csv and BENCH_DIR/skeleton.png.
"""
import csv
import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from timefiles import grab_all, elapsed, rss_mb, exit_ok  # noqa: E402

R, r = 1.0, 0.3


def grid(triangles):
    """n, m with 2 n m = triangles and n/m closest to R/r."""
    if triangles < 18 or triangles % 2:
        sys.exit(f'skeletonBenchmark: {triangles} triangles: need an even '
                 'count >= 18 (2 n m, n, m >= 3)')
    nm = triangles // 2
    ms = [m for m in range(3, nm // 3 + 1) if nm % m == 0]
    if not ms:
        sys.exit(f'skeletonBenchmark: {triangles} = 2 n m has no n, m >= 3')
    m = min(ms, key=lambda m: abs(np.log(nm / m / m * r / R)))
    return nm // m, m


def torus(triangles, path):
    n, m = grid(triangles)
    u = 2*np.pi*np.arange(n)/n          # around the axis (0 1 0)
    v = 2*np.pi*np.arange(m)/m          # around the tube
    U, V = np.meshgrid(u, v, indexing='ij')
    rho = R + r*np.cos(V)
    P = np.stack([rho*np.cos(U), r*np.sin(V), rho*np.sin(U)], -1)
    P = P.astype('<f4').reshape(-1, 3)   # the file's precision: exact normals
    idx = lambda i, j: (i % n)*m + j % m
    I, J = np.meshgrid(np.arange(n), np.arange(m), indexing='ij')
    I, J = I.ravel(), J.ravel()
    a, b, c, d = idx(I, J), idx(I + 1, J), idx(I + 1, J + 1), idx(I, J + 1)
    tri = np.concatenate([np.stack([a, d, c], 1), np.stack([a, c, b], 1)])
    X = P[tri].astype(float)
    N = np.cross(X[:, 1] - X[:, 0], X[:, 2] - X[:, 0])
    N /= np.linalg.norm(N, axis=1, keepdims=True)
    rec = np.zeros(len(tri), np.dtype(
        [('n', '<f4', 3), ('v', '<f4', (3, 3)), ('a', '<u2')]))
    rec['n'], rec['v'] = N, P[tri]
    with open(path, 'wb') as f:
        # A binary STL's header must not start with "solid" (read as ASCII)
        f.write(f'binary torus {n} x {m}, R {R}, r {r}, axis (0 1 0)'
                .encode().ljust(80, b' ')[:80])
        f.write(np.uint32(len(tri)).tobytes())
        f.write(rec.tobytes())
    print(f'{path}: {len(tri)} triangles ({n} x {m} grid)')


def run(d, tag):
    """Counts and seconds of one skeletonExtract run, or None if it failed."""
    log, tim = f'{d}/log.{tag}', f'{d}/time.{tag}'
    if not exit_ok(tim):
        return None
    g = grab_all(log, r'\((\w+)\): (\d+) nodes, (\d+) edges, (\d+) loops, '
             r'(\d+) components; (\d+) end,.*; (\S+) s '
             r'\(reading the surface (\S+) s\)\n', str)
    if g is None:
        return None
    with open(log) as f:
        warnings = len(re.findall(r'(?m)^--> FOAM Warning', f.read()))
    return dict(nodes=int(g[1]), edges=int(g[2]), loops=int(g[3]),
                components=int(g[4]), ends=int(g[5]), seconds=float(g[6]),
                read=float(g[7]),
                wall=elapsed(tim), rss=rss_mb(tim), warnings=warnings)


def fit(x, y):
    """Least-squares slope of log y against log x (None if < 2 points)."""
    return np.polyfit(np.log(x), np.log(y), 1)[0] if len(x) > 1 else None


def report(d):
    with open(f'{d}/runs.txt') as f:
        runs = [(t, int(n), mdl, int(k)) for t, n, mdl, k in
                (line.split() for line in f if line.strip())]
    res = {t: run(d, t) for t, *_ in runs}
    try:
        rev = subprocess.run(['git', '-C', os.path.dirname(os.path.abspath(__file__)),
                              'describe', '--always', '--dirty'],
                             capture_output=True, text=True).stdout.strip()
    except OSError:
        rev = '?'
    print(f"""
Skeleton benchmark: tori R = 1, r = 0.3 on their rim (axis (0 1 0)),
levels normal to z; one skeletonExtract process per row
  git {rev}, {os.cpu_count()} cores
  (timings are only comparable on an otherwise idle machine)
  seconds   skeletonExtract's own figure for the extraction (the surface
            already read), excluding start-up and the VTK write
  read_s    reading and checking the surface (STL read, CGAL soup repair,
            orientation, AABB trees, slicer), every surface model alike
  wall_s    the whole process (/usr/bin/time), start-up and VTK included
  meanCurvature ignores K (it only tags nodes with levels)
""")
    cols = ['triangles', 'K', 'model', 'nodes', 'edges', 'loops', 'ends',
            'seconds', 'read_s', 'wall_s', 'peakRSS_MB']
    fmts = ['d', 'd', 's', 'd', 'd', 'd', 'd', '.3f', '.3f', '.2f', '.0f']
    widths = [10, 5, 16, 7, 7, 7, 6, 10, 9, 9, 12]
    print(''.join(f'{c:>{w}}' for c, w in zip(cols, widths)))
    rows, bad, notes = [], [], []
    for tag, n, mdl, k in runs:
        x = res[tag] or {}
        row = [n, k, mdl, x.get('nodes'), x.get('edges'), x.get('loops'),
               x.get('ends'), x.get('seconds'), x.get('read'), x.get('wall'),
               x.get('rss')]
        rows.append(row)
        print(''.join(f"{'-' if v is None else format(v, f):>{w}}"
                      for v, f, w in zip(row, fmts, widths)))
        if x and mdl == 'meanCurvature' and (x['loops'] != 1 or x['ends']):
            notes.append(f'{mdl} on {n} triangles: {x["loops"]} loops, '
                         f'{x["ends"]} ends (a torus: 1 loop, no ends)')
        if not x:
            bad.append(f'{mdl} on {n} triangles, K = {k}: run failed '
                       f'(see {d}/log.{tag})')
        elif mdl == 'reebGraph' and (x['loops'] != 1 or x['components'] != 1):
            bad.append(f'{mdl} on {n} triangles, K = {k}: {x["loops"]} loops, '
                       f'{x["components"]} components (a torus on its rim: 1, 1)')
        if x and x['warnings']:
            bad.append(f'{mdl} on {n} triangles, K = {k}: {x["warnings"]} '
                       f'FOAM warning(s) in {d}/log.{tag}')

    with open(f'{d}/skeleton.csv', 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(cols)
        w.writerows([['' if v is None else v for v in row] for row in rows])

    print('\nCost exponent p: seconds ~ triangles^p '
          '(least squares over the sizes; 1 = linear)')
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    series = sorted({(mdl, k) for _, _, mdl, k in runs})
    for mdl, k in series:
        pts = sorted((n, res[t]['seconds']) for t, n, m_, k_ in runs
                     if m_ == mdl and k_ == k and res[t])
        if not pts:
            continue
        p = fit(*zip(*pts))
        if mdl == 'reebGraph':
            print(f'  reebGraph K = {k:3d}: p = ' + ('-' if p is None else f'{p:.3f}')
                  + f'  ({len(pts)} sizes)' + ('   <- headline (K = 64)' * (k == 64)))
        elif p is not None:
            print(f'  {mdl}{" K = 16" * (mdl == "levelCentroids")}: '
                  f'p = {p:.3f}  ({len(pts)} sizes)')
        label = {'reebGraph': f'reebGraph, K = {k}',
                 'levelCentroids': f'levelCentroids, K = {k}'}
        ax.plot(*zip(*pts), 'o-' if mdl == 'reebGraph' else 's--',
                label=label.get(mdl, mdl))
    # The K cost at fixed size: how much more 16x the levels costs
    for n in sorted({n for _, n, _, _ in runs}):
        s = {k: res[t]['seconds'] for t, n_, mdl, k in runs
             if n_ == n and mdl == 'reebGraph' and res[t]}
        ks = sorted(s)
        line = f'  {n} triangles:'
        if len(ks) > 1:
            line += (f' reebGraph K = {ks[0]} -> {ks[-1]}: '
                     f'{s[ks[-1]]/s[ks[0]]:.2f}x the seconds;')
        if line.endswith(':'):
            continue
        print(line.rstrip(';'))
    ax.set_xscale('log')
    ax.set_yscale('log')
    ax.set_xlabel('triangles')
    reads = sorted({(n, res[t]['read']) for t, n, mdl, k in runs
                    if mdl == 'levelCentroids' and res[t]})
    if reads:
        ax.plot(*zip(*reads), 'k:', label='reading the surface')
    ax.set_ylabel('seconds')
    ax.set_title('Skeleton of a torus on its rim')
    ax.grid(True, which='both', alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f'{d}/skeleton.png', dpi=120)

    print()
    for b in bad:
        print(f'WARNING: {b}')
    for b in notes:
        print(f'note: {b}')
    if not bad:
        print('Check: every reebGraph skeleton has 1 loop and 1 component; '
              'no warnings')
    print(f'\nWrote {d}/skeleton.csv and {d}/skeleton.png')


if __name__ == '__main__':
    if len(sys.argv) == 4 and sys.argv[1] == 'torus':
        torus(int(sys.argv[2]), sys.argv[3])
    elif len(sys.argv) == 3 and sys.argv[1] == 'report':
        report(sys.argv[2])
    else:
        sys.exit(__doc__)
