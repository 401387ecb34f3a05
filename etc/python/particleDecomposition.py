#!/usr/bin/python3
"""Decompose a seeded SPH case so each processor starts with as many
particles as the next (decomposePar balances cells; a dam break's fluid
fills a corner of its mesh, so a cell-balanced split leaves one processor
most of the work).

Usage: particleDecomposition.py CASE N [--direction x|y|z] [--cloud sph]

Cuts the mesh into N slabs along the direction (default: the one the
particles span farthest) at the quantiles of the particles' coordinates,
writes each cell's processor to CASE/constant/cellDecomposition and a
system/decomposeParDict with `method manual` that reads it. Run it after
sphInit, then decomposePar. The cell centres come from OpenFOAM's
`postProcess -func writeCellCentres`.
"""
import argparse
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foamio import read_internal_field, read_positions  # noqa: E402

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{loc}";
    object      {obj};
}}
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('case')
    ap.add_argument('n', type=int)
    ap.add_argument('--direction', choices='xyz')
    ap.add_argument('--cloud', default='sph')
    args = ap.parse_args()
    case = args.case
    x = read_positions(os.path.join(case, '0', 'lagrangian', args.cloud, 'positions'))
    if len(x) == 0:
        sys.exit(f'{case}: no particles at time 0: seed the case with sphInit first')
    subprocess.run(['postProcess', '-case', case, '-func', 'writeCellCentres', '-time', '0'],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    centres = read_internal_field(os.path.join(case, '0', 'C'), ncomp=3)
    for f in ('C', 'Cx', 'Cy', 'Cz'):     # not fields of the case
        path = os.path.join(case, '0', f)
        if os.path.exists(path):
            os.remove(path)
    d = 'xyz'.index(args.direction) if args.direction else int(np.argmax(np.ptp(x, axis=0)))
    cuts = np.quantile(x[:, d], np.arange(1, args.n) / args.n)
    proc = np.searchsorted(cuts, centres[:, d])
    counts = np.bincount(np.searchsorted(cuts, x[:, d]), minlength=args.n)
    with open(os.path.join(case, 'constant', 'cellDecomposition'), 'w') as f:
        f.write(HEADER.format(cls='labelList', loc='constant', obj='cellDecomposition'))
        f.write(f'{len(proc)}\n(\n' + '\n'.join(map(str, proc)) + '\n)\n')
    with open(os.path.join(case, 'system', 'decomposeParDict'), 'w') as f:
        f.write(HEADER.format(cls='dictionary', loc='system', obj='decomposeParDict'))
        f.write(f'numberOfSubdomains {args.n};\nmethod          manual;\n'
                'coeffs\n{\n    dataFile    "cellDecomposition";\n}\n')
    print(f'{case}: {args.n} slabs along {"xyz"[d]}, cuts at {np.round(cuts, 6).tolist()}, '
          f'particles per processor {counts.tolist()}')


if __name__ == '__main__':
    main()
