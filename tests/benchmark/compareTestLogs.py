#!/usr/bin/python3
"""Usage: compareTestLogs.py OTHER_TESTS THIS_TESTS: per case test (run/tests/<name>.log of two
Alltest runs, e.g. an older build's worktree and this one), the printed lines holding numbers
that differ, timings, pids and paths set aside (not a test: prints)."""
import os, re, sys
old, new = sys.argv[1:3]
num = re.compile(r'[-+]?\d+\.?\d*(?:[eE][-+]?\d+)?')
skip = re.compile(r'WallTime|ClockTime|ExecutionTime|seconds|[0-9] s\b|particle-steps/s|passed|failed|Not expanding|/tmp/|/work/|run/tests|ETA|elapsed|s of the wall')
for name in sorted(os.listdir(new)):
    if not name.endswith('.log'): continue
    a, b = os.path.join(old, name), os.path.join(new, name)
    if not os.path.exists(a): print(f'{name}: new only'); continue
    la = [l.rstrip() for l in open(a, errors='replace') if num.search(l) and not skip.search(l)]
    lb = [l.rstrip() for l in open(b, errors='replace') if num.search(l) and not skip.search(l)]
    if la == lb: print(f'{name}: {len(lb)} figure lines identical'); continue
    sa, sb = set(la), set(lb)
    print(f'{name}: {len(lb)} lines, {len(sb - sa)} differ')
    for l in [l for l in lb if l not in sa][:6]: print('   this:', l[:200])
    for l in [l for l in la if l not in sb][:6]: print('   other:', l[:200])
