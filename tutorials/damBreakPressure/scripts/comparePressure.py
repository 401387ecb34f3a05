#!/usr/bin/python3
"""Wall pressure of the Buchner (2002) dam break: every case's probe record
against the experiment.

Usage: comparePressure.py CASES_DIR [README.md]

CASES_DIR/<code>-H<N>/postProcessing/probes/*/p (the probe on the far wall
at y = 0.2 H) as P = p/(rho g H) against T = t sqrt(g/H). The data's header
says its T is t sqrt(2g/H), but the impact there (T ~ 2.5) is where every
run here meets the wall in t sqrt(g/H) (and the front's shallow-water bound
2 sqrt(gH) puts it no earlier than T = 1.7 in those units; in t sqrt(2g/H)
units the bound is 2.4, which the measured front could not come so near),
so T = t sqrt(g/H) is used and the printout gives each run's first arrival
to show it. Records are smoothed by a centred box of width 0.1 in T (25 ms
at H = 0.6 m): WCSPH's probe carries acoustic spikes many times the signal.
Per run: the impact peak (the smoothed maximum for 2 <= T <= 3.5) and its
time, against the data's 0.691 at T = 2.738; the RMS of the smoothed record
less the data at the data's times, over the whole record (T <= 7.4), and
the raw record's largest value. Writes CASES_DIR/results.csv,
CASES_DIR/pressure.png (P against T, all runs and the experiment),
CASES_DIR/errorVsTime.png, and README.md's table and charts when given.
"""
import os
import re
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get('SPH_PROJECT_DIR', os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..')), 'etc', 'python'))
from foamio import read_probes, write_csv  # noqa: E402
from analysis import replace_section  # noqa: E402

H, G, RHO = 0.6, 9.81, 1000.0
WIDTH = 0.1                     # smoothing box in T
IMPACT = (2.0, 3.5)             # window of the first impact in T
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'data',
                    'buchner2002_wall_pressure.csv')


def read_data():
    rows = [line.strip().split(',') for line in open(DATA) if line[:1].isdigit()]
    d = np.array(rows, float)
    return d[np.argsort(d[:, 0])]


def smooth(T, P):
    """Centred box mean of width WIDTH (cumulative sums: O(n))."""
    c = np.concatenate([[0], np.cumsum(P)])
    lo = np.searchsorted(T, T - WIDTH / 2)
    hi = np.searchsorted(T, T + WIDTH / 2, side='right')
    return (c[hi] - c[lo]) / np.maximum(hi - lo, 1)


