"""Control metrics and the control-against-realism chart of the path
tutorials (tutorials/control/pathFollow, helixFollow), in 2D or 3D.
Usage: pathFollow.py RUNS PATH_VTK [START] [--readme FILE]

At every write time of every run (RUNS/<name>):
  pathDistance  mean distance of the fluid particles to the path (the
                skeleton's 400 samples as a polyline)
  inTube        fraction of the fluid within 5 cm of the path
  lag           distance of the fluid's centroid to the control
                particles' centroid (where control wants the fluid)
  densityError  max(rho/rho0 - 1) (compression), KE the kinetic energy
Per run (summary.csv): the time means of lag and pathDistance from the
control's start (START, default 0.1 s), the end values, the peak density error, the
solver's seconds and particle-steps per second (rate), their ratios to
the uncontrolled run's (costRatio, stepCostRatio: time per particle-step)
and the control model's share of the wall time (controlShare, from the
solver's log).
"""
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.environ['SPH_PROJECT_DIR'], 'etc', 'python'))
from foamio import cloud_times, read_positions, read_cloud_field, write_csv  # noqa: E402
from analysis import COST_COLUMNS, family_colour, pop_readme, report, run_name, solver_timing, tradeoff, with_cost  # noqa: E402

argv, readme = pop_readme(sys.argv[1:])
runs, pathVtk = argv[0], argv[1]
START = float(argv[2]) if len(argv) > 2 else 0.1
RHO0, TUBE = 1000.0, 0.05


def vtk_points(path):
    text = open(path).read()
    m = re.search(r'POINTS\s+(\d+)\s+\w+\s', text)
    n = int(m.group(1))
    return np.array(text[m.end():].split()[:3*n], float).reshape(n, 3)


P = vtk_points(pathVtk)
A, B = P[:-1], P[1:]


def distance_to_path(x):
    ab = B - A
    t = np.clip(((x[:, None, :] - A[None]) * ab[None]).sum(-1) / (ab**2).sum(-1)[None], 0, 1)
    q = A[None] + t[..., None]*ab[None]
    return np.linalg.norm(x[:, None, :] - q, axis=2).min(axis=1)


rows, summary, series = [], [], {}
names = sorted(n for n in os.listdir(runs) if os.path.isfile(os.path.join(runs, n, 'log.sphFoam')))
for name in names:
    case = os.path.join(runs, name)
    s = []
    for t, f in cloud_times(case):
        x = read_positions(os.path.join(f, 'positions'))
        U = read_cloud_field(os.path.join(f, 'U'))
        m = read_cloud_field(os.path.join(f, 'mass'))
        rho = read_cloud_field(os.path.join(f, 'rho'))
        c = os.path.join(os.path.dirname(f), 'sphControl', 'positions')
        lag = (np.linalg.norm(x.mean(0) - read_positions(c).mean(0))
               if os.path.isfile(c) else np.nan)
        dist = distance_to_path(x)
        r = dict(run=name, time=t, pathDistance=dist.mean(), inTube=float((dist < TUBE).mean()),
                 lag=lag, densityError=float(max(rho.max()/RHO0 - 1, 0)),
                 KE=float(0.5*(m*(U**2).sum(1)).sum()))
        rows.append(r)
        s.append(r)
    series[name] = s
    after = [r for r in s if r['time'] >= START]
    summary.append(dict(run=name, meanLag=np.nanmean([r['lag'] for r in after]) if name != 'none' else np.nan,
                        meanPathDistance=np.mean([r['pathDistance'] for r in after]),
                        endInTube=s[-1]['inTube'], endPathDistance=s[-1]['pathDistance'],
                        peakDensityError=max(r['densityError'] for r in s), **solver_timing(case)))

with_cost(summary)

write_csv('control.csv', rows, ['run', 'time', 'pathDistance', 'inTube', 'lag', 'densityError', 'KE'], 5)
cols = ['run', 'meanLag', 'meanPathDistance', 'endInTube', 'endPathDistance', 'peakDensityError']
cols += [k for k, _, _ in COST_COLUMNS]
write_csv('summary.csv', summary, cols, 4)
report(summary, [('run', 'run', ''), ('meanLag', 'mean lag', '.3f'),
                 ('meanPathDistance', 'path dist', '.3f'), ('endInTube', 'end in tube', '.2f'),
                 ('peakDensityError', 'peak rho err', '.3f')] + COST_COLUMNS, readme, 'pathFollow.py',
       f"Written by `./Allrun` (etc/python/pathFollow.py) from its runs: the time means from "
       f"t = {START:g} s of the lag of the fluid's centroid behind the control particles' [m] and of "
       f"the fluid's distance to the path [m], the fraction within {TUBE*100:.0f} cm of the path at "
       "the end, the peak density error max(rho/rho0 - 1), and the cost against the run without control:")

fig, ax = plt.subplots(1, 3, figsize=(16, 4.8))
for name, s in series.items():
    style = '--' if name != 'none' and run_name(name)[2] else '-'
    ax[0].plot([r['time'] for r in s], [r['pathDistance'] for r in s], style, color=family_colour(name, series), label=name)
    ax[1].plot([r['time'] for r in s], [r['inTube'] for r in s], style, color=family_colour(name, series), label=name)
ax[0].set_title('mean distance of the fluid to the path [m]', fontsize=10)
ax[1].set_title(f'fraction of the fluid within {TUBE*100:.0f} cm of the path', fontsize=10)
for a in ax[:2]:
    a.set_xlabel('t [s]')
    a.grid(alpha=0.3)
ax[0].legend(fontsize=7)
tradeoff(ax[2], summary, 'peakDensityError', lambda r: r['meanLag'], 'mean lag behind the control [m]')
fig.tight_layout()
fig.savefig('control.png', dpi=110)
print('\nWrote control.csv, summary.csv, control.png')
