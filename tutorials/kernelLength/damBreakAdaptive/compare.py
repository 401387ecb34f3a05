"""Dam break with each smoothing-length model: front accuracy, cost, and
the surge's thin tip. Usage: compare.py CASES_DIR (cases/<model>)."""
import os
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
root = os.environ['SPH_PROJECT_DIR']
sys.path.insert(0, os.path.join(root, 'tutorials', 'damBreak', 'scripts'))
sys.path.insert(0, os.path.join(root, 'etc', 'python'))
import compareFronts as cf  # noqa: E402
from foamio import cloud_times, foam_value, read_positions, read_cloud_field, write_csv  # noqa: E402
from analysis import pop_readme, report  # noqa: E402

argv, readme = pop_readme(sys.argv[1:])
cases = argv[0]
eT, eZ = cf.read_experiment()[cf.PRIMARY]
L, tmax = cf.TANKS['tank4a']
rows = []
for model in ('fixed', 'adaptive', 'gated', 'gradH', 'contourDensityH0'):
    case = os.path.join(cases, model)
    if not os.path.isdir(case):
        continue
    T, Z = cf.read_front(case)
    raw, aligned, _ = cf.rms_errors(T, Z, eT, eZ, L - 0.1, tmax)
    # The thin tip: particles within a/4 of the front, at each write
    tip = []
    for t, f in cloud_times(case):
        x = read_positions(os.path.join(f, 'positions'))
        h = read_cloud_field(os.path.join(f, 'h'))
        front = np.interp(t*np.sqrt(2*cf.G/cf.A), T, Z)*cf.A
        inTip = x[:, 0] > front - cf.A/4
        tip.append((t, int(inTip.sum()), float(h[inTip].mean()) if inTip.any() else np.nan))
    tip = np.array(tip)
    rows.append(dict(model=model, wall_s=cf.wall_time(case), raw_rms=raw, aligned_rms=aligned,
                     tip_particles=int(np.median(tip[tip[:, 0] > 0.05, 1])),
                     tip_h=float(np.nanmedian(tip[tip[:, 0] > 0.05, 2])), tip=tip))

cols = ['model', 'wall_s', 'raw_rms', 'aligned_rms', 'tip_particles', 'tip_h']
write_csv('results.csv', rows, cols, 5)
for r in rows:
    r['tip_h_mm'] = 1000*r['tip_h']
N = round(cf.A/float(foam_value(os.path.join(cases, rows[0]['model'], 'system', 'caseParameters'), 'dx')[0])) \
    if rows else 0
report(rows, [('model', 'model', ''), ('wall_s', 'wall s', '.1f'), ('raw_rms', 'raw RMS', '.3f'),
              ('aligned_rms', 'aligned RMS', '.3f'), ('tip_particles', 'tip particles', 'd'),
              ('tip_h_mm', 'tip mean h [mm]', '.3f')], readme, 'compare.py',
       f"Written by `./Allrun` (compare.py) from its runs at a/{N}: the front's RMS error in Z against "
       "Martin & Moyce (raw time origin and aligned), the solver's wall seconds, and the median over "
       "the writes after 0.05 s of the particles within a/4 of the front and their mean h:")

fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for r in rows:
    axes[0].plot(r['tip'][:, 0], r['tip'][:, 1], 'o-', ms=3, label=r['model'])
    axes[1].plot(r['tip'][:, 0], r['tip'][:, 2]*1000, 'o-', ms=3, label=r['model'])
axes[0].set_ylabel("particles within a/4 of the front")
axes[1].set_ylabel('their mean h [mm]')
for ax in axes:
    ax.set_xlabel('t [s]')
    ax.grid(alpha=0.3)
    ax.legend()
fig.suptitle('Dam break: the surge tip under each smoothing-length model')
fig.tight_layout()
fig.savefig('tip.png', dpi=110)
print('Wrote results.csv and tip.png')
