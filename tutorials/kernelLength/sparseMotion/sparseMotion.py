"""Metrics and chart of sparseMotion's runs. Usage: sparseMotion.py RUNS DX

The particles seeded first (origId below 40) are the dense group, the
other 10 the sparse one. At every write time of every run:
  clusters   connected pieces of the cloud, particles linked within 3.5 dx
             (2 at the start: the groups are 4 dx apart, the sparse one's
             spacing is 3 dx); 1 means the groups have clumped together
  drag       the sparse group's mean x-velocity over the dense group's
             initial 1 m/s (0: it keeps its own motion, 1: dragged along)
  gap        distance between the group centroids
  nbrSparse  mean number of other sparse particles within a sparse
             particle's kernel support (2h): 0 means it is no fluid at all
Prints the final values, writes motion.csv and motion.png.
"""
import os
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.environ['SPH_PROJECT_DIR'], 'etc', 'python'))
from foamio import time_dirs, read_positions, read_cloud_field, write_csv  # noqa: E402
from analysis import clusters, pop_readme, report  # noqa: E402

argv, readme = pop_readme(sys.argv[1:])
runs, dx = argv[0], float(argv[1])
NDENSE, U0, LINK = 40, 1.0, 3.5*dx


rows, final = [], {}
ALL = ('fixedSmall', 'fixedLarge', 'adaptiveDensity', 'adaptiveGated', 'gradH', 'contourDensity', 'contourDensityH0')
models = [m for m in ALL if os.path.isdir(os.path.join(runs, m))]
for model in models:
    series = []
    for t, d in time_dirs(os.path.join(runs, model)):
        c = os.path.join(d, 'lagrangian', 'sph')
        if not os.path.isfile(os.path.join(c, 'positions')):
            continue
        ids = read_cloud_field(os.path.join(c, 'origId')).astype(int)
        order = np.argsort(ids)
        x = read_positions(os.path.join(c, 'positions'))[order][:, :2]
        U = read_cloud_field(os.path.join(c, 'U'))[order][:, :2]
        h = read_cloud_field(os.path.join(c, 'h'))[order]
        dense, sparse = ids[order] < NDENSE, ids[order] >= NDENSE
        xs = x[sparse]
        ds = np.linalg.norm(xs[:, None] - xs[None], axis=2)
        nbr = ((ds < 2*h[sparse][:, None]).sum(axis=1) - 1).mean()
        r = dict(model=model, time=t, clusters=clusters(x, LINK),
                 drag=U[sparse, 0].mean()/U0,
                 gap=np.linalg.norm(x[dense].mean(0) - xs.mean(0)),
                 nbrSparse=nbr, hSparse=h[sparse].mean()/dx, hDense=h[dense].mean()/dx)
        series.append(r)
        rows.append(r)
    final[model] = (series, x, h, dense)

cols = ['model', 'time', 'clusters', 'drag', 'gap', 'nbrSparse', 'hSparse', 'hDense']
write_csv('motion.csv', rows, cols, 5)

summary = []
for model in models:
    s = final[model][0]
    e = s[-1]
    summary.append(dict(model=model, clusters=e['clusters'], drag=e['drag'],
                        maxDrag=max(r['drag'] for r in s), gap=e['gap']/dx, nbrSparse=e['nbrSparse'],
                        hSparse=e['hSparse'], hDense=e['hDense']))
report(summary, [('model', 'model', ''), ('clusters', 'clusters', 'd'), ('drag', 'drag', '.3f'),
                 ('maxDrag', 'max drag', '.3f'), ('gap', 'gap/dx', '.2f'),
                 ('nbrSparse', 'sparse nbrs', '.2f'), ('hSparse', 'h sparse/dx', '.2f'),
                 ('hDense', 'h dense/dx', '.2f')], readme, 'sparseMotion.py',
       f"Written by `./Allrun` (sparseMotion.py) from its runs, at the last write time "
       f"(t = {final[models[0]][0][-1]['time']:g} s): clusters (links < 3.5 dx), the sparse group's "
       "x-velocity over the dense group's 1 m/s (drag; its largest over the run), the gap between "
       "the groups, a sparse particle's neighbours within 2h, and the mean h of each group:")

colours = dict(fixedSmall='tab:cyan', fixedLarge='tab:blue', adaptiveDensity='tab:red',
               adaptiveGated='tab:orange',
               gradH='tab:purple', contourDensity='tab:green', contourDensityH0='tab:olive')
fig = plt.figure(figsize=(17, 8.5))
ncol = max(len(models), 3)
grid = fig.add_gridspec(2, ncol, height_ratios=(1.2, 1))
top = [fig.add_subplot(grid[0, k*ncol//3:(k + 1)*ncol//3]) for k in range(3)]
for model in models:
    s = final[model][0]
    t = [r['time'] for r in s]
    for ax, key in zip(top, ('clusters', 'drag', 'nbrSparse')):
        ax.plot(t, [r[key] for r in s], '-o', ms=2.5, color=colours[model], label=model)
for ax, title in zip(top, ('clusters (links < 3.5 dx)', "sparse group's x-velocity / 1 m/s (drag)",
                           'neighbours of a sparse particle within 2h')):
    ax.set_title(title, fontsize=10)
    ax.set_xlabel('t [s]')
    ax.grid(alpha=0.3)
top[0].legend(fontsize=8)
for k, model in enumerate(models):
    _, x, h, dense = final[model]
    ax = fig.add_subplot(grid[1, k])
    for (px, py), hh, dn in zip(x, h, dense):
        ax.add_patch(plt.Circle((px, py), 2*hh, fill=False, lw=0.4,
                                color=colours[model], alpha=0.35 if dn else 0.9))
    ax.plot(x[dense, 0], x[dense, 1], 'k.', ms=2)
    ax.plot(x[~dense, 0], x[~dense, 1], 'o', ms=3, color=colours[model])
    ax.set_aspect('equal')
    ax.set_xlim(0, 0.5)
    ax.set_ylim(0, 0.35)
    ax.set_title(f'{model} at the end (supports 2h)', fontsize=8)
    ax.tick_params(labelsize=6)
fig.tight_layout()
fig.savefig('motion.png', dpi=110)
print('\nWrote motion.csv, motion.png')
