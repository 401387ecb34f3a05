"""Errors of the SPH density estimates of gaussianBlobs' runs against the
true sampling density, and the charts. Usage: kernelLength.py RUNS_DIR

The true density of N unit-mass particles drawn from Gaussians (2D) is
  rho(x) = sum_b n_b/(2 pi sigma_b^2) exp(-|x - c_b|^2/(2 sigma_b^2)),
read from each run's system/sphInitDict. Errors at the particles:
  L1 = mean|rho_sph - rho|/mean(rho),  L2 = rms(rho_sph - rho)/rms(rho),
overall and in the sparse tail (rho below 10 % of its peak there).
"""
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.environ['SPH_PROJECT_DIR'], 'etc', 'python'))
from foamio import read_positions, read_cloud_field, write_csv, foam_value, foam_keywords  # noqa: E402
from analysis import pop_readme, report  # noqa: E402

argv, readme = pop_readme(sys.argv[1:])
runs = argv[0]


def blobs(case):
    """(cx, cy, sigma, n, mass) of every gaussian region of sphInitDict, read
    by OpenFOAM's parser (foamDictionary); any other region is an error, or
    the 'true' density would be wrong."""
    path = os.path.join(case, 'system', 'sphInitDict')
    found = []
    for name in foam_keywords(path, 'regions'):
        entry = f'regions/{name}'
        if foam_value(path, entry + '/type') != ['gaussian']:
            sys.exit(f'{case}: region {name} of sphInitDict is not gaussian')
        centre = [float(v) for v in ' '.join(foam_value(path, entry + '/centre')).strip('()').split()]
        found.append((centre[0], centre[1],
                      *(float(foam_value(path, f'{entry}/{k}')[0]) for k in ('sigma', 'n', 'mass'))))
    if not found:
        sys.exit(f'{case}: no gaussian region in sphInitDict')
    return found


def true_density(x, bl):
    rho = np.zeros(len(x))
    for cx, cy, s, n, m in bl:
        r2 = (x[:, 0] - cx)**2 + (x[:, 1] - cy)**2
        rho += m*n/(2*np.pi*s*s)*np.exp(-r2/(2*s*s))
    return rho


rows = []
for tset in sorted(os.listdir(runs)):
    for name in sorted(os.listdir(os.path.join(runs, tset))):
        if name == 'shape':
            continue
        case = os.path.join(runs, tset, name)
        d = os.path.join(case, '0', 'lagrangian', 'sph')
        x = read_positions(os.path.join(d, 'positions'))
        rho = read_cloud_field(os.path.join(d, 'rho'))
        h = read_cloud_field(os.path.join(d, 'h'))
        log = open(os.path.join(case, 'log.sphDensity')).read()
        secs = float(re.search(r'particles: ([\d.e+-]+) s', log).group(1))
        exact = true_density(x, blobs(case))
        tail = exact < 0.1*exact.max()
        err = rho - exact

        def l1(mask):
            return np.abs(err[mask]).mean()/exact[mask].mean()

        def l2(mask):
            return np.sqrt((err[mask]**2).mean()/(exact[mask]**2).mean())

        every = np.ones(len(x), bool)
        model, par = name.split('-')
        rows.append(dict(set=tset, model=model, param=par[1:] if model == 'fixed' else par[1:],
                         name=name, n=len(x), nTail=int(tail.sum()), seconds=secs,
                         L1=l1(every), L2=l2(every), tailL1=l1(tail), tailL2=l2(tail),
                         hMin=h.min(), hMax=h.max(), x=x, h=h))

rows.sort(key=lambda r: (r['set'], r['model'], float(r['param'])))

# Model families: colour and the parameter's label in the charts
MODELS = {'fixed': ('tab:blue', 'h '), 'adaptive': ('tab:red', 'eps '),
          'contourDensity': ('tab:green', 'eps '), 'contour': ('tab:olive', ''),
          'gradH': ('tab:purple', 'eta ')}
