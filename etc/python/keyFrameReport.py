"""Metrics and the control-against-realism chart of a key-frame tutorial
(tutorials/control/keyFrameShape, keyFrame3D).
Usage: keyFrameReport.py RUNS CHART [--readme FILE] TIME=NAME...   (e.g. 1=bar 2=ring)

Reads each run's postProcessing/targetMetrics/sph.dat (targetMetrics: the
fraction of the fluid inside the frame being approached, its distance to
it, the target's coverage, the density error and kinetic energy at every
written time, and inside fraction and coverage of the frame last passed).
Per run (summary.csv), for each frame k after the first: inside fraction
and coverage at its time (insideK, coverageK) and 0.1 s later (insideKlater,
coverageKlater, against the same frame); their means (the control); the
peak and mean compression (the realism); the solver's seconds and
particle-steps per second, and their ratios to none's (costRatio;
stepCostRatio: time per particle-step), and the control model's share of
the wall time (controlShare, from the solver's log). Writes metrics.csv,
summary.csv and CHART (inside fraction and coverage against time per run,
and the trade-off); with --readme, the same table into FILE between its
lines '<!-- results: ... -->' and '<!-- end results -->'.
"""
import os
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.environ['SPH_PROJECT_DIR'], 'etc', 'python'))
from foamio import write_csv  # noqa: E402
from analysis import (COST_COLUMNS, family_colour, markdown_table, print_table, replace_section,  # noqa: E402
                      run_name, solver_timing, tradeoff, with_cost)

args = sys.argv[1:]
readme = None
if '--readme' in args:
    k = args.index('--readme')
    readme = args[k + 1]
    del args[k:k + 2]
runs, chart = args[0], args[1]
FRAMES = tuple(float(a.split('=')[0]) for a in args[2:])
LABELS = tuple(a.split('=')[1] for a in args[2:])
LATER = 0.1
names = sorted(n for n in os.listdir(runs)
               if os.path.isfile(os.path.join(runs, n, 'postProcessing', 'targetMetrics', 'sph.dat')))
rows, summary, data = [], [], {}
for name in names:
    d = np.loadtxt(os.path.join(runs, name, 'postProcessing', 'targetMetrics', 'sph.dat'))
    data[name] = d
    for t, f, ins, dist, cov, err, ke, mean_err, fp, ins_p, cov_p in d:
        rows.append(dict(run=name, time=t, frame=int(f), inside=ins, distance=dist,
                         coverage=cov, densityError=err, KE=ke, meanDensityError=mean_err,
                         passedFrame=int(fp), insidePassed=ins_p, coveragePassed=cov_p))
    r = dict(run=name, **solver_timing(os.path.join(runs, name)),
             peakDensityError=d[:, 5].max(), meanDensityError=d[:, 7].mean())
    for k, tf in enumerate(FRAMES):
        row = d[np.argmin(np.abs(d[:, 0] - tf))]
        r[f'inside{k + 1}'] = row[2]
        r[f'coverage{k + 1}'] = row[4]
        later = d[np.argmin(np.abs(d[:, 0] - tf - LATER))]
        r[f'inside{k + 1}later'] = later[9]
        r[f'coverage{k + 1}later'] = later[10]
    r['meanInside'] = np.mean([r[f'inside{k + 1}'] for k in range(len(FRAMES))])
    r['meanCoverage'] = np.mean([r[f'coverage{k + 1}'] for k in range(len(FRAMES))])
    summary.append(r)
with_cost(summary)

write_csv('metrics.csv', rows, ['run', 'time', 'frame', 'inside', 'distance', 'coverage',
                                'densityError', 'KE', 'meanDensityError', 'passedFrame',
                                'insidePassed', 'coveragePassed'], 5)
frame_cols = [f'{q}{k + 1}{w}' for k in range(len(FRAMES)) for w in ('', 'later')
              for q in ('inside', 'coverage')]
cols = (['run'] + frame_cols + ['meanInside', 'meanCoverage', 'peakDensityError',
                                'meanDensityError'] + [k for k, _, _ in COST_COLUMNS])
write_csv('summary.csv', summary, cols, 4)
table = ([('run', 'run', '')]
         + [(f'{q}{k + 1}{w}', f'{n} {lab}{"+0.1" if w else ""}', '.2f')
            for k, lab in enumerate(LABELS) for w in ('', 'later')
            for q, n in (('inside', 'in'), ('coverage', 'cov'))]
         + [('peakDensityError', 'peak rho err', '.4f'), ('meanDensityError', 'mean', '.4f')]
         + COST_COLUMNS)
print_table(summary, table)
if readme:
    replace_section(readme, 'results', markdown_table(summary, table))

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
    a.set_xlabel('t [s] (frames at ' + ', '.join(f'{t:g} s: {n}' for t, n in zip(FRAMES, LABELS)) + ')')
    a.grid(alpha=0.3)
ax[0].legend(fontsize=7)
tradeoff(ax[2], summary, 'peakDensityError', lambda r: 1 - r['meanInside'],
         'fraction outside the frame at the frame times')
fig.tight_layout()
fig.savefig(chart, dpi=110)
print(f'\nWrote metrics.csv, summary.csv, {chart}')
