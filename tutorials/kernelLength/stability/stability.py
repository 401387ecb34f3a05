"""The stability study's table and map. Usage: stability.py RUNS

Each run (RUNS/<scene>/<model>-c<CFL>-h<h/dx>-e<epsilon>; <model> is
<solver>_<model> for the implicit pressure solvers) is classified:
  failed    crash or NaN, time step collapsed (minDeltaT), over the time
            limit, particles lost, or energy growth: kinetic energy above
            the column's potential energy M g a (dam break) or above its
            start (sparse scene: free space, viscous, nothing drives it);
  degraded  ran to the end but the density error exceeded 0.2, or the
            sparse scene's groups broke into more than 2 clusters (links
            under 3.5 dx);
  stable    otherwise.
Writes stability.csv and stability.png; prints where each model fails.
"""
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.environ['SPH_PROJECT_DIR'], 'etc', 'python'))
from foamio import time_dirs, read_positions, write_csv  # noqa: E402
from analysis import pop_readme, report  # noqa: E402
from analysis import clusters  # noqa: E402

argv, readme = pop_readme(sys.argv[1:])
runs = argv[0]
G, A, DX_SPARSE = 9.81, 0.146, 0.01
MODELS = ['fixed', 'adaptiveDensity', 'adaptiveGated', 'gradH', 'contourDensity', 'contourDensityH0']
# The implicit solvers' runs: <solver>_<model>
MODELS += [f'{s}_{m}' for s in ('dfsph', 'iisph') for m in MODELS]


def classify(case, scene):
    rc, secs = open(os.path.join(case, 'result')).read().split()
    rc, secs = int(rc) if rc.lstrip('-').isdigit() else 1, float(secs)
    log = open(os.path.join(case, 'log.sphFoam')).read() if os.path.isfile(
        os.path.join(case, 'log.sphFoam')) else ''
    err = [float(e) for e in re.findall(r'max\(rho/rho0-1\) = ([-0-9.eE+naif]+)', log)
           if e not in ('nan', 'inf', '-nan')]
    ke = [float(e) for e in re.findall(r'KE = ([-0-9.eE+naif]+)', log)]
    m = re.search(r'mass = ([0-9.eE+-]+)', log)
    r = dict(maxErr=max(err) if err else float('nan'), seconds=secs, status='stable', reason='')
    if rc == 124:
        r.update(status='failed', reason='over 60 s')
    elif 'not above minDeltaT' in log:
        r.update(status='failed', reason='dt collapse')
    elif rc != 0 or 'nan' in log.lower():
        r.update(status='failed', reason='crash/NaN')
    elif 'particles lost = 0' not in log:
        r.update(status='failed', reason='lost particles')
    elif ke and scene == 'damBreak' and m and max(ke) > float(m.group(1))*G*A:
        r.update(status='failed', reason='energy growth')
    elif ke and scene == 'sparse' and max(ke) > ke[0]*(1 + 1e-6):
        r.update(status='failed', reason='energy growth')
    elif err and max(err) > 0.2:
        r.update(status='degraded', reason='density > 0.2')
    elif scene == 'sparse':
        t, d = time_dirs(case)[-1]
        x = read_positions(os.path.join(d, 'lagrangian', 'sph', 'positions'))[:, :2]
        nc = clusters(x, 3.5*DX_SPARSE)
        if nc > 2:
            r.update(status='degraded', reason=f'{nc} clusters')
    return r


rows = []
for scene in sorted(os.listdir(runs)):
    sd = os.path.join(runs, scene)
    if not os.path.isdir(sd):
        continue
    for name in sorted(os.listdir(sd)):
        case = os.path.join(sd, name)
        if not os.path.isfile(os.path.join(case, 'result')):
            continue
        model, c, h, e = re.match(r'(\w+)-c([\d.]+)-h([\d.]+)-e(.*)$', name).groups()
        r = dict(scene=scene, model=model, CFL=float(c), hByDx=float(h), epsilon=e)
        r.update(classify(case, scene))
        rows.append(r)

cols = ['scene', 'model', 'CFL', 'hByDx', 'epsilon', 'status', 'reason', 'maxErr', 'seconds']
write_csv('stability.csv', rows, cols, 4)

summary = []
for scene in sorted({r['scene'] for r in rows}):
    for model in MODELS:
        fam = [r for r in rows if r['scene'] == scene and r['model'] == model]
        if not fam:
            continue
        bad = [r for r in fam if r['status'] != 'stable']
        where = ', '.join(f"CFL {r['CFL']:g} h/dx {r['hByDx']:g}"
                          + (f" eps {r['epsilon']}" if r['epsilon'] != '-' else '')
                          + f" ({r['reason']})" for r in bad)
        summary.append(dict(scene=scene, model=model, where=where or '-',
                            **{s: sum(r['status'] == s for r in fam) for s in ('stable', 'degraded', 'failed')}))
report(summary, [('scene', 'scene', ''), ('model', 'model', ''), ('stable', 'stable', 'd'),
                 ('degraded', 'degraded', 'd'), ('failed', 'failed', 'd'), ('where', 'where it fails', '')],
       readme, 'stability.py',
       f"Written by `./Allrun` (stability.py) from its {len(rows)} runs: per scene and model, the runs "
       "stable, degraded and failed over the sweep, and where and why each of the others fails:")

# The map: one panel per scene; rows models, columns (CFL, h/dx) then epsilon
colour = {'stable': '#4caf50', 'degraded': '#ff9800', 'failed': '#e53935'}
scenes = sorted({r['scene'] for r in rows})
combos = sorted({(r['CFL'], r['hByDx']) for r in rows if r['epsilon'] == '-'})
epss = sorted({r['epsilon'] for r in rows if r['epsilon'] != '-'}, key=float)
fig, axes = plt.subplots(len(scenes), 1, figsize=(1.0*(len(combos) + len(epss)) + 3, 3.2*len(scenes)),
                         squeeze=False)
for ax, scene in zip(axes[:, 0], scenes):
    models = [m for m in MODELS if any(r['scene'] == scene and r['model'] == m for r in rows)]
    for i, model in enumerate(models):
        for j, key in enumerate(combos + epss):
            if isinstance(key, tuple):
                match = [r for r in rows if r['scene'] == scene and r['model'] == model
                         and (r['CFL'], r['hByDx']) == key and r['epsilon'] == '-']
            else:
                match = [r for r in rows if r['scene'] == scene and r['model'] == model
                         and r['epsilon'] == key]
            if not match:
                continue
            r = match[0]
            ax.add_patch(plt.Rectangle((j, i), 0.95, 0.9, color=colour[r['status']]))
            ax.text(j + 0.47, i + 0.45, r['reason'].replace(' ', '\n') or f"{r['maxErr']:.2f}",
                    ha='center', va='center', fontsize=5.5)
    ax.set_xlim(0, len(combos) + len(epss))
    ax.set_ylim(len(models), 0)
    ax.set_yticks([i + 0.45 for i in range(len(models))])
    ax.set_yticklabels(models, fontsize=8)
    ax.set_xticks([j + 0.47 for j in range(len(combos) + len(epss))])
    ax.set_xticklabels([f'CFL {c:g}\nh/dx {h:g}' for c, h in combos]
                       + [f'eps {e}\n(CFL 0.4,\nh/dx 1.3)' for e in epss], fontsize=6)
    ax.set_title(f'{scene}: stable (green, max density error), degraded (orange), failed (red)',
                 fontsize=9)
fig.tight_layout()
fig.savefig('stability.png', dpi=120)
print('\nWrote stability.csv, stability.png')
