"""The run folders of scripts/arena-family.sh, read one way for its table and for
scripts/compare-arena-runs.py.

A folder holds arena_SEED/ for each seed: arena.env (the generator names the kind on
its first line), metrics.json (the run's C and L: `topocover sim --json`, `topocover
metrics --json` of an emulated trial, or `topocover floor-oracle --json` with
ORACLE=1), for an emulated trial trial.jsonl (its last record, the end, counts the
contacts and says why it ended), and beside a trial oracle.json (the known-map
oracle's C and L).
"""
import json
import os
import re


# Issue 18's goal, as CoverageGoal (core/coverage_goal.h) holds it.
GOAL_C, GOAL_L = 0.95, 1.2
GOAL = "C >= %g and L <= %g" % (GOAL_C, GOAL_L)


def meets_goal(c, l):
    """Whether a run of C `c` and L `l` (None: nothing covered) meets the goal."""
    return c is not None and l is not None and c >= GOAL_C and l <= GOAL_L


class RunError(Exception):
    """A file of a run folder that is there but cannot be read; names it."""


def _load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError:
        return None
    except ValueError as e:
        raise RunError("%s: not JSON (%s)" % (path, e))


def _kind(d):
    path = os.path.join(d, "arena.env")
    try:
        with open(path) as f:
            return f.readline().rsplit(": ", 1)[-1].strip()
    except OSError as e:
        raise RunError("%s: cannot read it (%s)" % (path, e.strerror))


def _end_record(d):
    path = os.path.join(d, "trial.jsonl")
    if not os.path.exists(path):
        return None
    try:
        with open(path) as f:
            lines = f.read().splitlines()
        end = json.loads(lines[-1]) if lines else {}
    except (OSError, ValueError) as e:
        raise RunError("%s: its last line is not a JSON record (%s)" % (path, e))
    if end.get("type") != "end":
        raise RunError("%s: the last record is not the trial's end" % path)
    return end


def _bands(m):
    """The uncovered floor's bands by distance from the walls, [(from_mm, to_mm or None,
    area_mm2)], or None where the JSON has none."""
    b = m.get("uncovered_by_wall_distance")
    return None if b is None else [(x["from_mm"], x["to_mm"], x["area_mm2"]) for x in b]


def read_run(folder, seed):
    """The run of `seed` in `folder`: a dict of kind, C and L (None where the run gave
    none), contacts, reason (why it ended), bands (the uncovered floor by distance from
    the walls), parts (the controller's path by part, mm, with "total"; None where the
    run has none), path_mm (the true path's length), oracle_C, oracle_L, oracle_bands
    and oracle_parts (its strips and the moves between them; None without
    oracle.json); None
    when the run left no metrics.json. Raises RunError naming a file that is there but
    cannot be read."""
    d = os.path.join(folder, "arena_%d" % seed)
    kind = _kind(d)
    path = os.path.join(d, "metrics.json")
    m = _load_json(path)
    if m is None:
        return None
    for key in ("C", "L"):
        if key not in m:
            raise RunError("%s: no key '%s'" % (path, key))
    run = {"kind": kind, "C": m["C"], "L": m["L"], "contacts": m.get("contacts"),
           "reason": m.get("reason"), "oracle_C": None, "oracle_L": None,
           "bands": _bands(m), "oracle_bands": None, "parts": m.get("path_by_part_mm"),
           "path_mm": m.get("path_length_mm"), "oracle_parts": None}
    if "strip_angle_deg" in m:  # the oracle alone: no robot, no contact
        run["contacts"], run["reason"] = 0, "oracle, strips at %g deg" % m["strip_angle_deg"]
    end = _end_record(d)
    if end is not None:
        run["contacts"], run["reason"] = end.get("contacts"), end.get("reason")
        run["parts"] = end.get("path_by_part_mm")
    o = _load_json(os.path.join(d, "oracle.json"))
    if o is not None:
        run["oracle_C"], run["oracle_L"] = o.get("C"), o.get("L")
        run["oracle_bands"] = _bands(o)
        if "strip_mm" in o and "join_mm" in o:
            run["oracle_parts"] = {"strips": o["strip_mm"], "between strips": o["join_mm"],
                                   "total": o["strip_mm"] + o["join_mm"]}
    return run


def seeds_in(folder):
    """The seeds of the arena_SEED folders in `folder`; RunError if none or no folder."""
    if not os.path.isdir(folder):
        raise RunError("%s: not a folder" % folder)
    seeds = {int(m.group(1)) for n in os.listdir(folder)
             if (m := re.fullmatch(r"arena_(\d+)", n))}
    if not seeds:
        raise RunError("%s: no arena_SEED folders (made by KEEP=%s scripts/arena-family.sh)"
                       % (folder, folder))
    return seeds
