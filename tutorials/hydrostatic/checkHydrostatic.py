#!/usr/bin/python3
"""Hydrostatic column: pressure against rho0 g (H - y), mass, kinetic energy.

Usage: checkHydrostatic.py CASE [--max-p-error E] [--max-rms-error E]
                               [--max-density-error E] [--max-mean-density-error E]
                               [--max-noise E] [--min-noise E]
                               [--max-probe-error E] [--max-wall-error E]

H is the free surface of the initial column (top particle + dx/2); p(y) is
compared over the particles below the top two layers (where the summation
density is deficient by construction). Errors are relative to rho0 g H:
the profile error is the largest deviation of the mean pressure in
horizontal bins two spacings high (the p(y) curve), the RMS error is over
single particles (it includes the particle noise of WCSPH); the noise is
the particles' RMS about their own least-squares line p(y), whatever its
slope. Exits 1 if a bound given on the command line is exceeded (or, for
a run that must be noisy, the noise is below --min-noise). With `probes` in
the cloud's properties, each probe's last pressure against rho0 g (H - y)
(0 above the surface), probes within 2 dx of the surface left out.
The boundary particles (the cloud sphWalls at the last time) must be the
lattice points, spacing dx, behind the box's walls within the kernel
support 2 h (counted here from the box alone), and their written pressure
(the wall model's, for those with fluid in reach) is compared binned like
the fluid's against rho0 g (H - y).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get('SPH_PROJECT_DIR', os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..')), 'etc', 'python'))
from foamio import time_dirs, read_positions, read_cloud_field, read_probes  # noqa: E402
from analysis import markdown_table, replace_section  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument('case')
ap.add_argument('--max-p-error', type=float)
ap.add_argument('--max-rms-error', type=float)
ap.add_argument('--max-density-error', type=float)
ap.add_argument('--max-mean-density-error', type=float)
ap.add_argument('--max-noise', type=float)
ap.add_argument('--min-noise', type=float)
ap.add_argument('--max-probe-error', type=float)
ap.add_argument('--max-wall-error', type=float)
ap.add_argument('--rho0', type=float, default=1000)
ap.add_argument('--g', type=float, default=9.81)
ap.add_argument('--readme', help='write the measures into this README\'s results section')
args = ap.parse_args()

times = time_dirs(args.case)
cloud = lambda d, f: read_cloud_field(os.path.join(d, 'lagrangian', 'sph', f))
x0 = read_positions(os.path.join(times[0][1], 'lagrangian', 'sph', 'positions'))
m0 = cloud(times[0][1], 'mass')
dx = np.sqrt(m0.mean() / args.rho0)
H = x0[:, 1].max() + dx / 2

t, last = times[-1]
x = read_positions(os.path.join(last, 'lagrangian', 'sph', 'positions'))
p, rho, m, U = (cloud(last, f) for f in ('p', 'rho', 'mass', 'U'))
inner = x[:, 1] < H - 2 * dx
scale = args.rho0 * args.g * H


def hydrostatic(y):
    """rho0 g (H - y), 0 above the surface."""
    return args.rho0 * args.g * np.maximum(H - y, 0)


def profile_error(y, dev, start):
    """The largest |mean deviation| in bins two spacings high from start
    up to the top two layers: the error of the p(y) curve."""
    bins = np.digitize(y, np.arange(start, H - 2 * dx + 1e-12, 2 * dx))
    return max(abs(dev[bins == b].mean()) for b in np.unique(bins))


exact = hydrostatic(x[:, 1])
pErr = np.abs(p - exact)[inner] / scale
rmsErr = np.sqrt(np.mean(pErr**2))
rhoErr = np.abs(rho / args.rho0 - 1)[inner].max()
rhoMean = np.abs(rho / args.rho0 - 1)[inner].mean()
profile = profile_error(x[inner, 1], (p - exact)[inner] / scale, 0)
fit = np.polyfit(x[inner, 1], p[inner], 1)
noise = np.sqrt(np.mean((p[inner] - np.polyval(fit, x[inner, 1]))**2)) / scale
ke = [0.5 * (cloud(d, 'mass') * (cloud(d, 'U')**2).sum(axis=1)).sum() for _, d in times[1:]]

# The boundary particles: where they are, against the lattice band round
# the box (from the mesh's bounds here, not the solver's sampler), and
# their pressure where fluid is in reach
walls = os.path.join(last, 'lagrangian', 'sphWalls')
wallErr = None
if os.path.isfile(os.path.join(walls, 'p')):   # adami2012's layers
    xw = read_positions(os.path.join(walls, 'positions'))
    pw = read_cloud_field(os.path.join(walls, 'p'))
    support = 2 * cloud(times[0][1], 'h').max()
    step = np.diff(np.unique(np.round(x0[:, 0], 12))).min()   # sphInit's lattice spacing
    meshPoints = read_cloud_field(os.path.join(args.case, 'constant', 'polyMesh', 'points'))[:, :2]
    lo, hi = meshPoints.min(0), meshPoints.max(0)
    ij = np.stack(np.meshgrid(*(np.arange(np.floor((a - support) / step), np.ceil((b + support) / step))
                                for a, b in zip(lo, hi)), indexing='ij'), -1).reshape(-1, 2)
    lattice = lo + step / 2 + ij * step
    dBox = np.linalg.norm(np.maximum(np.maximum(lo - lattice, lattice - hi), 0), axis=1)
    band = lattice[(dBox > 0) & (dBox < support)]
    key = lambda a: set(map(tuple, np.round(a[:, :2] / step * 2).astype(int)))
    wallsMatch = len(xw) == len(band) and key(xw) == key(band)
    near = np.array([np.hypot(*(x[:, :2] - w[:2]).T).min() < support for w in xw])
    wsel = near & (xw[:, 1] < H - 2 * dx)
    wallErr = profile_error(xw[wsel, 1], (pw - hydrostatic(xw[:, 1]))[wsel] / scale, xw[:, 1].min())

print(f'hydrostatic: t = {t:g} s, {len(x)} particles (initially {len(x0)}), H = {H:.4f} m')
print(f'  p(y) profile error (bins of 2 dx)     = {profile:.4f}')
print(f'  particle pressure error: RMS {rmsErr:.4f}, max {pErr.max():.4f}  (of rho0 g H)')
print(f'  pressure noise about p(y)\'s own line  = {noise:.4f}  (its slope {-fit[0] / (args.rho0 * args.g):.3f} rho0 g)')
print(f'  max |rho/rho0 - 1| (inner)           = {rhoErr:.5f}')
print(f'  mean |rho/rho0 - 1| (inner)          = {rhoMean:.5f}')
print(f'  mass: initial {m0.sum():.12g}, final {m.sum():.12g}, equal: {m0.sum() == m.sum()}')
if wallErr is not None:
    print(f'  boundary particles: {len(xw)}, the lattice band behind the walls: {len(band)}, same points: {wallsMatch}')
    print(f'  wall pressure p(y) error (bins of 2 dx, {wsel.sum()} with fluid in reach) = {wallErr:.4f}')
print(f'  kinetic energy at write times: ' + ' '.join(f'{k:.3g}' for k in ke))
probeErr = None
if os.path.isdir(os.path.join(args.case, 'postProcessing', 'probes')):
    locs, pt, pv = read_probes(args.case, 'p')
    y = locs[:, 1]
    away = np.abs(y - H) > 2 * dx
    want = hydrostatic(y)
    errs = np.abs(pv[-1] - want) / scale
    probeErr = errs[away].max()
    print(f'  probes at t = {pt[-1]:g} s (of rho0 g H): ' + ', '.join(
        f'y {yy:.3f} {e:.4f}' for yy, e in zip(y[away], errs[away])) + f'; largest {probeErr:.4f}')

try:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(4, 5))
    ax.plot(p / 1000, x[:, 1], '.', ms=3, label='SPH particles')
    y = np.linspace(0, H, 50)
    ax.plot(args.rho0 * args.g * (H - y) / 1000, y, 'k-', label=r'$\rho_0 g (H - y)$')
    ax.set_xlabel('p [kPa]'); ax.set_ylabel('y [m]'); ax.legend()
    ax.set_title(f'hydrostatic column, t = {t:g} s')
    fig.tight_layout(); fig.savefig(os.path.join(args.case, 'hydrostatic.png'), dpi=120)
except ImportError:
    print('  (matplotlib missing: no chart)')

if args.readme:
    measures = [('p(y) profile error (bins of 2 dx) / rho0 g H', f'{profile:.4f}'),
                ('particle pressure error / rho0 g H: RMS, max', f'{rmsErr:.4f}, {pErr.max():.4f}'),
                ("pressure noise about p(y)'s own line / rho0 g H", f'{noise:.4f}'),
                ("slope of p(y)'s line / rho0 g", f'{-fit[0] / (args.rho0 * args.g):.3f}'),
                ('max, mean abs(rho/rho0 - 1) below the top two layers', f'{rhoErr:.5f}, {rhoMean:.5f}'),
                ('boundary particles: p(y) profile error / rho0 g H',
                 'no wall pressure' if wallErr is None else f'{wallErr:.4f}'),
                ('particles at the end (seeded)', f'{len(x)} ({len(x0)})'),
                ('mass at the end equal to the seeded mass', f'{m0.sum() == m.sum()}')]
    replace_section(args.readme, 'results',
                    f'Written by `./Allrun` (checkHydrostatic.py) from its run, at t = {t:g} s '
                    f'(H = {H:.4f} m, {len(x0)} particles):\n\n'
                    + markdown_table([dict(k=k, v=v) for k, v in measures],
                                     [('k', 'measure', ''), ('v', 'value', '')]), 'checkHydrostatic.py')

fail = []
if len(x) != len(x0): fail.append('particles lost')
if args.max_wall_error is not None:
    if wallErr is None:
        fail.append('no boundary particles with pressure written (sphWalls/p)')
    elif not wallsMatch:
        fail.append(f'boundary particles: {len(xw)} written, not the {len(band)} lattice points behind the walls')
    elif wallErr > args.max_wall_error:
        fail.append(f'wall pressure error {wallErr:.4f} > {args.max_wall_error}')
if args.max_p_error is not None and profile > args.max_p_error:
    fail.append(f'profile error {profile:.4f} > {args.max_p_error}')
if args.max_rms_error is not None and rmsErr > args.max_rms_error:
    fail.append(f'RMS pressure error {rmsErr:.4f} > {args.max_rms_error}')
if args.max_density_error is not None and rhoErr > args.max_density_error:
    fail.append(f'density error {rhoErr:.5f} > {args.max_density_error}')
if args.max_mean_density_error is not None and rhoMean > args.max_mean_density_error:
    fail.append(f'mean density error {rhoMean:.5f} > {args.max_mean_density_error}')
if args.max_noise is not None and noise > args.max_noise:
    fail.append(f'pressure noise {noise:.4f} > {args.max_noise}')
if args.min_noise is not None and noise < args.min_noise:
    fail.append(f'pressure noise {noise:.4f} < {args.min_noise} (this run must be noisy)')
if args.max_probe_error is not None and (probeErr is None or probeErr > args.max_probe_error):
    fail.append(f'probe pressure error {probeErr} > {args.max_probe_error}')
if fail:
    print('FAILED: ' + '; '.join(fail))
    sys.exit(1)