cols = ['set', 'model', 'param', 'n', 'nTail', 'seconds', 'L1', 'L2', 'tailL1', 'tailL2', 'hMin', 'hMax']
write_csv('errors.csv', rows, cols)

# Best of each family per set, by tail L1
print()
best = set()
for tset in sorted({r['set'] for r in rows}):
    for model in MODELS:
        fam = [r for r in rows if r['set'] == tset and r['model'] == model]
        if fam:
            best.add(id(min(fam, key=lambda r: r['tailL1'])))
for r in rows:
    r['hRange'] = (f"{r['hMin']:.0f}" if round(r['hMin']) == round(r['hMax'])
                   else f"{r['hMin']:.0f}-{r['hMax']:.0f}")
    r['best'] = 'best tail' if id(r) in best else ''
report(rows, [('set', 'set', ''), ('model', 'model', ''), ('param', 'h, epsilon or eta', ''),
              ('seconds', 'seconds', '.4f'), ('L1', 'L1', '.3f'), ('tailL1', 'tail L1', '.3f'),
              ('hRange', 'h range', ''), ('best', 'of its family', '')], readme, 'kernelLength.py',
       f"Written by `./Allrun` (kernelLength.py) from its {len(rows)} runs (errors.csv): the relative "
       "L1 error of the SPH density against the true sampling density over all particles and over "
       "the sparse tail (true density below 10 % of the peak), one full evaluation's seconds (the "
       "fastest of 5), the kernel lengths' range, and the best of each family in the tail:")

fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
for ax, key, title in zip(axes, ('L1', 'tailL1'), ('all particles', 'sparse tail (rho < 10 % of peak)')):
    for tset, mark in (('blobs', 'o'), ('lowDensity', 's')):
        for model, (colour, tag) in MODELS.items():
            fam = [r for r in rows if r['set'] == tset and r['model'] == model]
            if not fam:
                continue
            ax.plot([r['seconds'] for r in fam], [r[key] for r in fam], mark + '-',
                    color=colour, alpha=1 if tset == 'blobs' else 0.5,
                    label=f'{model} ({tset})')
            for r in fam:
                if not tag:
                    continue
                ax.annotate(tag + r['param'],
                            (r['seconds'], r[key]), fontsize=6,
                            xytext=(3, 3), textcoords='offset points')
    ax.set_xscale('log')
    ax.set_yscale('log')
    ax.set_xlabel('seconds per density estimate')
    ax.set_ylabel(f'L1 density error, {title}')
    ax.grid(True, which='both', alpha=0.3)
axes[0].legend(fontsize=7)
fig.suptitle('SPH density against the true sampling density: error against time')
fig.tight_layout()
fig.savefig('errorVsTime.png', dpi=120)

# Kernel radii (2h) of the best fixed and best adaptive runs, like the
# seed's Figures 5-4 and 5-6
shown = ('fixed', 'adaptive', 'contourDensity', 'gradH')
fig, axes = plt.subplots(2, len(shown), figsize=(5*len(shown), 10))
for row, tset in enumerate(('blobs', 'lowDensity')):
    for col, model in enumerate(shown):
        fam = [r for r in rows if r['set'] == tset and r['model'] == model]
        ax = axes[row, col]
        if not fam:
            ax.axis('off')
            continue
        b = min(fam, key=lambda r: r['tailL1'])
        for (px, py, _), hh in zip(b['x'], b['h']):
            ax.add_patch(plt.Circle((px, py), 2*hh, fill=False, lw=0.3,
                                    color=MODELS[model][0],
                                    alpha=0.5))
        ax.plot(b['x'][:, 0], b['x'][:, 1], 'k.', ms=1.5)
        ax.set_xlim(0, 500)
        ax.set_ylim(0, 500)
        ax.set_aspect('equal')
        ax.set_title(f"{tset}: {b['name']} (kernel radius 2h), tail L1 {b['tailL1']:.3f}", fontsize=9)
fig.tight_layout()
fig.savefig('radii.png', dpi=110)
print('\nWrote errors.csv, errorVsTime.png, radii.png')
