"""Readers for OpenFOAM ascii case data, shared by the tutorials and tests.

time_dirs(case)               numeric time directories, sorted
read_internal_field(path)     internalField of a vol field
read_positions(path)          (n, 3) particle positions (old ascii format)
read_cloud_field(path)        an ascii IOField of a cloud (scalars/vectors)
read_probes(case, field)      postProcessing/probes/*/field, SPH or OpenFOAM's own
write_csv(path, rows, cols)   the scripts' result tables
"""
import csv
import os
import re

import numpy as np

FLOAT = r'[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?'


def time_dirs(case):
    """(time, path) of the numeric time directories, in time order."""
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue            # 0.orig, constant, system, VTK, ...
        if os.path.isdir(os.path.join(case, name)):
            out.append((t, os.path.join(case, name)))
    return sorted(out)


def cloud_times(case, cloud='sph'):
    """(time, path of <time>/lagrangian/<cloud>) where the cloud was written."""
    return [(t, os.path.join(d, 'lagrangian', cloud)) for t, d in time_dirs(case)
            if os.path.isfile(os.path.join(d, 'lagrangian', cloud, 'positions'))]


def _list_body(text, start):
    """The '( ... )' list that starts at or after index start, as text."""
    i = text.index('(', start)
    j = text.rindex(')')        # last ')' closes the list (footer is comments)
    return text[i + 1:j]


def read_internal_field(path, ncomp=1, ncells=None):
    """internalField of an ascii volScalarField/volVectorField file.

    Handles 'uniform v', 'nonuniform List<T> N ( ... )' and OpenFOAM's
    compact all-equal form 'List<T> N{v}'.  ncells expands uniform fields.
    """
    with open(path) as f:
        text = f.read()
    k = text.index('internalField')
    head = text[k:k + 200]
    m = re.match(r'internalField\s+uniform\s+\(?\s*([^;]*?)\s*\)?\s*;', head)
    if m:
        v = np.array(m.group(1).split(), float)
        return np.tile(v, (ncells or 1, 1)).squeeze()
    m = re.match(r'internalField\s+nonuniform\s+List<\w+>\s+(\d+)\s*'
                 r'(\{[^}]*\})?', head)
    if not m:
        raise ValueError(f'{path}: cannot parse internalField')
    n = int(m.group(1))
    if m.group(2):              # N{v}: all equal
        v = np.array(m.group(2).strip('{}() ').split(), float)
        return np.tile(v, (n, 1)).squeeze()
    # The boundaryField follows the internal list, so cut at 'boundaryField'
    b = text.index('boundaryField', k)
    body = _list_body(text[:b], k + m.end())
    vals = np.array(body.replace('(', ' ').replace(')', ' ').split(), float)
    if vals.size < n * ncomp:
        raise ValueError(f'{path}: expected {n} values, found {vals.size}')
    return vals[:n * ncomp].reshape(n, ncomp).squeeze()


def read_positions(path):
    """(n, 3) particle positions from an old-format ascii positions file."""
    with open(path) as f:
        text = f.read()
    m = re.search(r'\}\s*(?://[^\n]*\s*)*(\d+)\s*\(', text)  # after FoamFile
    if not m:
        return np.zeros((0, 3))
    n = int(m.group(1))
    body = _list_body(text, m.end() - 1)
    # each line '(x y z) celli': drop the brackets, read 4 numbers per line
    vals = np.array(body.replace('(', ' ').replace(')', ' ').split(), float)
    if vals.size != 4 * n:
        raise ValueError(f'{path}: expected {n} particles, found {vals.size / 4}')
    return vals.reshape(n, 4)[:, :3]


def read_cloud_field(path):
    """Values of an ascii cloud IOField: (n,) scalars or (n, 3) vectors."""
    with open(path) as f:
        text = f.read()
    m = re.search(r'\}\s*(?://[^\n]*\s*)*(\d+)\s*([({])', text)
    if not m:
        return np.zeros(0)
    n = int(m.group(1))
    if m.group(2) == '{':           # N{v}: all equal
        v = np.array(text[m.end():text.index('}', m.end())].strip('() ').split(), float)
        return np.tile(v, (n, 1)).squeeze(axis=1) if v.size == 1 else np.tile(v, (n, 1))
    body = _list_body(text, m.end() - 1)
    vector = body.lstrip().startswith('(')
    vals = np.array(body.replace('(', ' ').replace(')', ' ').split(), float)
    return vals.reshape(n, 3) if vector else vals


def cloud_difference(case_a, case_b, time, cloud='sph'):
    """Particle counts of both cases' clouds at a time and the largest
    differences of position and velocity, particles matched by origId."""
    def load(case):
        d = os.path.join(case, time, 'lagrangian', cloud)
        ids = read_cloud_field(os.path.join(d, 'origId')).astype(int)
        order = np.argsort(ids)
        return (read_positions(os.path.join(d, 'positions'))[order],
                read_cloud_field(os.path.join(d, 'U'))[order], len(ids))
    xa, ua, na = load(case_a)
    xb, ub, nb = load(case_b)
    if na != nb:
        return na, nb, float('inf'), float('inf')
    return na, nb, np.abs(xa - xb).max(), np.abs(ua - ub).max()


def read_probes(case, field, name='probes'):
    """(locations (k, 3), times (n,), values (n, k) or (n, k, 3)) of
    postProcessing/<name>/<start time>/<field> as OpenFOAM's probes and
    sphFoam's cloudProbes write it; the start-time directories (restarts)
    joined in time order, a later one taking over from its start."""
    base = os.path.join(case, 'postProcessing', name)
    locations, times, values = None, [], []
    for _, d in time_dirs(base):
        path = os.path.join(d, field)
        if not os.path.isfile(path):
            continue
        locs, rows = [], []
        for line in open(path):
            if line.startswith('# Probe') and '(' in line:
                locs.append([float(v) for v in re.findall(FLOAT, line.split('(', 1)[1])])
            elif line.strip() and not line.startswith('#'):
                nums = [float(v) for v in re.findall(FLOAT, line)]
                rows.append(nums)
        locations = np.array(locs)
        ncomp = (len(rows[0]) - 1) // len(locs) if rows else 1
        cut = rows[0][0] if rows else None
        while times and cut is not None and times[-1] >= cut:
            times.pop(); values.pop()
        for r in rows:
            if len(r) != 1 + ncomp * len(locs):
                continue            # a line cut short by a kill
            times.append(r[0])
            v = np.array(r[1:])
            values.append(v.reshape(len(locs), ncomp) if ncomp > 1 else v)
    if locations is None:
        raise FileNotFoundError(f'{base}/*/{field}')
    return locations, np.array(times), np.array(values)


def write_csv(path, rows, cols, digits=6):
    """Rows (dicts) as CSV with the given columns, floats to digits figures."""
    with open(path, 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow([f'{r[c]:.{digits}g}' if isinstance(r[c], float) else r[c] for c in cols])
