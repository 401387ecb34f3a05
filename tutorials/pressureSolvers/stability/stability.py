"""The pressure solvers' stability map. Usage: stability.py RUNS [--readme README.md]

Each run (RUNS/<solver>-<correction>-a<N>-cfl<CFL>, made by runOne) is
bounded when it ran to t = 0.3 s with no particle lost, its peak
compression (the regime function's) below 5 % (incompressible solvers)
or 15 % (wcsph), and its surge front kept: the aligned RMS against Martin
& Moyce (etc/python/compareFronts.py) at most 0.1. Otherwise its cause:
capped (the capped-solve stop), diverged (the pressure iteration), step
(the time step collapsed below minDeltaT), time (over runOne's limit),
crash, lost, compressed, front. Writes stability.csv, stability.png (one
panel per solver and correction: resolution against CFL) and, with
--readme, the results section: the map as a table and, per resolution,
the cheapest bounded run of each solver.
"""
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(os.environ['SPH_PROJECT_DIR'], 'etc', 'python'))
from analysis import pop_readme, replace_section  # noqa: E402
from foamio import write_csv  # noqa: E402
import compareFronts as cf  # noqa: E402

argv, readme = pop_readme(sys.argv[1:])
runs = argv[0]
NAME = re.compile(r'^(?P<solver>.+)-(?P<corr>none|bonetLok)-a(?P<N>\d+)-cfl(?P<cfl>[0-9.]+)$')
END_TIME = 0.3
exp = cf.read_experiment()[cf.PRIMARY]
L, tmax = cf.TANKS['tank4a']


def classify(case, solver):
    log = open(os.path.join(case, 'log.sphFoam')).read() if os.path.isfile(
        os.path.join(case, 'log.sphFoam')) else ''
    rc = int(open(os.path.join(case, 'exitCode')).read()) if os.path.isfile(
        os.path.join(case, 'exitCode')) else 1
    secs = float(open(os.path.join(case, 'wallTime')).read()) if os.path.isfile(
        os.path.join(case, 'wallTime')) else float('nan')
    m = re.search(r'max compression ([0-9.eE+-]+) %', log)
    peak = float(m.group(1)) if m else float('nan')
    m = re.search(r'particles lost = (\d+)', log)
    lost = int(m.group(1)) if m else 0
    aligned = float('nan')
    if os.path.isfile(os.path.join(case, 'front.csv')):
        T, Z = cf.read_front(case)
        if len(T) > 2:
            _, aligned, _ = cf.rms_errors(T, Z, exp[0], exp[1], L - 0.1, tmax)
    limit = 15 if solver.startswith('wcsph') else 5
    if rc == 124:
        cause = 'time'
    elif 'reached maxIterations' in log:
        cause = 'capped'
    elif 'diverged' in log:
        cause = 'diverged'
    elif 'minDeltaT' in log and 'FATAL' in log:
        cause = 'step'
    elif rc != 0 or '\nEnd' not in log:
        cause = 'crash'
    elif lost:
        cause = 'lost'
    elif not peak < limit:
        cause = 'compressed'
    elif not aligned <= 0.1:
        cause = 'front'
    else:
        cause = 'bounded'
    return dict(peak=peak, aligned=aligned, wall_s=secs, lost=lost, cause=cause)


rows = []
for name in sorted(os.listdir(runs)):
    m = NAME.match(name)
    if not m:
        continue
    r = dict(solver=m['solver'], correction=m['corr'], N=int(m['N']), CFL=float(m['cfl']))
    r.update(classify(os.path.join(runs, name), r['solver']))
    rows.append(r)
if not rows:
    sys.exit(f'{runs}: no runs')
cols = ['solver', 'correction', 'N', 'CFL', 'cause', 'peak', 'aligned', 'wall_s', 'lost']
write_csv('stability.csv', rows, cols)

solvers = list(dict.fromkeys(r['solver'] for r in rows))
corrs = list(dict.fromkeys(r['correction'] for r in rows))
Ns = sorted({r['N'] for r in rows})
cfls = sorted({r['CFL'] for r in rows})
at = {(r['solver'], r['correction'], r['N'], r['CFL']): r for r in rows}

# The map: a panel per solver and correction, resolution against CFL
fig, axes = plt.subplots(len(corrs), len(solvers), figsize=(2.3 * len(solvers), 2.4 * len(corrs)),
                         squeeze=False, sharex=True, sharey=True)
