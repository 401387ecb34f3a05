#!/usr/bin/python3
"""Compare the cloud foamToVTK wrote for two runs (ascii .vtp, -ascii).

Usage: compareVTK.py REFERENCE.vtp OTHER.vtp

Particles are matched by origId; every point array (but origProcId, the processor decomposePar gave the
particle) must
agree to the precision foamToVTK prints (6 significant digits: relative
2e-6 of the array's largest magnitude). Prints the count and the largest
relative difference per array; exit 1 on a difference or a missing array.
"""
import re
import sys

import numpy as np

ARRAY = re.compile(r"<DataArray[^>]*Name='([^']+)'(?:[^>]*NumberOfComponents='(\d+)')?[^>]*>([^<]*)</DataArray>")


def read(path):
    text = open(path).read()
    arrays = {}
    for name, ncomp, body in ARRAY.findall(text):
        v = np.array(body.split(), float)
        arrays[name] = v.reshape(-1, int(ncomp)) if ncomp else v
    order = np.argsort(arrays['origId'])
    # origProcId is the processor decomposePar gave a particle: bookkeeping
    return {k: v[order] for k, v in arrays.items() if k not in ('TimeValue', 'origProcId')}


a, b = read(sys.argv[1]), read(sys.argv[2])
ok = len(a['origId']) == len(b['origId']) and np.array_equal(a['origId'], b['origId'])
worst = 0.0
for name in sorted(a):
    if name not in b:
        print(f'{name}: missing from {sys.argv[2]}')
        ok = False
        continue
    if not ok:
        break
    scale = max(np.abs(a[name]).max(), np.abs(b[name]).max())
    d = np.abs(a[name] - b[name]).max()/scale if scale > 0 else 0.0
    worst = max(worst, d)
    if d > 2e-6:
        print(f'{name}: relative difference {d:.1e}')
        ok = False
print(f'{len(b["origId"])} of {len(a["origId"])} particles, {len(a)} arrays, largest relative '
      f'difference {worst:.1e} (bound 2e-6: 6 printed digits)')
sys.exit(0 if ok else 1)
