#!/usr/bin/python3
"""Set the Taylor-Green vortices' velocity on a seeded cloud.

Usage: initTaylorGreen.py CASE [U]

After sphInit: writes CASE/0/lagrangian/sph/U as
    u =  U sin(2 pi x/L) cos(2 pi y/L),  v = -U cos(2 pi x/L) sin(2 pi y/L)
at the particles' positions (L from system/caseParameters; U default 1).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ['SPH_PROJECT_DIR'], 'etc', 'python'))
from foamio import read_positions, foam_value  # noqa: E402


def velocity(x, L, U):
    k = 2*np.pi/L
    u = np.zeros_like(x)
    u[:, 0] = U*np.sin(k*x[:, 0])*np.cos(k*x[:, 1])
    u[:, 1] = -U*np.cos(k*x[:, 0])*np.sin(k*x[:, 1])
    return u


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    case = sys.argv[1]
    U = float(sys.argv[2]) if len(sys.argv) == 3 else 1.0
    L = float(foam_value(os.path.join(case, 'system', 'caseParameters'), 'L')[0])
    d = os.path.join(case, '0', 'lagrangian', 'sph')
    u = velocity(read_positions(os.path.join(d, 'positions')), L, U)
    with open(os.path.join(d, 'U'), 'w') as f:
        f.write('FoamFile\n{\n    version 2.0;\n    format ascii;\n    class vectorField;\n'
                '    location "0/lagrangian/sph";\n    object U;\n}\n\n')
        f.write(f'{len(u)}\n(\n')
        f.writelines(f'({a:.17g} {b:.17g} 0)\n' for a, b, _ in u)
        # OpenFOAM's closing line: sphFoam checks a start time was written whole
        f.write(')\n\n\n// ' + '* '*37 + '//\n')
    print(f'initTaylorGreen: U on {len(u)} particles (L = {L:g}, U = {U:g})')


if __name__ == '__main__':
    main()
