"""Readers shared by the benchmarks: a value out of a log, and what
/usr/bin/time -v wrote (exit status, wall time, peak memory)."""
import re


def grab_all(path, pattern, conv=float):
    """All groups of pattern's first match in the file, converted; None if
    the file or the match is missing (a run that failed)."""
    try:
        with open(path) as f:
            m = re.search(pattern, f.read())
    except OSError:
        return None
    return tuple(map(conv, m.groups())) if m else None


def grab(path, pattern, conv=float):
    """The first group of pattern's first match, or None."""
    g = grab_all(path, pattern, conv)
    return g[0] if g else None


def exit_ok(path):
    """Did the process /usr/bin/time watched exit with status 0?"""
    return grab(path, r'Exit status: (\d+)', int) == 0


def elapsed(path):
    """/usr/bin/time -v 'Elapsed (wall clock)' [h:]m:ss.ss in seconds."""
    s = grab(path, r'Elapsed \(wall clock\).*: (\S+)', str)
    return None if s is None else sum(
        float(x)*60**i for i, x in enumerate(reversed(s.split(':'))))


def rss_mb(path):
    """Peak resident memory in MB."""
    kb = grab(path, r'Maximum resident set size \(kbytes\): (\d+)')
    return None if kb is None else kb/1024
