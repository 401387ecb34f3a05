#!/usr/bin/python3
"""Skeletons of one shape side by side: skeleton.png in the case.

Usage: plotSkeleton.py [CASE] [NAME ...]

NAMEs are skeletons of CASE/system/skeletonDict (default: all of its
entries, in order) whose postProcessing/skeleton/0/NAME_graph.vtk and
NAME_contours.vtk skeletonExtract wrote. One panel per skeleton, all
projected onto the x-z plane (the shape lies in it; z is the level
direction): the STL's triangles as a light grey silhouette, the level
contours (reebGraph and levelCentroids only) as thin lines, the edges, and
the nodes coloured by type. The counts in the titles come from the graph
itself: loops = edges - nodes + connected components.
"""
import os
import re
import struct
import subprocess
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.lines import Line2D

PROJECT = os.environ.get('SPH_PROJECT_DIR', os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..'))
sys.path.insert(0, os.path.join(PROJECT, 'etc', 'python'))
from analysis import components  # noqa: E402
from foamio import foam_value, foam_keywords  # noqa: E402

# skeleton::nodeType numbering in the VTK 'type' scalar
TYPES = {0: ('end', 'tab:red'), 1: ('regular', 'tab:blue'),
         2: ('split', 'tab:green'), 3: ('merge', 'tab:purple')}


def read_vtk(path):
    """Legacy ASCII POLYDATA: points (n x 3), lines (list of index arrays),
    point and cell data (name -> array)."""
    with open(path) as f:
        tok = f.read().split()
    i = tok.index('POINTS')
    n = int(tok[i + 1])
    pts = np.array(tok[i + 3:i + 3 + 3*n], float).reshape(n, 3)
    lines = []
    if 'LINES' in tok:
        j = tok.index('LINES')
        nl, size = int(tok[j + 1]), int(tok[j + 2])
        conn = np.array(tok[j + 3:j + 3 + size], int)
        k = 0
        for _ in range(nl):
            lines.append(conn[k + 1:k + 1 + conn[k]])
            k += conn[k] + 1
    data, cnt = {}, 0
    for j, t in enumerate(tok):
        if t in ('POINT_DATA', 'CELL_DATA'):
            cnt = int(tok[j + 1])
        elif t == 'SCALARS':   # SCALARS name type 1 LOOKUP_TABLE default values
            data[tok[j + 1]] = np.array(tok[j + 6:j + 6 + cnt], float)
    return pts, lines, data


def read_stl(path):
    """Triangles (n x 3 x 3) of an ASCII or binary STL."""
    with open(path, 'rb') as f:
        raw = f.read()
    if len(raw) >= 84:
        n = struct.unpack('<I', raw[80:84])[0]
        if len(raw) == 84 + 50*n:   # binary: the size matches the count
            rec = np.frombuffer(raw[84:], np.dtype(
                [('n', '<f4', 3), ('v', '<f4', (3, 3)), ('a', '<u2')]))
            return rec['v'].astype(float)
    v = re.findall(rb'vertex\s+(\S+)\s+(\S+)\s+(\S+)', raw)
    return np.array(v, float).reshape(-1, 3, 3)


def skeleton_entries(case):
    """(name, surface file) of each skeletonDict entry with a surface, in
    order, read by OpenFOAM's parser (foamDictionary)."""
    path = os.path.join(case, 'system', 'skeletonDict')
    out = []
    for name in foam_keywords(path):
        try:
            sub = foam_keywords(path, name)
        except subprocess.CalledProcessError:
            continue                    # not a sub-dictionary
        if 'surface' in sub:
            out.append((name, foam_value(path, f'{name}/surface')[0].strip('"')))
    return out


def panel(ax, case, name, tris):
    out = os.path.join(case, 'postProcessing', 'skeleton', '0')
    nodes, edges, data = read_vtk(os.path.join(out, name + '_graph.vtk'))
    cpts, loops, _ = read_vtk(os.path.join(out, name + '_contours.vtk'))
    edges = [e for e in edges if len(e) == 2]

    # Silhouette: every triangle filled, edge-coloured so no seams show
    ax.add_collection(PolyCollection(tris[:, :, [0, 2]], facecolor='0.88',
                                     edgecolor='0.88', linewidth=0.3))
    if loops:
        ax.add_collection(LineCollection(
            [cpts[np.append(l, l[0])][:, [0, 2]] for l in loops],
            colors='0.55', linewidths=0.6))
    ax.add_collection(LineCollection([nodes[e][:, [0, 2]] for e in edges],
                                     colors='k', linewidths=1.4, zorder=3))
    kind = data['type'].astype(int)
    # Regular nodes small, the topologically interesting ones large on top
    for t, (label, colour) in TYPES.items():
        s = kind == t
        ax.scatter(nodes[s, 0], nodes[s, 2], s=14 if t == 1 else 46,
                   c=colour, edgecolors='k', linewidths=0.5, zorder=4 + (t != 1))
    nc = components(len(nodes), edges)
    nl = len(edges) - len(nodes) + nc
    counts = ', '.join(f'{(kind == t).sum()} {TYPES[t][0]}' for t in (0, 2, 3))
    ax.set_title(f'{name}\n{len(nodes)} nodes, {len(edges)} edges, '
                 f'{nl} loop{"s"*(nl != 1)}\n({counts})', fontsize=10)
    ax.set_aspect('equal')
    ax.autoscale_view()
    ax.set_xlabel('x')
    ax.grid(True, alpha=0.25)


def main(case='.', *names):
    entries = skeleton_entries(case)
    if names:
        entries = [e for e in entries if e[0] in names]
    if not entries:
        sys.exit(f'plotSkeleton: no skeletons with a surface in {case}/system/skeletonDict')
    surfaces = {s: read_stl(os.path.join(case, 'constant', 'triSurface', s))
                for s in {e[1] for e in entries}}
    fig, axes = plt.subplots(1, len(entries), figsize=(0.5 + 4*len(entries), 6),
                             sharex=True, sharey=True, squeeze=False)
    for ax, (name, surf) in zip(axes[0], entries):
        panel(ax, case, name, surfaces[surf])
    axes[0][0].set_ylabel('z  (level direction)')
    handles = [Line2D([], [], ls='', marker='o', ms=8 if t != 1 else 5, mfc=c,
                      mec='k', label=l) for t, (l, c) in TYPES.items()]
    handles += [Line2D([], [], color='k', lw=1.4, label='edge'),
                Line2D([], [], color='0.55', lw=0.6, label='level contour')]
    fig.legend(handles=handles, loc='lower center', ncol=len(handles),
               frameon=False, bbox_to_anchor=(0.5, 0.005))
    shapes = ', '.join(sorted(s.rsplit('.', 1)[0] for s in surfaces))
    fig.suptitle(f'Skeletons of {shapes} (projection onto the x-z plane)',
                 y=0.985)
    # Room for the three-line panel titles above and the legend below
    fig.subplots_adjust(left=0.06, right=0.99, top=0.82, bottom=0.14,
                        wspace=0.06)
    png = os.path.join(case, 'skeleton.png')
    fig.savefig(png, dpi=120)
    print(f'plotSkeleton: wrote {png}')


if __name__ == '__main__':
    if any(a in ('-h', '--help') for a in sys.argv[1:]):
        sys.exit(__doc__)
    main(*sys.argv[1:])
