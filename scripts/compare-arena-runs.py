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
import json
import os
import re
import statistics
import sys


def fail(message):
    print("compare-arena-runs: " + message, file=sys.stderr)
    sys.exit(2)


def read_run(folder, seed):
    d = os.path.join(folder, "arena_%d" % seed)
    path = os.path.join(d, "metrics.json")
    try:
        with open(path) as f:
            m = json.load(f)
    except OSError:
        return None
    except ValueError as e:
        fail("%s: not JSON (%s)" % (path, e))
    for key in ("C", "L"):
        if key not in m:
            fail("%s: no key '%s'" % (path, key))
    if m["C"] is None or m["L"] is None:
        return None  # the run gave no C or L: reported as skipped
    contacts = m.get("contacts")
    log = os.path.join(d, "trial.jsonl")
    if os.path.exists(log):
        try:
            with open(log) as f:
                lines = f.read().splitlines()
            end = json.loads(lines[-1]) if lines else {}
        except (OSError, ValueError) as e:
            fail("%s: its last line is not a JSON record (%s)" % (log, e))
        if end.get("type") != "end":
            fail("%s: the last record is not the trial's end" % log)
        contacts = end.get("contacts")
    arena = os.path.join(d, "arena.env")
    try:
        with open(arena) as f:
            kind = f.readline().rsplit(": ", 1)[-1].strip()
    except OSError as e:
        fail("%s: cannot read it (%s)" % (arena, e.strerror))
    return {"kind": kind, "C": m["C"], "L": m["L"], "contacts": contacts}


def seeds_in(folder):
    if not os.path.isdir(folder):
        fail("%s: not a folder" % folder)
    seeds = {int(m.group(1)) for n in os.listdir(folder)
             if (m := re.fullmatch(r"arena_(\d+)", n))}
    if not seeds:
        fail("%s: no arena_SEED folders (made by KEEP=%s scripts/arena-family.sh)" %
             (folder, folder))
    return seeds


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
