"""Every time directory of a case complete, checked apart from the solver:
the cloud's files present (in a decomposed case a processor may own no
particles), the time dictionary and the mesh fields beyond time 0, and
every file ending with OpenFOAM's end divider. Looks at the case and at
each processor*/ in it. Prints "<n> times, <m> problems [...]" and the
latest time; exits 1 on any problem.

    checkTimes.py CASE
"""
import os
import sys

CLOUD = ["coordinates", "positions", "origId", "origProcId", "U", "a", "rho", "p", "h", "mass"]


def finished(path):
    data = open(path, "rb").read()
    if not data:
        return False
    tail = data[-200:].rstrip().split(b"\n")[-1]
    return tail.startswith(b"// *") and tail.endswith(b"//")


def times(folder):
    out = []
    for t in os.listdir(folder):
        try:
            out.append((float(t), t))
        except ValueError:
            pass
    return [t for _, t in sorted(out)]


def problems(folder, decomposed):
    bad = []
    for t in times(folder):
        d = os.path.join(folder, t)
        # decomposePar writes no positions (a Cloud reads coordinates)
        cloud = [f for f in CLOUD if not (decomposed and t == "0" and f == "positions")]
        need = [] if decomposed and not os.path.isdir(os.path.join(d, "lagrangian", "sph")) \
            else [os.path.join("lagrangian", "sph", f) for f in cloud]
        if t != "0":
            need += ["uniform/time", "U.sph", "p.sph", "alpha.sph"]
        for f in need:
            if not os.path.isfile(os.path.join(d, f)):
                bad.append(t + "/" + f + " missing")
        for root, _, files in os.walk(d):
            for f in files:
                if not finished(os.path.join(root, f)):
                    bad.append(os.path.relpath(os.path.join(root, f), folder) + " cut short")
    return bad


case = sys.argv[1]
procs = sorted(p for p in os.listdir(case) if p.startswith("processor"))
folders = [os.path.join(case, p) for p in procs] or [case]
bad, n, latest = [], 0, []
for f in folders:
    bad += [os.path.basename(f) + ":" + b for b in problems(f, bool(procs))]
    ts = times(f)
    n += len(ts)
    latest.append(ts[-1] if ts else "none")
print("%d times, %d problems %s; latest %s" % (n, len(bad), bad[:3], " ".join(sorted(set(latest)))))
sys.exit(1 if bad else 0)
