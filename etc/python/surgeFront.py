#!/usr/bin/python3
"""Surge front x_front(t) of a dam-break case, at every time directory.

Usage: surgeFront.py CASE_DIR [--code interFoam|sph] [--dx DX]

The front is the furthest fluid from the back wall (x = 0) along the floor
that is still connected to the main body, so stray droplets ahead of it do
not count:
  interFoam  bottom cell row, walk from x = 0 while alpha.water > 0.5; the
             front is where alpha crosses 0.5 (linear between cell centres).
  sph        particles with y < 2 dx, sorted by x, walk from the left until
             the first gap > 3 dx; the front is the last x + dx/2.
Writes CASE_DIR/front.csv (t,x_front).
"""
import argparse
import os
import sys

import numpy as np

# The project's shared readers (etc/python); SPH_PROJECT_DIR comes from etc/bashrc
from foamio import time_dirs, read_internal_field, read_positions  # noqa: E402

def front_interfoam(x, alpha, dx):
    """Front along one row of cells (x sorted): where alpha crosses 0.5."""
    wet = alpha > 0.5
    if not wet[0]:
        return 0.0
    k = np.argmin(wet) if not wet.all() else len(wet)   # first dry cell
    if k == len(wet):           # wet up to the far wall: last cell face
        return x[-1] + dx / 2
    a0, a1 = alpha[k - 1], alpha[k]
    return x[k - 1] + (a0 - 0.5) / (a0 - a1) * (x[k] - x[k - 1])


def interfoam_fronts(case):
    C = read_internal_field(os.path.join(case, '0', 'C'), ncomp=3)
    y0 = C[:, 1].min()
    dy = np.diff(np.unique(np.round(C[:, 1], 9)))[0]
    row = np.where(C[:, 1] < y0 + dy / 2)[0]            # bottom cell row
    row = row[np.argsort(C[row, 0])]
    x = C[row, 0]
    dx = np.diff(x).min() if len(x) > 1 else 2 * x[0]
    out = []
    for t, d in time_dirs(case):
        f = os.path.join(d, 'alpha.water')
        if os.path.exists(f):
            alpha = read_internal_field(f, ncells=len(C))
            out.append((t, front_interfoam(x, alpha[row], dx)))
    return out


def estimate_dx(p, sample=2000):
    """Median nearest-neighbour distance of the particles."""
    rng = np.random.default_rng(0)
    idx = rng.choice(len(p), min(sample, len(p)), replace=False)
    d = np.empty(len(idx))
    for i, j in enumerate(idx):
        r2 = ((p - p[j])**2).sum(axis=1)     # 3D too: a 2D run has one z
        r2[j] = np.inf
        d[i] = np.sqrt(r2.min())
    return float(np.median(d))


def front_sph(p, dx):
    """Front of the floor particles: stop at the first gap > 3 dx."""
    x = np.sort(p[p[:, 1] < 2 * dx, 0])
    if len(x) == 0:
        return np.nan
    gaps = np.where(np.diff(x) > 3 * dx)[0]
    last = x[gaps[0]] if len(gaps) else x[-1]
    return last + dx / 2


def sph_fronts(case, dx=None):
    files = [(t, os.path.join(d, 'lagrangian', 'sph', 'positions'))
             for t, d in time_dirs(case)]
    files = [(t, f) for t, f in files if os.path.exists(f)]
    if not files:
        return [], dx
    if dx is None:              # initial lattice spacing
        dx = estimate_dx(read_positions(files[0][1]))
    return [(t, front_sph(read_positions(f), dx)) for t, f in files], dx


def detect_code(case):
    for _, d in time_dirs(case):
        if os.path.exists(os.path.join(d, 'lagrangian', 'sph', 'positions')):
            return 'sph'
    return 'interFoam'


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('case')
    ap.add_argument('--code', choices=['interFoam', 'sph'],
                    help='default: sph if <time>/lagrangian/sph exists')
    ap.add_argument('--dx', type=float,
                    help='sph particle spacing (default: from the first time)')
    args = ap.parse_args()
    code = args.code or detect_code(args.case)
    if code == 'sph':
        fronts, dx = sph_fronts(args.case, args.dx)
    else:
        if not os.path.exists(os.path.join(args.case, '0', 'C')):
            sys.exit(f'{args.case}: no 0/C; run postProcess -func '
                     'writeCellCentres -time 0')
        fronts, dx = interfoam_fronts(args.case), None
    if not fronts:
        sys.exit(f'{args.case}: no {code} time directories with data')

    out = os.path.join(args.case, 'front.csv')
    with open(out, 'w') as f:
        f.write('t,x_front\n')
        for t, x in fronts:
            f.write(f'{t:.6g},{x:.6g}\n')
    t, x = np.array(fronts).T
    print(f'{args.case} ({code}{f", dx = {dx:.4g} m" if dx else ""}): '
          f'{len(t)} times, t = {t[0]:g}..{t[-1]:g} s, '
          f'x_front = {x[0]:.4g}..{np.nanmax(x):.4g} m -> {out}')


if __name__ == '__main__':
    main()
