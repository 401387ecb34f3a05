"""Shared helpers of the tutorials' analysis scripts.

clusters(x, link)            connected pieces of a point set, links < link
solver_seconds(case)         sphFoam's WallTime in case/log.sphFoam
with_cost(rows)              adds costRatio: seconds over the run 'none's
family_colour(name, names)   a run's colour: Blues for force-*, Reds for
                             velocity-* (darker: stronger s), black for none
"""
import os
import re

import numpy as np


def solver_seconds(case):
    """The solver's own WallTime (the time loop) from case/log.sphFoam."""
    log = open(os.path.join(case, 'log.sphFoam')).read()
    return float(re.search(r'WallTime = ([0-9.eE+-]+) s', log).group(1))


def with_cost(rows):
    """Give each row (with 'run', 'seconds') costRatio against run 'none'."""
    base = next(r['seconds'] for r in rows if r['run'] == 'none')
    for r in rows:
        r['costRatio'] = r['seconds']/base
    return rows


def clusters(x, link):
    """Number of connected pieces of the points x, linked when closer than link."""
    n = len(x)
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    for i, j in zip(*np.nonzero(np.triu(d < link, 1))):
        parent[find(i)] = find(j)
    return len({find(i) for i in range(n)})


def family_colour(name, names):
    """Colour of run `name` ('none', '<family>-s<strength>[-coarse]') among names."""
    import matplotlib.pyplot as plt
    if name == 'none':
        return 'k'
    family = name.split('-')[0]
    fam = sorted((n for n in names if n.split('-')[0] == family and 'coarse' not in n),
                 key=lambda n: float(n.split('-s')[1]))
    base = name.replace('-coarse', '')
    k = (fam.index(base) + 1)/(len(fam) + 1) if base in fam else 0.6
    return plt.get_cmap('Blues' if family == 'force' else 'Reds')(0.3 + 0.7*k)
