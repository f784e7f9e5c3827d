#!/usr/bin/env python3
"""Where each contact of a Khepera trial happened (docs/khepera.md, "Contacts").

    scripts/explain-contacts.py TRIAL.jsonl ARENA.env [--body-mm 55]
    scripts/explain-contacts.py --family DIR   # EMULATE=1 KEEP=DIR scripts/arena-family.sh

For every `state` record of the trial log whose note is a contact, the robot's pose
from the last `sample` before it (its odometry in the start frame, placed at the
arena file's `start`), the obstacle surface nearest the body (the arena's border,
its `line`s and `circle`s), how far the body was from it (the clearance, mm) and at
what bearing from the heading (degrees, counter-clockwise), and the nearest reading
of that sample (mm from the robot's centre; none: no sensor saw anything). A
clearance of a few millimetres with a reading there is the driver's contact stop by
a surface the sensors saw; a clearance of 0 where no sensor read anything is a wall
nobody saw. Prints a Markdown table; exit 2 on a file it cannot read.

With --family DIR (a folder of emulated trials kept by `EMULATE=1 KEEP=DIR
scripts/arena-family.sh`: DIR/arena_SEED/trial.jsonl and arena.env), one row per
arena (its contacts, how many with no reading, the least and greatest clearance, and
how far the last odometry sample ends from the emulator's truth.csv: a collision no
contact stop caught leaves the body while the wheels slip, and that grows), then the
family's: how many contacts, how many with a reading, the clearance's median and how
many within 12 mm of a surface. The pose is the last sample's before the contact's
note: the notes of a compound move (a bypass, a band pass) are written when it ends,
so a contact inside one is placed where the move ended.
"""
import argparse
import json
import math
import os
import statistics
import sys


def fail(message):
    print("explain-contacts: " + message, file=sys.stderr)
    sys.exit(2)


def read_arena(path):
    """The arena's obstacles in file coordinates: segments, circles, the border."""
    try:
        lines = open(path).read().splitlines()
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    size, start, segments, circles = None, None, [], []
    for number, raw in enumerate(lines, 1):
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
        try:
            if words[0] == "size":
                size = (float(words[1]), float(words[2]))
            elif words[0] == "line":
                x0, y0, x1, y1 = map(float, words[1:5])
                segments.append(((x0, y0), (x1, y1)))
            elif words[0] == "circle":
                circles.append(tuple(map(float, words[1:4])))
            elif words[0] == "start":
                heading = {"N": math.pi / 2, "E": 0.0, "S": -math.pi / 2, "W": math.pi}
                start = (float(words[1]), float(words[2]), heading[words[3]])
            elif words[0] == "units" and words[1] != "mm":
                fail(f"{path}:{number}: an arena in mm is needed, not {words[1]}")
        except (IndexError, ValueError, KeyError):
            fail(f"{path}:{number}: cannot read '{raw.strip()}'")
    if size is None or start is None:
        fail(f"{path}: needs a size and a start")
    w, h = size
    segments += [((0, 0), (w, 0)), ((w, 0), (w, h)), ((w, h), (0, h)), ((0, h), (0, 0))]
    return start, segments, circles


def nearest_point(p, segments, circles):
    """The nearest obstacle point to p and the distance to it."""
    best = (math.inf, None)
    for (ax, ay), (bx, by) in segments:
        dx, dy = bx - ax, by - ay
        length2 = dx * dx + dy * dy
        t = 0.0 if length2 == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / length2))
        q = (ax + t * dx, ay + t * dy)
        d = math.dist(p, q)
        if d < best[0]:
            best = (d, q)
    for cx, cy, r in circles:
        d = math.dist(p, (cx, cy))
        if d - r < best[0] and d > 0:
            best = (d - r, (cx + (p[0] - cx) * r / d, cy + (p[1] - cy) * r / d))
    return best


def read_log(path):
    """The log's sensor samples and its contact notes."""
    samples, contacts = [], []
    try:
        with open(path) as f:
            for number, line in enumerate(f, 1):
                try:
                    record = json.loads(line)
                except json.JSONDecodeError:
                    fail(f"{path}:{number}: not a JSON record")
                kind = record.get("type")
                if kind == "sample":
                    samples.append(record)
                elif kind == "state" and "contact" in record.get("note", ""):
                    contacts.append(record)
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    return samples, contacts


def to_arena(start, odometry):
    """An odometry pose (the start frame) in arena coordinates: x, y, heading."""
    sx, sy, sh = start
    o = odometry
    return (sx + o["x_mm"] * math.cos(sh) - o["y_mm"] * math.sin(sh),
            sy + o["x_mm"] * math.sin(sh) + o["y_mm"] * math.cos(sh), sh + o["theta_rad"])


def load_trial(log, arena):
    """The arena's start and surfaces and the log's samples and contact notes."""
    start, segments, circles = read_arena(arena)
    samples, contacts = read_log(log)
    return {"start": start, "segments": segments, "circles": circles,
            "samples": samples, "contacts": contacts}


