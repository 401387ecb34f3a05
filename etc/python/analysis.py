"""Shared helpers of the tutorials' analysis scripts.

components(n, edges)         connected pieces of a graph (union-find)
clusters(x, link)            connected pieces of a point set, links < link
solver_timing(case)          sphFoam's WallTime, particle-steps/s, control share
with_cost(rows)              adds costRatio (seconds) and stepCostRatio (time
                             per particle-step) over the run 'none's
run_name(name)               ('force', 1.0, 'coarse') from 'force-s1-coarse'
family_colour(name, names)   a run's colour: Blues for force-*, Reds for
                             velocity-* (darker: stronger s), black for none
print_table(rows, cols)      rows as a text table, cols (key, header, format)
markdown_table(rows, cols)   the same as Markdown
replace_section(path, name, text)  a script's part of a README
threads()                    the OpenMP threads of the runs, in words
pop_readme(argv)             '--readme FILE' out of the arguments
report(rows, cols, readme, by, intro)  print the table and, with a README,
                             write it (and intro) into its results section
run_time(readme, seconds)    how long the tutorial's Allrun took, into its
                             README (also: analysis.py runtime README SECONDS)
COST_COLUMNS                 the cost columns of with_cost/solver_timing
tradeoff(ax, rows, x, y, ylabel)  control against realism: each family's
                             sweep as a line, its variants as open markers
"""
import itertools
import os
import re

import numpy as np


def solver_timing(case):
    """The solver's own WallTime (the time loop), particle-steps per
    second and the control model's share of the wall time, from
    case/log.sphFoam: {'seconds': .., 'rate': .., 'controlShare': ..}."""
    log = open(os.path.join(case, 'log.sphFoam')).read()
    control = re.search(r'Control: [0-9.eE+-]+ s of the wall time \(([0-9.eE+-]+) %\)', log)
    return dict(seconds=float(re.search(r'WallTime = ([0-9.eE+-]+) s', log).group(1)),
                rate=float(re.search(r'particle-steps/s = ([0-9.eE+-]+)', log).group(1)),
                controlShare=float(control.group(1))/100 if control else 0.0)


def with_cost(rows):
    """Give each row (with 'run', 'seconds', 'rate') costRatio, its seconds
    over the run 'none's, and stepCostRatio, its time per particle-step
    over none's (fair where the runs take different steps)."""
    base = next(r for r in rows if r['run'] == 'none')
    for r in rows:
        r['costRatio'] = r['seconds']/base['seconds']
        r['stepCostRatio'] = base['rate']/r['rate']
    return rows


COST_COLUMNS = [('seconds', 'seconds', '.2f'), ('costRatio', 'cost', '.2f'),
                ('rate', 'p-steps/s', '.3g'), ('stepCostRatio', 'step cost', '.2f'),
                ('controlShare', 'control', '.1%')]


def print_table(rows, cols):
    """Print rows (dicts) as a right-aligned table; cols: (key, header, format)."""
    width = [max(len(h), 8) for _, h, _ in cols]
    width[0] = max([width[0]] + [len(str(r[cols[0][0]])) for r in rows])
    print(' '.join(f'{h:>{w}}' for (_, h, _), w in zip(cols, width)))
    for r in rows:
        print(' '.join(f'{r[k]:>{w}{f}}' for (k, _, f), w in zip(cols, width)))


def markdown_table(rows, cols):
    """rows (dicts) as a Markdown table; cols: (key, header, format)."""
    lines = ['| ' + ' | '.join(h for _, h, _ in cols) + ' |',
             '|' + '|'.join('---' for _ in cols) + '|']
    for r in rows:
        lines.append('| ' + ' | '.join(f'{r[k]:{f}}' for k, _, f in cols) + ' |')
    return '\n'.join(lines) + '\n'


def replace_section(path, name, text, by=None, title=None):
    """Put text between the lines '<!-- NAME -->' (or '<!-- NAME: ... -->')
    and '<!-- end NAME -->' of the file at path, the part of a README a
    script writes; without the end line, the section runs to the end of the
    file. A file without the section gets it at its end, headed '<!-- NAME:
    written by BY -->'; a missing file is made, with TITLE as its heading."""
    text_of = open(path).read() if os.path.exists(path) else (f'# {title}\n' if title else '')
    lines = text_of.rstrip('\n').split('\n')
    begin = next((i for i, l in enumerate(lines)
                  if l == f'<!-- {name} -->' or l.startswith(f'<!-- {name}:')), None)
    end = next((i for i, l in enumerate(lines) if l.startswith(f'<!-- end {name}')), len(lines))
    if begin is None:
        lines += ['', f'<!-- {name}: written by {by or "a script"} -->', f'<!-- end {name} -->']
        begin, end = len(lines) - 2, len(lines) - 1
    lines[begin + 1:end] = [''] + text.rstrip('\n').split('\n') + ([''] if end < len(lines) else [])
    with open(path, 'w') as f:
        f.write('\n'.join(lines) + '\n')


