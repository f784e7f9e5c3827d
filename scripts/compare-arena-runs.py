#!/usr/bin/env python3
"""Compares two runs of the generated arena family (docs/khepera.md, "Generated arenas").

    KEEP=before scripts/arena-family.sh    # on the code before a change
    KEEP=after scripts/arena-family.sh     # and after it (EMULATE=1 alike for both)
    scripts/compare-arena-runs.py before after

Reads each arena_SEED/metrics.json (C, L) of the two folders, and the contacts (the
trial log's end record for an emulated trial, metrics.json for the floor robot).
Prints a table per seed, then the medians of C and L before and after, the mean change
of each, the contacts, and how many arenas came out better or worse by 0.005 of C or
more (the change table of docs/khepera.md). Exits 2 naming the folder or file it cannot
read.
"""
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import arena_runs  # noqa: E402


def fail(message):
    print("compare-arena-runs: " + message, file=sys.stderr)
    sys.exit(2)


def read_run(folder, seed):
    """The run, or None when it gave no C or L (reported as skipped)."""
    try:
        r = arena_runs.read_run(folder, seed)
    except arena_runs.RunError as e:
        fail(str(e))
    return None if r is None or r["C"] is None or r["L"] is None else r


def seeds_in(folder):
    try:
        return arena_runs.seeds_in(folder)
    except arena_runs.RunError as e:
        fail(str(e))


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        sys.exit(2)
    before_dir, after_dir = argv[1], argv[2]
    seeds = sorted(seeds_in(before_dir) & seeds_in(after_dir))
    rows, skipped = [], []
    for s in seeds:
        b, a = read_run(before_dir, s), read_run(after_dir, s)
        if b is None or a is None:
            skipped.append(s)
            continue
        rows.append((s, b, a))
    if not rows:
        fail("no seed has metrics in both %s and %s" % (before_dir, after_dir))
    print("| seed | kind | C before | C after | L before | L after |")
    print("| --- | --- | --- | --- | --- | --- |")
    for s, b, a in rows:
        print("| %d | %s | %.3f | %.3f | %.3f | %.3f |" % (s, a["kind"], b["C"], a["C"],
                                                          b["L"], a["L"]))
    print()
    better = sum(1 for _, b, a in rows if a["C"] - b["C"] >= 0.005)
    worse = sum(1 for _, b, a in rows if a["C"] - b["C"] <= -0.005)

    def median(side, key):
        return statistics.median(r[side][key] for r in rows)

    def contacts(side):
        values = [r[side]["contacts"] for r in rows]
        return "n/a" if None in values else str(sum(values))

    print("%d arenas: median C %.3f -> %.3f, median L %.3f -> %.3f, contacts %s -> %s" %
          (len(rows), median(1, "C"), median(2, "C"), median(1, "L"), median(2, "L"),
           contacts(1), contacts(2)))
    print("mean change: C %+.4f, L %+.4f; better by 0.005 of C or more: %d, worse: %d" %
          (statistics.mean(a["C"] - b["C"] for _, b, a in rows),
           statistics.mean(a["L"] - b["L"] for _, b, a in rows), better, worse))
    if skipped:
        print("skipped (no metrics in one of the two): " + ", ".join(map(str, skipped)))


if __name__ == "__main__":
    main(sys.argv)
