#!/usr/bin/python3
"""Compare a run's cloud with a reference run's at every time both wrote.

Usage: compareClouds.py REFERENCE CASE [--max-dx DX] [--until T] [--label L]
                        [--cloud NAME]

Particles are matched by origId. At every common time the particle counts
and the total masses must be equal (masses to 1e-12 relative); up to time T
(default: every time) the largest position difference must stay below DX.
Prints one line per time and the largest difference; exit 1 on a failure.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ['SPH_PROJECT_DIR'], 'etc', 'python'))
from foamio import time_dirs, read_positions, read_cloud_field  # noqa: E402


def load(case, name, cloud):
    d = os.path.join(case, name, 'lagrangian', cloud)
    ids = read_cloud_field(os.path.join(d, 'origId')).astype(int)
    order = np.argsort(ids)
    return (ids[order], read_positions(os.path.join(d, 'positions'))[order],
            read_cloud_field(os.path.join(d, 'mass'))[order])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('reference')
    ap.add_argument('case')
    ap.add_argument('--max-dx', type=float, default=1e-10)
    ap.add_argument('--until', type=float, default=float('inf'))
    ap.add_argument('--label', default='')
    ap.add_argument('--cloud', default='sph')
    args = ap.parse_args()
    ref = {os.path.basename(d): t for t, d in time_dirs(args.reference)
           if os.path.isdir(os.path.join(d, 'lagrangian', args.cloud))}
    ok, worst, n = True, 0.0, 0
    for t, d in time_dirs(args.case):
        name = os.path.basename(d)
        if name not in ref or not os.path.isdir(os.path.join(d, 'lagrangian', args.cloud)):
            continue
        ia, xa, ma = load(args.reference, name, args.cloud)
        ib, xb, mb = load(args.case, name, args.cloud)
        same = len(ia) == len(ib) and np.array_equal(ia, ib)
        dm = abs(mb.sum() - ma.sum())/ma.sum()
        dx = np.abs(xa - xb).max() if same else float('inf')
        checked = t <= args.until + 1e-12
        bad = not same or dm > 1e-12 or (checked and not dx <= args.max_dx)
        ok = ok and not bad
        if checked:
            worst = max(worst, dx)
        n += 1
        print(f'{args.label} t = {name}: {len(ib)} of {len(ia)} particles, mass difference {dm:.1e}, '
              f'max |dx| {dx:.2e} m{"" if checked else " (not bounded)"}{"  FAIL" if bad else ""}')
    if n == 0:
        print(f'{args.label}: no common times')
        ok = False
    print(f'{args.label}: {n} times compared, largest |dx| up to t = {args.until:g}: {worst:.2e} m '
          f'(bound {args.max_dx:g})')
    sys.exit(0 if ok else 1)


if __name__ == '__main__':
    main()