def threads():
    """The OpenMP threads the runs had, for a table's wall seconds."""
    n = os.environ.get('OMP_NUM_THREADS')
    return f'OMP_NUM_THREADS={n}' if n else f'the default OpenMP threads ({os.cpu_count()} cores)'


def pop_readme(argv):
    """(argv without '--readme FILE', FILE or None)."""
    if '--readme' not in argv:
        return argv, None
    k = argv.index('--readme')
    return argv[:k] + argv[k + 2:], argv[k + 1]


def report(rows, cols, readme=None, by=None, intro=''):
    """Print the table; with a README, write intro and the table into its
    results section: the tutorial's numbers come from its own runs."""
    print_table(rows, cols)
    if readme:
        replace_section(readme, 'results', (intro.rstrip() + '\n\n' if intro else '')
                        + markdown_table(rows, cols), by)
        print(f'  -> {readme}')


def run_time(readme, seconds):
    """Write into the README's 'run time' section how long its Allrun took
    (the script's own $SECONDS), on how many threads and cores, and when."""
    import datetime
    m, sec = divmod(int(round(float(seconds))), 60)
    replace_section(readme, 'run time',
                    f'The last `./Allrun` took {m} min {sec:02d} s of wall time, with {threads()} '
                    f'({datetime.date.today().isoformat()}).', 'the Allrun (analysis.run_time)')


def components(n, edges):
    """Number of connected pieces of a graph on n nodes (union-find)."""
    parent = list(range(n))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    for i, j in edges:
        parent[find(i)] = find(j)
    return len({find(i) for i in range(n)})


def clusters(x, link):
    """Number of connected pieces of the points x, linked when closer than link."""
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    return components(len(x), zip(*np.nonzero(np.triu(d < link, 1))))


def run_name(name):
    """(family, strength, variant) of '<family>-s<strength>[-<variant>]';
    none and its variants ('none-g') are the family none at strength 0."""
    if name.split('-')[0] == 'none':
        return 'none', 0.0, name[5:]
    family, rest = name.split('-s', 1)
    strength, _, variant = rest.partition('-')
    return family, float(strength), variant


def family_colour(name, names):
    """Colour of run `name` ('none' or '<family>-s<strength>[-<variant>]') among names."""
    import matplotlib.pyplot as plt
    family, strength, variant = run_name(name)
    if family == 'none':
        return 'grey' if variant else 'k'
    family, strength, _ = run_name(name)
    sweep = sorted(run_name(n)[1] for n in names
                   if n != 'none' and run_name(n)[0] == family and not run_name(n)[2])
    k = (sweep.index(strength) + 1)/(len(sweep) + 1) if strength in sweep else 0.6
    return plt.get_cmap('Blues' if family == 'force' else 'Reds')(0.3 + 0.7*k)


def tradeoff(ax, rows, x, y, ylabel):
    """The control-against-realism chart (the seed's Figure 2-4): y(row)
    against row[x] for every run, each family's strength sweep as a line
    (annotated s), its variants as open markers, none (if y is finite) as
    a black square."""
    colours = {'force': 'tab:blue', 'velocity': 'tab:red'}
    markers = itertools.cycle('sD^v<>phX*P')
    variant_marker = {}
    runs = [(run_name(r['run']), r) for r in rows if r['run'] != 'none']
    for family, colour in colours.items():
        sweep = sorted((n[1], r) for n, r in runs if n[0] == family and not n[2])
        ax.plot([r[x] for _, r in sweep], [y(r) for _, r in sweep], 'o-', color=colour, label=family)
        for s, r in sweep:
            ax.annotate(f's {s:g}', (r[x], y(r)), fontsize=7, xytext=(3, 3), textcoords='offset points')
        for (fam, s, variant), r in runs:
            if fam != family or not variant:
                continue
            m = variant_marker.setdefault(variant, next(markers))
            ax.plot([r[x]], [y(r)], m, color=colour, mfc='none', ms=8,
                    label=f'{family} s {s:g} {variant}')
    none = [r for r in rows if r['run'] == 'none' and np.isfinite(y(r))]
    if none:
        ax.plot([none[0][x]], [y(none[0])], 'ks', label='none')
    ax.set_xlabel('peak density error max(rho/rho0 - 1) (realism: lower is better)')
    ax.set_ylabel(ylabel + ' (control: lower is better)')
    ax.set_title('control against realism (seed Figure 2-4, measured)', fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)


if __name__ == '__main__':   # analysis.py runtime README SECONDS
    import sys
    if len(sys.argv) != 4 or sys.argv[1] != 'runtime':
        sys.exit('Usage: analysis.py runtime README SECONDS')
    run_time(sys.argv[2], sys.argv[3])