def explain(trial, body_mm):
    """One row per contact of the trial: where, the clearance, the nearest reading."""
    samples = trial["samples"]
    rows = []
    k = 0  # samples[:k] were taken before the contact
    for c in trial["contacts"]:
        while k < len(samples) and samples[k]["t"] <= c["t"]:
            k += 1
        if k == 0:
            continue
        last = samples[k - 1]
        x, y, heading = to_arena(trial["start"], last["odometry"])
        d, q = nearest_point((x, y), trial["segments"], trial["circles"])
        bearing = math.degrees(math.remainder(math.atan2(q[1] - y, q[0] - x) - heading,
                                              2 * math.pi))
        seen = [r for r in last["distance_mm"] if r is not None]
        rows.append({"step": c["step"], "state": c["state"], "behaviour": c["behaviour"],
                     "x": x, "y": y, "heading": math.degrees(heading) % 360,
                     "clearance": d - body_mm / 2, "bearing": bearing,
                     "reading": min(seen) if seen else None})
    return rows


def print_table(rows):
    print("| step | state | behaviour | at (x, y), mm | heading, deg | clearance, mm | "
          "bearing, deg | nearest reading, mm |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        reading = "none" if r["reading"] is None else f"{r['reading']:.0f}"
        print(f"| {r['step']} | {r['state']} | {r['behaviour']} | {r['x']:.0f}, {r['y']:.0f} | "
              f"{r['heading']:.0f} | {r['clearance']:.1f} | {r['bearing']:+.0f} | {reading} |")


def end_drift(trial, truth_path):
    """How far the trial's last odometry sample ends from the emulator's truth
    (the truth CSV's last pose), mm; None without a truth file or a sample. A
    collision no contact stop caught leaves the body where it was while the wheels
    slip: the odometry runs on and this grows."""
    if not os.path.exists(truth_path) or not trial["samples"]:
        return None
    try:
        with open(truth_path) as f:
            columns = f.readline().strip().split(",")
            last = None
            for line in f:
                if line.strip():
                    last = line
        pose = dict(zip(columns, last.strip().split(",")))
        tx, ty = float(pose["x_mm"]), float(pose["y_mm"])
    except (OSError, AttributeError, KeyError, ValueError):
        fail(f"{truth_path}: not a truth CSV with x_mm and y_mm and a row")
    x, y, _ = to_arena(trial["start"], trial["samples"][-1]["odometry"])
    return math.dist((x, y), (tx, ty))


def print_family(folder, body_mm):
    try:
        names = sorted((n for n in os.listdir(folder) if n.startswith("arena_")),
                       key=lambda n: int(n.split("_", 1)[1]) if n.split("_", 1)[1].isdigit() else 0)
    except OSError as e:
        fail(f"{folder}: {e.strerror}")
    if not names:
        fail(f"{folder}: no arena_SEED folders (EMULATE=1 KEEP={folder} scripts/arena-family.sh)")
    print("| arena | contacts | with no reading | least clearance, mm | greatest, mm | "
          "odometry off the truth at the end, mm |")
    print("| --- | --- | --- | --- | --- | --- |")
    everything, drifts = [], []
    for name in names:
        trial = load_trial(*(os.path.join(folder, name, f) for f in ("trial.jsonl", "arena.env")))
        rows = explain(trial, body_mm)
        everything += rows
        drift = end_drift(trial, os.path.join(folder, name, "truth.csv"))
        if drift is not None:
            drifts.append((drift, name.split("_", 1)[1]))
        blind = sum(1 for r in rows if r["reading"] is None)
        least = f"{min(r['clearance'] for r in rows):.1f}" if rows else "-"
        most = f"{max(r['clearance'] for r in rows):.1f}" if rows else "-"
        off = "-" if drift is None else f"{drift:.1f}"
        print(f"| {name.split('_', 1)[1]} | {len(rows)} | {blind} | {least} | {most} | {off} |")
    print()
    if drifts:
        worst = max(drifts)
        print(f"odometry off the truth at the end: median "
              f"{statistics.median(d for d, _ in drifts):.1f} mm, over 5 mm on "
              f"{sum(1 for d, _ in drifts if d > 5.0)} of {len(drifts)} arenas "
              f"(most {worst[0]:.1f} mm, arena {worst[1]})")
    if not everything:
        print(f"{len(names)} arenas: no contacts")
        return
    read = sum(1 for r in everything if r["reading"] is not None)
    near = sum(1 for r in everything if r["clearance"] <= 12.0)
    beside = sum(1 for r in everything if abs(r["bearing"]) >= 60.0)
    print(f"{len(names)} arenas: {len(everything)} contacts, {read} with a reading, "
          f"{near} within 12 mm of a surface; clearance median "
          f"{statistics.median(r['clearance'] for r in everything):.1f} mm "
          f"({min(r['clearance'] for r in everything):.1f} to "
          f"{max(r['clearance'] for r in everything):.1f}); the surface 60 degrees or more "
          f"off the heading (beside the way) for {beside}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", nargs="?")
    parser.add_argument("arena", nargs="?")
    parser.add_argument("--family", metavar="DIR",
                        help="a folder of emulated trials (arena_SEED/trial.jsonl, arena.env)")
    parser.add_argument("--body-mm", type=float, default=55.0)
    args = parser.parse_args()
    if not (args.body_mm > 0 and math.isfinite(args.body_mm)):
        fail(f"--body-mm must be a positive length, got {args.body_mm}")
    if args.family:
        if args.log or args.arena:
            fail("give either TRIAL.jsonl ARENA.env or --family DIR, not both")
        print_family(args.family, args.body_mm)
    elif args.log and args.arena:
        print_table(explain(load_trial(args.log, args.arena), args.body_mm))
    else:
        fail("give TRIAL.jsonl ARENA.env, or --family DIR")


if __name__ == "__main__":
    main()
