"""Metrics and the control-against-realism chart of keyFrameShape.
Usage: keyFrame.py RUNS

Reads each run's postProcessing/targetMetrics/sph.dat (targetMetrics: the
fraction of the fluid inside the frame being approached, its distance to
it, the target's coverage, the density error and kinetic energy at every
written time). Per run (summary.csv): inside fraction and coverage at each
frame time after the first, their means (the control), the peak density
error (the realism), the solver's seconds and particle-steps per second, and their ratios to
none's (costRatio; stepCostRatio: time per particle-step), and the control
model's share of the wall time (controlShare, from the solver's log).
"""
import os
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.environ['SPH_PROJECT_DIR'], 'etc', 'python'))
from foamio import write_csv  # noqa: E402
from analysis import COST_COLUMNS, family_colour, print_table, run_name, solver_timing, tradeoff, with_cost  # noqa: E402

runs = sys.argv[1]
FRAMES = (1.0, 2.0)
names = sorted(n for n in os.listdir(runs)
               if os.path.isfile(os.path.join(runs, n, 'postProcessing', 'targetMetrics', 'sph.dat')))
rows, summary, data = [], [], {}
for name in names:
    d = np.loadtxt(os.path.join(runs, name, 'postProcessing', 'targetMetrics', 'sph.dat'))
    data[name] = d
    for t, f, ins, dist, cov, err, ke in d:
        rows.append(dict(run=name, time=t, frame=int(f), inside=ins, distance=dist,
                         coverage=cov, densityError=err, KE=ke))
    r = dict(run=name, **solver_timing(os.path.join(runs, name)),
             peakDensityError=d[:, 5].max())
    for k, tf in enumerate(FRAMES):
        row = d[np.argmin(np.abs(d[:, 0] - tf))]
        r[f'inside{k + 1}'] = row[2]
        r[f'coverage{k + 1}'] = row[4]
    r['meanInside'] = np.mean([r[f'inside{k + 1}'] for k in range(len(FRAMES))])
    r['meanCoverage'] = np.mean([r[f'coverage{k + 1}'] for k in range(len(FRAMES))])
    summary.append(r)
with_cost(summary)

write_csv('metrics.csv', rows, ['run', 'time', 'frame', 'inside', 'distance', 'coverage',
                                'densityError', 'KE'], 5)
cols = ['run', 'inside1', 'coverage1', 'inside2', 'coverage2', 'meanInside', 'meanCoverage',
        'peakDensityError'] + [k for k, _, _ in COST_COLUMNS]
write_csv('summary.csv', summary, cols, 4)
print_table(summary, [('run', 'run', ''), ('inside1', 'inside bar', '.2f'),
                      ('coverage1', 'cover bar', '.2f'), ('inside2', 'inside ring', '.2f'),
                      ('coverage2', 'cover ring', '.2f'), ('peakDensityError', 'peak rho err', '.4f')]
            + COST_COLUMNS)


fig, ax = plt.subplots(1, 3, figsize=(16, 4.8))
for name, d in data.items():
    style = '--' if name != 'none' and run_name(name)[2] else '-'
    ax[0].plot(d[:, 0], d[:, 2], style, color=family_colour(name, data), label=name)
    ax[1].plot(d[:, 0], d[:, 4], style, color=family_colour(name, data), label=name)
for a, title in zip(ax[:2], ('fraction of the fluid inside the next frame',
                             "coverage of the next frame's volume")):
    for tf in FRAMES:
        a.axvline(tf, color='grey', lw=0.8, ls=':')
    a.set_title(title, fontsize=10)
    a.set_xlabel('t [s] (frames at 1 s: bar, 2 s: ring)')
    a.grid(alpha=0.3)
ax[0].legend(fontsize=7)
tradeoff(ax[2], summary, 'peakDensityError', lambda r: 1 - r['meanInside'],
         'fraction outside the frame at the frame times')
fig.tight_layout()
fig.savefig('keyFrame.png', dpi=110)
print('\nWrote metrics.csv, summary.csv, keyFrame.png')
