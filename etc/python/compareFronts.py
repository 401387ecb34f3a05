#!/usr/bin/python3
"""Compare dam-break surge fronts with Martin & Moyce (1952): accuracy and cost.

Usage: compareFronts.py RUN_DIR [README]

Cases are RUN_DIR/<tank>/<code>-a<N> (tank = tank4a | tank16a, N = cells or
particles per a), each with front.csv (from surgeFront.py) and a log.interFoam
or log.sphFoam giving the wall-clock time.  Per tank it prints a table and
writes results.csv, front.png (Z against T), errorVsTime.png (RMS error
against wall-clock time) and compression.png (the SPH runs' largest
compression max(rho/rho0 - 1) against time, from their logs).  Steps and an
implicit solver's iterations per step come from the solver logs.  With
README, it also writes that markdown file: the tables and the charts.

Dimensionless: T = t sqrt(2g/a), Z = x_front/a.  Errors are RMS in Z at the
experiment's T values:
  raw      simulated time origin as is;
  aligned  simulated time shifted so that Z = 1.44 at T = 1.19: Martin & Moyce
           could not time the release and fixed their origin that way;
  diff     against the finest interFoam case of the same tank (raw time).
In the 4a tank only T <= 3 and simulated Z < L/a - 0.1 count (before the
front reaches the far wall).
"""
import csv
import glob
import os
import re
import sys

import numpy as np

from analysis import replace_section  # noqa: E402

G, A = 9.81, 0.146
TANKS = {'tank4a': (4.0, 3.0), 'tank16a': (16.0, np.inf)}   # L/a, max T
PRIMARY = 'martinMoyce_a2.25in'
T_ALIGN, Z_ALIGN = 1.19, 1.44
HERE = os.path.dirname(os.path.abspath(__file__))
# The dam-break tutorial's experimental data
EXP_CSV = os.path.join(os.environ.get('SPH_PROJECT_DIR', os.path.join(HERE, '..', '..')),
                       'tutorials', 'damBreak', 'data', 'surge_front.csv')


def dimensionless(t, x):
    return np.asarray(t) * np.sqrt(2 * G / A), np.asarray(x) / A


def read_experiment(path=EXP_CSV):
    """{dataset: (T, Z)} from the csv (lines starting with # are comments)."""
    data = {}
    with open(path) as f:
        for row in csv.DictReader(line for line in f if not line.startswith('#')):
            data.setdefault(row['dataset'], []).append((float(row['T']),
                                                        float(row['Z'])))
    return {k: np.array(sorted(v)).T for k, v in data.items()}


def read_front(case):
    t, x = np.loadtxt(os.path.join(case, 'front.csv'), delimiter=',',
                      skiprows=1, ndmin=2).T
    return dimensionless(t, x)


def wall_time(case):
    """Solver wall seconds: the wallTime file runCase writes, else the
    last 'ClockTime = X s' of the solver log, NaN if none."""
    path = os.path.join(case, 'wallTime')
    if os.path.exists(path):
        with open(path) as f:
            return float(f.read())
    for log in ('log.interFoam', 'log.sphFoam'):
        path = os.path.join(case, log)
        if os.path.exists(path):
            with open(path) as f:
                hits = re.findall(r'ClockTime\s*=\s*([\d.eE+-]+)\s*s', f.read())
            if hits:
                return float(hits[-1])
    return np.nan


