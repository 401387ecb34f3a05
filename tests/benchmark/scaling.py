#!/usr/bin/python3
"""Table of tests/benchmark/parallelScaling's runs, and a model of a large run.

Usage: scaling.py DIR CASE...

Reads DIR/CASE/log.<ranks>x<threads>.<repeat> (sphFoam's final summary),
keeps the fastest run of each configuration and prints, per case: wall s,
particle-steps/s, speed-up over 1 rank x 1 thread, the halo (ghosts as a
share of the particles at the last list build), bytes and exchanges per
step; writes DIR/scaling.csv. From the 3D case's measured rate and halo it
then models 10^8 particles in 3D on 16, 64 and 256 ranks (cube subdomains)
for two networks and prints what limits it.
"""
import csv
import glob
import os
import re
import sys

NUM = r'([0-9.eE+-]+)'

# Commodity networks assumed for the model: MPI latency per message and
# bandwidth per rank
NETWORKS = {'10 GbE (TCP)': (50e-6, 1.25e9), 'InfiniBand HDR100': (1.5e-6, 12.5e9)}


def parse(path):
    text = open(path).read()
    m = re.search(r'Steps = (\d+)\s+particle-steps/s = ' + NUM, text)
    w = re.search(r'WallTime = ' + NUM + ' s', text)
    if not (m and w):
        return None
    row = {'steps': int(m.group(1)), 'rate': float(m.group(2)), 'wall': float(w.group(1))}
    n = re.search(r'N = (\d+)', text)
    row['particles'] = int(n.group(1)) if n else 0
    p = re.search(r'halo (\d+) ghosts \(' + NUM + r' % .*?, ' + NUM + r' bytes sent per step in '
                  + NUM + ' exchanges', text)
    if p:
        row.update(ghosts=int(p.group(1)), halo=float(p.group(2)), bytes=float(p.group(3)),
                   exchanges=float(p.group(4)))
    return row


def main():
    d, cases = sys.argv[1], sys.argv[2:]
    rows = []
    for case in cases:
        best = {}
        for path in glob.glob(os.path.join(d, case, 'log.*x*.*')):
            config = os.path.basename(path).split('.')[1]
            r = parse(path)
            if r and (config not in best or r['wall'] < best[config]['wall']):
                best[config] = r
        base = best.get('1x1')
        for config in ('1x1', '1x2', '2x1'):
            if config in best:
                r = dict(best[config], case=case, config=config)
                r['speedup'] = base['wall'] / r['wall'] if base else float('nan')
                rows.append(r)
    if not rows:
        print('scaling: no runs found')
        return
    print('| case | particles | ranks x threads | steps | wall s | particle-steps/s | speed-up | '
          'halo % | bytes/step | exchanges/step |')
    print('|---|---|---|---|---|---|---|---|---|---|')
    for r in rows:
        halo = (f"{r['halo']:.1f} | {r['bytes']:.3g} | {r['exchanges']:.1f}"
                if 'halo' in r else '- | - | -')
        print(f"| {r['case']} | {r['particles']} | {r['config']} | {r['steps']} | {r['wall']:.1f} | "
              f"{r['rate']:.3g} | {r['speedup']:.2f} | {halo} |")
    with open(os.path.join(d, 'scaling.csv'), 'w', newline='') as f:
        cols = ['case', 'particles', 'config', 'steps', 'wall', 'rate', 'speedup', 'ghosts',
                'halo', 'bytes', 'exchanges']
        w = csv.DictWriter(f, cols, extrasaction='ignore')
        w.writeheader()
        w.writerows(rows)
    for case in cases:
        by = {r['config']: r for r in rows if r['case'] == case}
        if '1x2' in by and '2x1' in by:
            print(f"{case}: 2 ranks x 1 thread takes {by['2x1']['wall'] / by['1x2']['wall']:.2f}x "
                  f"the wall time of 1 rank x 2 threads (target: within 1.15)")
    model(rows)


def model(rows):
    by = {r['config']: r for r in rows if r['case'] == '3d'}
    if '1x1' not in by or '2x1' not in by or 'ghosts' not in by['2x1']:
        return
    one, two = by['1x1'], by['2x1']
    n = one['particles']
    rate = one['rate']                      # particle-steps/s of one core
    N = round(n ** (1 / 3))                 # the 3D tank: N x 2N x N/2 particles
    layer = N * (N // 2)                    # particles in one horizontal layer
    depth = two['ghosts'] / 2 / layer       # ghost layers each side of a cut
    E = two['exchanges']                    # halo exchanges per step
    per = two['bytes'] / max(E, 1) / max(two['ghosts'], 1)   # bytes per ghost per exchange
    total = 1e8
    print(f'\nModel: 10^8 particles in 3D, cube subdomains, one rank per core at this '
          f'machine\'s measured {rate:.3g} particle-steps/s per core (3D, dfsph); from the 2-rank '
          f'run: {depth:.1f} ghost layers each side, {E:.1f} exchanges and {per:.0f} bytes per ghost '
          f'per exchange per step; each exchange also pays PstreamBuffers\' all-to-all of sizes '
          f'(log2 P latencies) and each step about {E:.0f} global reductions (log2 P latencies).')
    print('| ranks | particles/rank | compute s/step | ghosts/rank | halo MB/rank/step | '
          + ' | '.join(f'comm s/step, {k} | efficiency, {k}' for k in NETWORKS) + ' |')
    print('|---|---|---|---|---|' + '---|---|' * len(NETWORKS))
    for P in (16, 64, 256):
        local = total / P
        s = local ** (1 / 3)
        ghosts = (s + 2 * depth) ** 3 - s ** 3
        compute = local / rate
        halo = ghosts * per * E
        cells = []
        for lat, bw in NETWORKS.values():
            import math
            comm = halo / bw + E * (26 + math.log2(P)) * lat + E * math.log2(P) * lat
            cells.append(f'{comm:.3g} | {compute / (compute + comm):.0%}')
        print(f'| {P} | {local:.3g} | {compute:.3g} | {ghosts:.3g} | {halo / 1e6:.3g} | '
              + ' | '.join(cells) + ' |')


if __name__ == '__main__':
    main()