for a, k in enumerate(corrs):
    for b, s in enumerate(solvers):
        ax = axes[a][b]
        for i, N in enumerate(Ns):
            for j, c in enumerate(cfls):
                r = at.get((s, k, N, c))
                if not r:
                    continue
                ok = r['cause'] == 'bounded'
                ax.scatter(j, i, s=260, marker='o' if ok else 'X',
                           color='tab:green' if ok else 'tab:red')
                label = f"{r['peak']:.1f}%" if ok else r['cause']
                if r['cause'] == 'compressed':
                    label += f"\n{r['peak']:.0f}%"
                ax.annotate(label, (j, i), fontsize=6,
                            ha='center', va='center', xytext=(0, -13), textcoords='offset points')
        ax.set_title(f'{s}\n{k}', fontsize=8)
        ax.set_xticks(range(len(cfls)), [f'{c:g}' for c in cfls], fontsize=7)
        ax.set_yticks(range(len(Ns)), [f'a/{N}' for N in Ns], fontsize=7)
        ax.set_xlim(-0.6, len(cfls) - 0.4)
        ax.set_ylim(-0.7, len(Ns) - 0.4)
        if a == len(corrs) - 1:
            ax.set_xlabel('CFL', fontsize=8)
fig.suptitle('4a dam break to t = 0.3 s: bounded (peak compression) or the cause of failure', fontsize=9)
fig.tight_layout()
fig.savefig('stability.png', dpi=110)
print('  -> stability.csv, stability.png')


def cell(r):
    if not r:
        return ''
    if r['cause'] == 'bounded':
        return f"{r['peak']:.1f} %, {r['aligned']:.3f}"
    if r['cause'] == 'compressed':
        return f"**compressed** {r['peak']:.1f} %"
    return f"**{r['cause']}**"


lines = ['| solver | correction | N | ' + ' | '.join(f'CFL {c:g}' for c in cfls) + ' |',
         '|---|---|---|' + '---|' * len(cfls)]
for s in solvers:
    for k in corrs:
        for N in Ns:
            lines.append(f'| {s} | {k} | {N} | ' + ' | '.join(cell(at.get((s, k, N, c))) for c in cfls)
                         + ' |')
table = '\n'.join(lines)
print(table)

# What to pick: per resolution, each solver's cheapest bounded run
pick = ['| N | solver | correction | CFL | wall s | peak compression | aligned RMS |',
        '|---|---|---|---|---|---|---|']
for N in Ns:
    best = []
    for s in solvers:
        ok = [r for r in rows if r['solver'] == s and r['N'] == N and r['cause'] == 'bounded']
        if ok:
            best.append(min(ok, key=lambda r: r['wall_s']))
    for r in sorted(best, key=lambda r: r['wall_s']):
        pick.append(f"| {N} | {r['solver']} | {r['correction']} | {r['CFL']:g} | {r['wall_s']:.1f} | "
                    f"{r['peak']:.1f} % | {r['aligned']:.3f} |")
# What to pick, from the map: per resolution the cheapest bounded run, the
# least compressed and the closest front
advice = []
for N in Ns:
    ok = [r for r in rows if r['N'] == N and r['cause'] == 'bounded']
    if not ok:
        advice.append(f'- a/{N}: no run bounded.')
        continue
    name = lambda r: (f"{r['solver']}" + (' + bonetLok' if r['correction'] != 'none' else '')
                      + f" at CFL {r['CFL']:g}")
    fast = min(ok, key=lambda r: r['wall_s'])
    tight = min(ok, key=lambda r: r['peak'])
    front = min(ok, key=lambda r: r['aligned'])
    advice.append(f"- a/{N}: quickest {name(fast)} ({fast['wall_s']:.1f} s, {fast['peak']:.1f} %); "
                  f"least compressed {name(tight)} ({tight['peak']:.1f} %, {tight['wall_s']:.1f} s); "
                  f"closest front {name(front)} (aligned RMS {front['aligned']:.3f}).")
failed = [r for r in rows if r['cause'] != 'bounded']
causes = {}
for r in failed:
    causes[r['cause']] = causes.get(r['cause'], 0) + 1
intro = (f'Written by `./Allrun` (stability.py) from its {len(rows)} runs, {len(rows) - len(failed)} bounded; '
         'the failures by cause: ' + (', '.join(f'{k} {v}' for k, v in sorted(causes.items())) or 'none')
         + '. A bounded cell gives the peak compression and the aligned RMS of the front; '
         'a failed one its cause.')
if readme:
    replace_section(readme, 'results', intro + '\n\n![map](images/stability.png)\n\n' + table
                    + '\n\nThe cheapest bounded run of each solver at each resolution (one thread; '
                    'wall seconds of this map, two runs at a time):\n\n' + '\n'.join(pick)
                    + '\n\nWhat to pick, from these runs:\n\n' + '\n'.join(advice),
                    'stability.py')
    print(f'  -> {readme}')