def analyse(case, data):
    _, t, v = read_probes(case, 'p')
    T, P = t * np.sqrt(G / H), v[:, 0] / (RHO * G * H)
    Ps = smooth(T, P)
    win = (T >= IMPACT[0]) & (T <= IMPACT[1])
    k = np.argmax(np.where(win, Ps, -np.inf))
    arrive = T[np.argmax(Ps > 0.1)] if (Ps > 0.1).any() else np.nan
    inside = data[:, 0] <= T[-1]
    err = np.interp(data[inside, 0], T, Ps) - data[inside, 1]
    wall = float(open(os.path.join(case, 'wallTime')).read()) \
        if os.path.isfile(os.path.join(case, 'wallTime')) else np.nan
    return dict(T=T, P=Ps, peak=Ps[k], peak_T=T[k], arrival_T=arrive,
                rms=float(np.sqrt(np.mean(err**2))), raw_max=float(P.max()),
                wall_s=wall)


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    cases_dir = sys.argv[1]
    data = read_data()
    win = (data[:, 0] >= IMPACT[0]) & (data[:, 0] <= IMPACT[1])
    d_peak = data[win, 1].max()
    d_peak_T = data[win, 0][np.argmax(data[win, 1])]
    rows = []
    for name in sorted(os.listdir(cases_dir)):
        m = re.fullmatch(r'(.+)-H(\d+)', name)
        case = os.path.join(cases_dir, name)
        if not m or not os.path.isdir(os.path.join(case, 'postProcessing', 'probes')):
            continue
        r = analyse(case, data)
        r.update(code=m.group(1), N=int(m.group(2)),
                 peak_error=r['peak'] / d_peak - 1, peak_T_error=r['peak_T'] - d_peak_T)
        rows.append(r)
    if not rows:
        sys.exit(f'comparePressure: no <code>-H<N> cases with probes under {cases_dir}')
    rows.sort(key=lambda r: (r['code'], r['N']))
    cols = ['code', 'N', 'wall_s', 'arrival_T', 'peak', 'peak_T', 'peak_error',
            'peak_T_error', 'rms', 'raw_max']
    write_csv(os.path.join(cases_dir, 'results.csv'), rows, cols, digits=4)
    print(f'Buchner 2002: impact peak P = {d_peak:.3f} at T = {d_peak_T:.3f}')
    print(f"{'code':24} {'H/N':>4} {'wall s':>8} {'arrival':>8} {'peak':>6} {'at T':>6} "
          f"{'peak err':>8} {'T err':>6} {'RMS':>6} {'raw max':>8}")
    for r in rows:
        print(f"{r['code']:24} {r['N']:4d} {r['wall_s']:8.1f} {r['arrival_T']:8.2f} {r['peak']:6.3f} "
              f"{r['peak_T']:6.2f} {100 * r['peak_error']:7.1f}% {r['peak_T_error']:6.2f} "
              f"{r['rms']:6.3f} {r['raw_max']:8.2f}")

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(9, 4.5))
    ax.plot(data[:, 0], data[:, 1], 'ko', ms=3, label='Buchner 2002')
    for r in rows:
        ax.plot(r['T'], r['P'], lw=1, label=f"{r['code']} H/{r['N']}")
    ax.set(xlabel=r'T = t $\sqrt{g/H}$', ylabel=r'P = p / ($\rho g H$)', xlim=(0, 7.5),
           ylim=(-0.3, 1.6), title=f'Far-wall pressure at y = 0.2 H (smoothed over {WIDTH} in T)')
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    fig.savefig(os.path.join(cases_dir, 'pressure.png'), dpi=120)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6, 4))
    for code in sorted({r['code'] for r in rows}):
        rr = [r for r in rows if r['code'] == code]
        ax.plot([r['wall_s'] for r in rr], [r['rms'] for r in rr], 'o-', label=code)
        for r in rr:
            ax.annotate(f"H/{r['N']}", (r['wall_s'], r['rms']), fontsize=7)
    ax.set(xscale='log', xlabel='wall seconds (2 threads)', ylabel='RMS of P against the data',
           title='Speed against accuracy, wall pressure')
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(cases_dir, 'errorVsTime.png'), dpi=120)
    plt.close(fig)

    if len(sys.argv) == 3:
        readme = sys.argv[2]
        images = os.path.join(os.path.dirname(os.path.abspath(readme)), 'images')
        os.makedirs(images, exist_ok=True)
        lines = [f'Buchner 2002: impact peak P = {d_peak:.3f} at T = {d_peak_T:.3f}. Noise: the',
                 'raw record\'s maximum over the smoothed impact peak.', '',
                 '| code | H/N | wall s | arrival T | impact peak | at T | peak error | T error | RMS | raw max | noise |',
                 '|---|---|---|---|---|---|---|---|---|---|---|']
        for r in rows:
            lines.append(f"| {r['code']} | {r['N']} | {r['wall_s']:.1f} | {r['arrival_T']:.2f} | "
                         f"{r['peak']:.3f} | {r['peak_T']:.2f} | {100 * r['peak_error']:+.1f} % | "
                         f"{r['peak_T_error']:+.2f} | {r['rms']:.3f} | {r['raw_max']:.2f} | "
                         f"{r['raw_max'] / r['peak']:.1f} |")
        lines += [''] + convergence(rows) + ['']
        for name, title in (('pressure', 'wall pressure'), ('errorVsTime', 'speed against accuracy')):
            shutil.copy(os.path.join(cases_dir, name + '.png'), os.path.join(images, name + '.png'))
            lines.append(f'![{title}](images/{name}.png)')
        replace_section(readme, 'results', '\n'.join(lines))


def convergence(rows):
    """Per code run at three successive doublings: the impact peak's
    change at each, whether it falls (the series converges), and whether
    each of the three is within 10 % and 0.1 in T of Buchner's."""
    out = ['Convergence (impact peak, from the table: successive doublings of H/N):', '']
    found = False
    for code in sorted({r['code'] for r in rows}):
        by_n = {r['N']: r for r in rows if r['code'] == code}
        ns = sorted(by_n)
        for a, b, c in zip(ns, ns[1:], ns[2:]):
            if not (b == 2 * a and c == 2 * b):
                continue
            found = True
            d1 = abs(by_n[b]['peak'] - by_n[a]['peak'])
            d2 = abs(by_n[c]['peak'] - by_n[b]['peak'])
            within = all(abs(by_n[n]['peak_error']) <= 0.1 and abs(by_n[n]['peak_T_error']) <= 0.1
                         for n in (a, b, c))
            out.append(f"- {code} H/{a}-H/{b}-H/{c}: |change| {d1:.3f} then {d2:.3f} "
                       f"({'converging' if d2 < d1 else 'not converging'}); "
                       f"{'all three' if within else 'not all three'} within 10 % and 0.1 in T.")
    if not found:
        out.append('- no code was run at three successive doublings.')
    return out


if __name__ == '__main__':
    main()
