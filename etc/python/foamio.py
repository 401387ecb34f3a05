"""Readers for OpenFOAM case data, shared by the tutorials and tests.

time_dirs(case)               numeric time directories, sorted
read_internal_field(path)     internalField of an ascii vol field
read_positions(path)          (n, 3) particle positions (old format; ascii or binary)
read_cloud_field(path)        an IOField of a cloud (scalars/vectors/labels; ascii or binary)
read_probes(case, field)      postProcessing/probes/*/field, SPH or OpenFOAM's own
foam_value(path, entry)       a dictionary entry's words, through OpenFOAM's foamDictionary
foam_keywords(path, entry)    the keywords of a dictionary or sub-dictionary (foamDictionary)
write_csv(path, rows, cols)   the scripts' result tables
"""
import csv
import os
import re
import subprocess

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


def _binary(path):
    """The file's bytes when its FoamFile header says `format binary;`, else
    None, and the header's class and the label/scalar sizes of its arch."""
    raw = open(path, 'rb').read()
    head = raw[:raw.find(b'}') + 1].decode('ascii', 'replace')
    if not re.search(r'format\s+binary\s*;', head):
        return None, None, (4, 8)
    cls = re.search(r'class\s+([^;]+);', head)
    label = re.search(r'label=(\d+)', head)
    scalar = re.search(r'scalar=(\d+)', head)
    sizes = (int(label.group(1)) // 8 if label else 4, int(scalar.group(1)) // 8 if scalar else 8)
    return raw, cls.group(1).strip() if cls else '', sizes


def _binary_count(raw):
    """The list size after the header and its '(' : (n, index after '(')."""
    m = re.compile(rb'\}\s*(?://[^\n]*\s*)*(\d+)\s*\(').search(raw)
    if not m:
        return 0, None
    return int(m.group(1)), m.end()


def foam_value(path, entry):
    """The words of a dictionary entry (a/b for sub-dictionaries), read by
    OpenFOAM's own parser: foamDictionary -entry ENTRY -value."""
    return subprocess.run(['foamDictionary', path, '-entry', entry, '-value'],
                          capture_output=True, text=True, check=True).stdout.split()


def foam_keywords(path, entry=None):
    """The keywords of the dictionary at path, or of its sub-dictionary
    entry: foamDictionary [-entry ENTRY] -keywords."""
    cmd = ['foamDictionary', path] + (['-entry', entry] if entry else []) + ['-keywords']
    return subprocess.run(cmd, capture_output=True, text=True, check=True).stdout.split()


def read_positions(path):
    """(n, 3) particle positions from an old-format positions file, ascii or
    binary (each particle's position and cell in a raw block of its own)."""
    raw, _, (lsize, ssize) = _binary(path)
    if raw is not None:
        n, i = _binary_count(raw)
        x = np.zeros((n, 3))
        for k in range(n):
            i = raw.index(b'(', i) + 1
            x[k] = np.frombuffer(raw, dtype=f'<f{ssize}', count=3, offset=i)
            i += 3 * ssize + lsize + 1     # the block's position, cell and ')'
        return x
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
    """Values of a cloud IOField: (n,) scalars or labels, or (n, 3)
    vectors; ascii or binary."""
    raw, cls, (lsize, ssize) = _binary(path)
    if raw is not None:
        n, i = _binary_count(raw)
        if n == 0:
            return np.zeros(0)
        if cls.startswith('label'):
            return np.frombuffer(raw, dtype=f'<i{lsize}', count=n, offset=i).astype(float)
        ncomp = 3 if cls.startswith('vector') else 1
        v = np.frombuffer(raw, dtype=f'<f{ssize}', count=n * ncomp, offset=i)
        return v.reshape(n, 3) if ncomp == 3 else v.copy()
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