def solver_log(case):
    """Steps, pressure iterations per step (NaN for WCSPH and interFoam),
    [(t, max compression)], the peak compression over every step [%] and
    the mean density error after the density solves [%] (NaN for WCSPH)
    from the case's solver log."""
    steps, its, comp, peak, mean = np.nan, np.nan, [], np.nan, np.nan
    for log in ('log.sphFoam', 'log.interFoam'):
        path = os.path.join(case, log)
        if not os.path.exists(path):
            continue
        with open(path) as f:
            text = f.read()
        if log == 'log.interFoam':
            steps = len(re.findall(r'^Time = ', text, re.M))
            continue
        m = re.findall(r'^Steps = (\d+)', text, re.M)
        steps = int(m[-1]) if m else np.nan
        m = re.search(r'iterations per step ([\d.eE+-]+) \(density\) \+ ([\d.eE+-]+) \(divergence\)', text)
        if m:
            its = float(m.group(1)) + float(m.group(2))
        else:
            # isph: one Poisson solve per step
            m = re.search(r'Poisson iterations per step ([\d.eE+-]+)', text)
            if m:
                its = float(m.group(1))
        comp = [(float(t), float(e)) for t, e in re.findall(
            r'^Time = (\S+)\s.*max\(rho/rho0-1\) = (\S+)', text, re.M)]
        m = re.search(r'max compression ([\d.eE+-]+) %', text)
        peak = float(m.group(1)) if m else np.nan
        m = re.search(r'mean compression after the density solve: mean ([\d.eE+-]+)', text)
        mean = 100*float(m.group(1)) if m else np.nan
    return steps, its, comp, peak, mean


def time_at(T, Z, z):
    """First time the curve Z(T) reaches z (linear between samples)."""
    k = np.argmax(Z >= z)
    if Z[k] < z or k == 0:
        return np.nan
    return T[k - 1] + (z - Z[k - 1]) / (Z[k] - Z[k - 1]) * (T[k] - T[k - 1])


def rms_at(T, Z, exp_T, exp_Z, zmax, tmax=np.inf):
    """RMS of simulated minus experimental Z at the experiment's T values
    inside the simulated range, T <= tmax and simulated Z < zmax."""
    ok = (exp_T >= T[0]) & (exp_T <= T[-1]) & (exp_T <= tmax)
    zs = np.interp(exp_T[ok], T, Z)
    keep = zs < zmax
    d = zs[keep] - exp_Z[ok][keep]
    return (np.sqrt(np.mean(d**2)) if d.size else np.nan), d.size


def rms_errors(T, Z, exp_T, exp_Z, zmax, tmax=np.inf):
    """(raw RMS, aligned RMS, T shift) of a simulated front against the
    experiment; the shift puts the simulated Z = 1.44 at T = 1.19."""
    raw, _ = rms_at(T, Z, exp_T, exp_Z, zmax, tmax)
    shift = T_ALIGN - time_at(T, Z, Z_ALIGN)
    aligned, _ = rms_at(T + shift, Z, exp_T, exp_Z, zmax, tmax)
    return raw, aligned, shift


def rms_difference(T1, Z1, T2, Z2, sample_T):
    """RMS of Z1 - Z2 at sample_T values inside both curves' T ranges."""
    s = sample_T[(sample_T >= max(T1[0], T2[0])) & (sample_T <= min(T1[-1], T2[-1]))]
    if s.size == 0:
        return np.nan
    return np.sqrt(np.mean((np.interp(s, T1, Z1) - np.interp(s, T2, Z2))**2))


def find_cases(run_dir):
    """{tank: [(code, N, path)]} for RUN_DIR/<tank>/<code>-a<N>/front.csv."""
    found = {}
    for tank in TANKS:
        for path in sorted(glob.glob(os.path.join(run_dir, tank, '*-a*'))):
            m = re.fullmatch(r'(.+)-a(\d+)', os.path.basename(path))
            if not (m and os.path.isdir(path)):
                continue
            if not os.path.exists(os.path.join(path, 'front.csv')):
                print(f'warning: {path}: no front.csv (run surgeFront.py), skipped',
                      file=sys.stderr)
                continue
            found.setdefault(tank, []).append((m.group(1), int(m.group(2)), path))
    return found


