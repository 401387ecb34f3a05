#!/usr/bin/python3
"""Plane Poiseuille flow against Morris, Fox & Zhu (1997)'s series solution.

Usage: morris.py CASE [CASE ...] [--csv FILE] [--png FILE] [--readme FILE]

--readme rewrites FILE after its '<!-- results -->' line with the table.

Each CASE is a run of this tutorial: plates at y = 0 and L, periodic in
x, started from rest and driven by the body force F (constant/g). At each
written time the particles' u_x is compared with
    u(y, t) = F/(2 nu) y (L - y)
              - sum_n 4 F L^2/(nu pi^3 (2n+1)^3) sin((2n+1) pi y/L) e^{-(2n+1)^2 pi^2 nu t/L^2}
as the L2 error over the particles relative to the steady centre-line
speed F L^2/(8 nu). L, nu and F are read from the case (foamDictionary).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get('SPH_PROJECT_DIR', os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..')), 'etc', 'python'))
from foamio import time_dirs, read_positions, read_cloud_field, foam_value, foam_keywords  # noqa: E402
from analysis import replace_section, threads  # noqa: E402


def value(case, path, entry):
    """A dictionary entry of the case, through foamDictionary -value."""
    return foam_value(os.path.join(case, path), entry)


def exact(y, t, L, nu, F, terms=200):
    u = F/(2*nu)*y*(L - y)
    for n in range(terms):
        k = 2*n + 1
        u -= 4*F*L**2/(nu*np.pi**3*k**3)*np.sin(k*np.pi*y/L)*np.exp(-k**2*np.pi**2*nu*t/L**2)
    return u


def analyse(case):
    L = float(value(case, 'system/caseParameters', 'L')[0])
    nu = float(value(case, 'constant/sphProperties', 'viscosity/nu')[0])
    F = float(' '.join(value(case, 'constant/g', 'value')).strip('( ').split()[0])
    umax = F*L**2/(8*nu)
    rows = []
    for t, d in time_dirs(case):
        if t == 0:
            continue
        x = read_positions(os.path.join(d, 'lagrangian', 'sph', 'positions'))
        U = read_cloud_field(os.path.join(d, 'lagrangian', 'sph', 'U'))
        ue = exact(x[:, 1], t, L, nu, F)
        rows.append(dict(t=t, l2=np.sqrt(np.mean((U[:, 0] - ue)**2))/umax,
                         y=x[:, 1]/L, u=U[:, 0]/umax, n=len(x)))
    wall = None
    log = os.path.join(case, 'log.sphFoam')
    if os.path.exists(log):
        import re
        m = re.findall(r'^WallTime = (\S+) s', open(log).read(), re.M)
        wall = float(m[-1]) if m else None
    N = int(round(np.sqrt(rows[-1]['n']))) if rows else 0
    hByDx = float(value(case, 'system/sphInitDict', 'hByDx')[0])
    props = os.path.join(case, 'constant', 'sphProperties')
    correction = (value(case, 'constant/sphProperties', 'gradientCorrection/type')[0]
                  if 'gradientCorrection' in foam_keywords(props) else 'none')
    return dict(case=case, L=L, nu=nu, F=F, umax=umax, rows=rows, N=N, wall=wall, hByDx=hByDx,
                correction=correction)


def write_readme(path, results, times):
    """The table under the README's results marker: L2 error per N and t."""
    lines = ['L2 error of u_x over the particles / u_max (steady centre-line speed), '
             f'written by `./Allrun` (scripts/morris.py); wall s is sphFoam\'s WallTime on {threads()}:', '',
             '| gradientCorrection | h/dx | N across | particles | wall s | ' + ' | '.join(f't = {t:g} s' for t in times) + ' |',
             '|---|---|---|---|---|' + '---|'*len(times)]
    for r in results:
        by_t = {round(row['t'], 9): row['l2'] for row in r['rows']}
        cells = [f"{by_t[round(t, 9)]:.4f}" if round(t, 9) in by_t else '-' for t in times]
        wall = f"{r['wall']:.1f}" if r['wall'] is not None else '-'
        lines.append(f"| {r['correction']} | {r['hByDx']:g} | {r['N']} | {r['rows'][-1]['n'] if r['rows'] else 0} | {wall} | " + ' | '.join(cells) + ' |')
    lines += ['', '![profiles](images/poiseuille.png)']
    replace_section(path, 'results', '\n'.join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('cases', nargs='+')
    ap.add_argument('--csv')
    ap.add_argument('--png')
    ap.add_argument('--readme')
    args = ap.parse_args()
    results = [analyse(c) for c in args.cases]
    lines = ['case,particles,t,L2_over_umax']
    for r in results:
        for row in r['rows']:
            print(f"{r['case']}: t = {row['t']:g} s, {row['n']} particles, L2 error / u_max = {row['l2']:.4f}")
            lines.append(f"{r['case']},{row['n']},{row['t']:g},{row['l2']:.6g}")
    if args.csv:
        with open(args.csv, 'w') as f:
            f.write('\n'.join(lines) + '\n')
    times = [0.05, 0.1, 0.2, 0.5, 1.0]
    if args.readme:
        write_readme(args.readme, results, times)
    if args.png:
        os.makedirs(os.path.dirname(os.path.abspath(args.png)), exist_ok=True)
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        r = results[-1]
        y = np.linspace(0, 1, 101)
        shown = [row for row in r['rows'] if any(abs(row['t'] - t) < 1e-9 for t in times)]
        for k, row in enumerate(shown):
            ax.plot(exact(y*r['L'], row['t'], r['L'], r['nu'], r['F'])/r['umax'], y, '-',
                    color=f'C{k}', lw=1)
            ax.plot(row['u'], row['y'], '.', color=f'C{k}', ms=3, label=f"t = {row['t']:g} s")
        ax.set_xlabel('u / u_max (lines: Morris et al. 1997)')
        ax.set_ylabel('y / L')
        ax.set_title(f"Poiseuille flow, N = {r['N']} across, h = {r['hByDx']:g} dx (dots: SPH)")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)
    return results


if __name__ == '__main__':
    main()
