#!/usr/bin/python3
"""Stokes' first problem: the slab's velocity along the plate against
u(y, t) = U erf(y / (2 sqrt(nu t))), the plate at rest in the fluid's frame.

Usage: checkStokes.py CASE [--max-error E] [--min-error E]

At each written time after 0: the particles of the slab's middle half
(x within 0.1 m of its centre, which moves at U), binned by height y above
the plate (bins of 2 dx up to 8 sqrt(nu t)), the mean u_x of each bin against
the solution at the bin's mean y; prints the RMS and largest deviation over
the bins, over U. Exits 1 if the RMS at any time exceeds --max-error, or
(a free-slip run, which must not match) stays below --min-error.
"""
import argparse
import os
import sys

import numpy as np
from math import erf

sys.path.insert(0, os.path.join(os.environ['SPH_PROJECT_DIR'], 'etc', 'python'))
from foamio import cloud_times, read_positions, read_cloud_field

U, NU, DX, X0 = 0.05, 1e-3, 0.004, 0.3    # the case's slab: speed, nu, spacing, centre at t = 0

ap = argparse.ArgumentParser()
ap.add_argument('case')
ap.add_argument('--max-error', type=float, default=np.inf)
ap.add_argument('--min-error', type=float, default=-1)
args = ap.parse_args()

worst = []
for t, d in cloud_times(args.case):
    if t <= 0:
        continue
    x = read_positions(os.path.join(d, 'positions'))
    u = read_cloud_field(os.path.join(d, 'U'))[:, 0]
    mid = np.abs(x[:, 0] - (X0 + U * t)) < 0.1
    y, u = x[mid, 1], u[mid]
    delta = np.sqrt(NU * t)
    edges = np.arange(0, 8 * delta + 2 * DX, 2 * DX)
    dev = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        k = (y >= lo) & (y < hi)
        if k.sum() < 5:
            continue
        yc = y[k].mean()
        dev.append((u[k].mean() - U * erf(yc / (2 * delta))) / U)
    dev = np.array(dev)
    rms = np.sqrt(np.mean(dev**2))
    worst.append(rms)
    print(f'stokesPlate: t = {t:g} s, {mid.sum()} particles in {dev.size} bins up to '
          f'{edges[-1]:.3f} m: RMS {rms:.4f}, max {np.abs(dev).max():.4f} (of U)')
if not worst:
    sys.exit('stokesPlate: no written time after 0')
ok = max(worst) <= args.max_error and min(worst) >= args.min_error
print(f'stokesPlate: worst RMS {max(worst):.4f} (bound {args.max_error}), least '
      f'{min(worst):.4f} (bound {args.min_error}): {"ok" if ok else "FAIL"}')
sys.exit(0 if ok else 1)
