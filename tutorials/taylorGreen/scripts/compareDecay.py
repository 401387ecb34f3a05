#!/usr/bin/python3
"""The Taylor-Green vortex's decay against the exact solution.

Usage: compareDecay.py CASE [CASE ...] [--csv FILE] [--png FILE] [--readme FILE]

At each write of each CASE: max |u| over the particles against
U e^{-8 pi^2 nu t/L^2} (its relative error), and the L1 velocity error,
mean |u - u_exact| over the particles / (U e^{-8 pi^2 nu t/L^2}); the
decay rate fitted to ln max |u| against the exact 8 pi^2 nu/L^2.
--readme rewrites FILE after its '<!-- results -->' line.
"""
import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ['SPH_PROJECT_DIR'], 'etc', 'python'))
from foamio import time_dirs, read_positions, read_cloud_field, foam_value  # noqa: E402
from initTaylorGreen import velocity  # noqa: E402
from analysis import replace_section, threads  # noqa: E402


# A run that wrote no time after the start
NONE = dict(t=0, umax=float('nan'), exact=float('nan'), l1=float('nan'))


def value(case, path, entry):
    """A dictionary entry of the case, through foamDictionary -value."""
    return foam_value(os.path.join(case, path), entry)


def analyse(case):
    L = float(value(case, 'system/caseParameters', 'L')[0])
    nu = float(value(case, 'constant/sphProperties', 'viscosity/nu')[0])
    rate = 8*np.pi**2*nu/L**2
    rows = []
    U0 = None
    for t, d in time_dirs(case):
        x = read_positions(os.path.join(d, 'lagrangian', 'sph', 'positions'))
        U = read_cloud_field(os.path.join(d, 'lagrangian', 'sph', 'U'))
        speed = np.linalg.norm(U[:, :2], axis=1)
        if t == 0:
            U0 = speed.max()
            continue
        scale = U0*np.exp(-rate*t)
        ue = velocity(x, L, scale)
        rows.append(dict(t=t, umax=speed.max()/U0, exact=np.exp(-rate*t),
                         l1=np.mean(np.linalg.norm(U[:, :2] - ue[:, :2], axis=1))/scale))
    t = np.array([r['t'] for r in rows])
    fit = -np.polyfit(t, np.log([r['umax'] for r in rows]), 1)[0] if len(rows) > 1 else np.nan
    wall, failed = None, False
    log = os.path.join(case, 'log.sphFoam')
    if os.path.exists(log):
        text = open(log).read()
        m = re.findall(r'^WallTime = (\S+) s', text, re.M)
        wall = float(m[-1]) if m else None
        failed = 'FOAM FATAL' in text or not m
    n = len(read_positions(os.path.join(time_dirs(case)[0][1], 'lagrangian', 'sph', 'positions')))
    # The code from the case's name (Allrun's cases/<code>-N<N>)
    code = os.path.basename(os.path.normpath(case)).rsplit('-N', 1)[0]
    return dict(case=case, code=code, N=int(round(np.sqrt(n))), rows=rows, rate=rate, fit=fit,
                wall=wall, failed=failed)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('cases', nargs='+')
    ap.add_argument('--csv')
    ap.add_argument('--png')
    ap.add_argument('--readme')
    args = ap.parse_args()
    res = [analyse(c) for c in args.cases]
    for r in res:
        last = r['rows'][-1] if r['rows'] else NONE
        print(f"{r['case']}: N = {r['N']}, decay rate {r['fit']:.4f} against {r['rate']:.4f} "
              f"({100*(r['fit']/r['rate'] - 1):+.2f} %), at t = {last['t']:g} s max|u|/U "
              f"{last['umax']:.4f} against {last['exact']:.4f}, L1 error {last['l1']:.4f}")
    if args.csv:
        with open(args.csv, 'w') as f:
            f.write('case,N,t,umax_over_U,exact,L1\n')
            for r in res:
                for row in r['rows']:
                    f.write(f"{r['case']},{r['N']},{row['t']:g},{row['umax']:.6g},{row['exact']:.6g},{row['l1']:.6g}\n")
    if args.readme:
        lines = [f'Written by `./Allrun` (scripts/compareDecay.py); wall s is sphFoam\'s WallTime on {threads()}:', '',
                 '| code | N x N | wall s | decay rate (exact ' + f"{res[0]['rate']:.4f}" + ') | error | '
                 'max abs(u)/U at the end (exact) | L1 error at the end |',
                 '|---|---|---|---|---|---|---|']
        for r in res:
            last = r['rows'][-1] if r['rows'] else NONE
            wall = f"{r['wall']:.1f}" if r['wall'] is not None else '-'
            if r['failed']:
                lines.append(f"| {r['code']} | {r['N']} | {wall} | failed after t = {last['t']:g} s "
                             f"(unstable: the step fell to minDeltaT) | | | |")
                continue
            lines.append(f"| {r['code']} | {r['N']} | {wall} | {r['fit']:.4f} | {100*(r['fit']/r['rate'] - 1):+.2f} % | "
                         f"{last['umax']:.4f} ({last['exact']:.4f}) | {last['l1']:.4f} |")
        lines += ['', '![decay](images/taylorGreen.png)']
        replace_section(args.readme, 'results', '\n'.join(lines))
    if args.png:
        os.makedirs(os.path.dirname(os.path.abspath(args.png)), exist_ok=True)
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.6))
        tt = np.linspace(0, max((r['rows'][-1]['t'] for r in res if r['rows']), default=1), 100)
        a1.plot(tt, np.exp(-res[0]['rate']*tt), 'k-', lw=1, label='exact')
        for r in res:
            t = [row['t'] for row in r['rows']]
            a1.plot(t, [row['umax'] for row in r['rows']], 'o-', ms=3, label=f"{r['code']} {r['N']}^2")
            a2.plot(t, [row['l1'] for row in r['rows']], 'o-', ms=3, label=f"{r['code']} {r['N']}^2")
        a1.set_yscale('log')
        a1.set_xlabel('t [s]')
        a1.set_ylabel('max |u| / U')
        a2.set_xlabel('t [s]')
        a2.set_ylabel('L1 velocity error / (U e^{-8 pi^2 t/Re})')
        a1.legend(fontsize=7)
        a2.legend(fontsize=7)
        a1.set_title('Taylor-Green, Re 100')
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)


if __name__ == '__main__':
    main()