def analyse_tank(tank, cases, exp):
    """One result dict per case, sorted by code then N."""
    L, tmax = TANKS[tank]
    eT, eZ = exp[PRIMARY]
    rows = []
    for code, N, path in sorted(cases):
        T, Z = read_front(path)
        raw, aligned, shift = rms_errors(T, Z, eT, eZ, L - 0.1, tmax)
        steps, its, comp, peak, mean = solver_log(path)
        rows.append(dict(tank=tank, code=code, N=N, wall_s=wall_time(path),
                         raw_rms=raw, aligned_rms=aligned, T_shift=shift,
                         steps=steps, iterations=its, compression=comp,
                         peak_compression=peak, mean_density_error=mean,
                         T=T, Z=Z))
    ref = [r for r in rows if r['code'] == 'interFoam']
    ref = max(ref, key=lambda r: r['N']) if ref else None
    for r in rows:
        r['diff_finest_interFoam'] = (rms_difference(r['T'], r['Z'], ref['T'],
                                                     ref['Z'], eT)
                                      if ref else np.nan)
    return rows


COLUMNS = ['tank', 'code', 'N', 'wall_s', 'raw_rms', 'aligned_rms',
           'diff_finest_interFoam', 'T_shift', 'steps', 'iterations',
           'peak_compression', 'mean_density_error']


def write_results(rows, path):
    with open(path, 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([r[c] if isinstance(r[c], (str, int)) else f'{r[c]:.4g}'
                        for c in COLUMNS])


def plot_tank(rows, exp, tank, out_dir):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    for r in rows:
        ax.plot(r['T'], r['Z'], label=f"{r['code']} a/{r['N']}")
    for (name, (T, Z)), mk in zip(sorted(exp.items()), 'osd^v'):
        ax.plot(T, Z, mk, mfc='none' if name != PRIMARY else None,
                color='k', label=name)
    L, tmax = TANKS[tank]
    ax.set(xlabel=r'$T = t\sqrt{2g/a}$', ylabel=r'$Z = x_{front}/a$',
           title=f'Dam-break surge front, {tank} (raw time origin)',
           xlim=(0, max(r['T'][-1] for r in rows)), ylim=(0.8, L + 0.2))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.savefig(os.path.join(out_dir, 'front.png'), dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 5))
    for i, code in enumerate(sorted({r['code'] for r in rows})):
        rs = sorted((r for r in rows if r['code'] == code
                     and np.isfinite(r['wall_s'])), key=lambda r: r['wall_s'])
        if not rs:
            continue
        w = [r['wall_s'] for r in rs]
        c = f'C{i}'
        ax.plot(w, [r['aligned_rms'] for r in rs], 'o-', color=c,
                label=f'{code}, aligned')
        ax.plot(w, [r['raw_rms'] for r in rs], 's--', color=c, mfc='none',
                label=f'{code}, raw')
        for r in rs:
            for key in ('aligned_rms', 'raw_rms'):
                ax.annotate(f"a/{r['N']}", (r['wall_s'], r[key]), fontsize=8,
                            textcoords='offset points', xytext=(4, 4))
    ax.set_xscale('log')
    ax.set(xlabel='wall-clock time [s]', ylabel='RMS error in Z',
           title=f'Speed against accuracy, {tank} (vs {PRIMARY})')
    ax.grid(alpha=0.3, which='both')
    ax.legend(fontsize=8)
    fig.savefig(os.path.join(out_dir, 'errorVsTime.png'), dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    for r in rows:
        if r['compression']:
            t, e = np.array(r['compression']).T
            ax.plot(t, 100 * e, label=f"{r['code']} a/{r['N']}")
    ax.set(xlabel='t [s]', ylabel=r'max($\rho/\rho_0$ - 1) [%]',
           title=f'Largest compression, {tank}')
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.savefig(os.path.join(out_dir, 'compression.png'), dpi=120)
    plt.close(fig)


def findings(tables):
    """What the tables say, as sentences computed from them: the implicit
    solvers against WCSPH at the finest resolution all three ran (steps,
    wall time, fronts, compression), the time shift and aligned errors of
    the codes in the 4a tank, and the no-slip walls against free-slip in
    the long tank. Nothing is said of a comparison the run did not make."""
    out = []
    by = {tank: {(r['code'], r['N']): r for r in rows} for tank, rows in tables}
    t4 = by.get('tank4a', {})
    common = [N for (c, N) in t4 if c == 'sph'
              and ('dfsph', N) in t4 and ('iisph', N) in t4]
    if common:
        N = max(common)
        w = t4[('sph', N)]
        parts = []
        for code in sorted(c for c, n in t4 if n == N and c not in ('sph', 'interFoam')
                           and '+' not in c):
            r = t4[(code, N)]
            parts.append(f"{code} {w['steps']/r['steps']:.1f}x fewer steps and "
                         f"{w['wall_s']/r['wall_s']:.1f}x less wall time, aligned RMS "
                         f"{r['aligned_rms'] - w['aligned_rms']:+.3f}, peak compression "
                         f"{r['peak_compression']:.1f} %")
        out.append(f"- 4a tank at a/{N}, against WCSPH (single runs; tests/benchmark/run alternates them, "
                   f"best of several; peak compression "
                   f"{w['peak_compression']:.1f} %): " + '; '.join(parts) + '.')
    # The study's resolutions (those WCSPH ran); the finer FINE_CODES runs apart
    study = {N for (c, N) in t4 if c == 'sph'}
    sph = [r for (c, N), r in t4.items() if c != 'interFoam' and '+' not in c and N in study]
    ifo = [r for (c, N), r in t4.items() if c == 'interFoam']
    if sph and ifo:
        def rng(rows, k):
            lo, hi = min(r[k] for r in rows), max(r[k] for r in rows)
            return f'{lo:.3f}' if f'{lo:.3f}' == f'{hi:.3f}' else f'{lo:.3f}-{hi:.3f}'
        out.append(f"- 4a tank: the time shift in T that aligns a code with the experiment is "
                   f"{rng(sph, 'T_shift')} (SPH) and {rng(ifo, 'T_shift')} (interFoam); aligned RMS "
                   f"{rng(sph, 'aligned_rms')} (SPH) and {rng(ifo, 'aligned_rms')} (interFoam).")
    fine = sorted(((c, N), r) for (c, N), r in t4.items() if study and N > max(study))
    if fine:
        out.append('- 4a tank, finer than the study (`FINE_CODES`): ' + '; '.join(
            f"{c} a/{N} peak compression {r['peak_compression']:.1f} %, aligned RMS {r['aligned_rms']:.3f}"
            for (c, N), r in fine) + '.')
    t16 = by.get('tank16a', {})
    slip = []
    for (c, N), r in sorted(t16.items()):
        if c.endswith('+noSlip') and (c[:-len('+noSlip')], N) in t16:
            f = t16[(c[:-len('+noSlip')], N)]
            slip.append(f"{f['code']} a/{N} {f['diff_finest_interFoam']:.3f} -> "
                        f"{r['diff_finest_interFoam']:.3f} (aligned {f['aligned_rms']:.3f} -> "
                        f"{r['aligned_rms']:.3f})")
    if slip:
        ref = max((r for (c, N), r in t16.items() if c == 'interFoam'), key=lambda r: r['N'])
        out.append(f"- 16a tank, `slip noSlip` walls against free-slip: RMS difference from "
                   f"interFoam a/{ref['N']} " + ', '.join(slip) +
                   f"; interFoam a/{ref['N']}'s own aligned RMS {ref['aligned_rms']:.3f}.")
    return out


def write_readme(path, run_dir, tables):
    """The tutorial's README: what ran, then per tank the table and charts,
    between '<!-- results -->' and '<!-- end results -->'; the rest of the
    file (the hand-written notes) is kept."""
    import shutil
    images = os.path.join(os.path.dirname(os.path.abspath(path)), 'images')
    os.makedirs(images, exist_ok=True)
    lines = ['Written by `./Allrun` (etc/python/compareFronts.py) from the cases it ran;',
             'rerun it to regenerate. Dimensionless front Z = x/a against',
             'T = t sqrt(2g/a); RMS errors in Z at the experiment\'s times (raw time',
             'origin, aligned so that Z = 1.44 at T = 1.19, and against the finest',
             'interFoam run). `sph` is WCSPH (the default solver), `dfsph`, `iisph` and `isph`',
             'the same case with `pressureSolver { type dfsph; }`, `iisph` or `isph`, `-monotone`',
             'with `iteration monotone` (the pressure only grows within a solve), `+CFL0.2`',
             'with the solver\'s `CFL 0.2` (default 0.4), `+noSlip`',
             'with `slip noSlip` walls. Peak compression: the largest max(rho/rho0 - 1)',
             'over every step; mean density error: the mean compression left after',
             'the density solves, over the run (tolerance 0.05 %). Wall seconds',
             'are the solver\'s own (2 threads), writes included; iterations per step are',
             'the pressure solves\' (DFSPH: density and divergence together; isph: BiCGSTAB\'s).',
             '']
    for tank, rows in tables:
        lines += [f'## {tank}', '',
                  '| code | a/N | wall s | steps | iterations/step | peak compression % | mean density error % | raw RMS | aligned RMS | vs finest interFoam |',
                  '|---|---|---|---|---|---|---|---|---|---|']
        for r in rows:
            def fmt(v, f):
                return format(v, f) if np.isfinite(v) else '-'
            lines.append(f"| {r['code']} | {r['N']} | {r['wall_s']:.1f} | {r['steps']} | "
                         f"{fmt(r['iterations'], '.1f')} | {fmt(r['peak_compression'], '.2f')} | "
                         f"{fmt(r['mean_density_error'], '.3f')} | "
                         f"{r['raw_rms']:.3f} | {r['aligned_rms']:.3f} | {r['diff_finest_interFoam']:.3f} |")
        lines.append('')
        for name, title in (('front', 'front'), ('errorVsTime', 'speed against accuracy'),
                            ('compression', 'compression')):
            shutil.copy(os.path.join(run_dir, tank, name + '.png'),
                        os.path.join(images, f'{tank}-{name}.png'))
            lines.append(f'![{title}](images/{tank}-{name}.png)')
        lines.append('')
    found = findings(tables)
    if found:
        lines += ['## What the tables say', '', 'Computed from the tables above by compareFronts.py:', ''] + found + ['']
    replace_section(path, 'results', '\n'.join(lines), by='compareFronts.py',
                    title='Dam break: SPH (WCSPH, DFSPH, IISPH) and interFoam against Martin & Moyce')


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    run_dir = sys.argv[1]
    tables = []
    found = find_cases(run_dir)
    if not found:
        sys.exit(f'compareFronts: no cases RUN_DIR/{{tank4a,tank16a}}/<code>-a<N> '
                 f'with front.csv under {run_dir}')
    exp = read_experiment()
    print(f"{'tank':8} {'code':10} {'N':>4} {'wall s':>8} {'raw RMS':>8} "
          f"{'aligned':>8} {'diff vs finest interFoam':>25} {'steps':>6} {'its/step':>8}")
    for tank, cases in found.items():
        rows = analyse_tank(tank, cases, exp)
        for r in rows:
            print(f"{tank:8} {r['code']:10} {r['N']:4d} {r['wall_s']:8.1f} "
                  f"{r['raw_rms']:8.3f} {r['aligned_rms']:8.3f} "
                  f"{r['diff_finest_interFoam']:25.3f} {r['steps']:6} {r['iterations']:8.1f}")
        out_dir = os.path.join(run_dir, tank)
        write_results(rows, os.path.join(out_dir, 'results.csv'))
        plot_tank(rows, exp, tank, out_dir)
        tables.append((tank, rows))
        print(f'  -> {out_dir}/results.csv, front.png, errorVsTime.png, compression.png')
    if len(sys.argv) == 3:
        write_readme(sys.argv[2], run_dir, tables)
        print(f'  -> {sys.argv[2]}')


if __name__ == '__main__':
    main()
