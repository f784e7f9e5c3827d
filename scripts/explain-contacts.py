#!/usr/bin/env python3
"""Where each contact of a Khepera trial happened (docs/khepera.md, "Contacts").

    scripts/explain-contacts.py TRIAL.jsonl ARENA.env [--body-mm 55]

For every `state` record of the trial log whose note is a contact, the robot's pose
from the last `sample` before it (its odometry in the start frame, placed at the
arena file's `start`), the obstacle surface nearest the body (the arena's border,
its `line`s and `circle`s), how far the body was from it (the clearance, mm) and at
what bearing from the heading (degrees, counter-clockwise), and the nearest reading
of that sample (mm from the robot's centre; none: no sensor saw anything). A
clearance of a few millimetres with a reading there is the driver's contact stop by
a surface the sensors saw; a clearance of 0 where no sensor read anything is a wall
nobody saw. Prints a Markdown table; exit 2 on a file it cannot read.
"""
import argparse
import json
import math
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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log")
    parser.add_argument("arena")
    parser.add_argument("--body-mm", type=float, default=55.0)
    args = parser.parse_args()
    start, segments, circles = read_arena(args.arena)
    samples, contacts = [], []
    try:
        with open(args.log) as f:
            for number, line in enumerate(f, 1):
                try:
                    record = json.loads(line)
                except json.JSONDecodeError:
                    fail(f"{args.log}:{number}: not a JSON record")
                kind = record.get("type")
                if kind == "sample":
                    samples.append(record)
                elif kind == "state" and "contact" in record.get("note", ""):
                    contacts.append(record)
    except OSError as e:
        fail(f"{args.log}: {e.strerror}")
    print("| step | state | behaviour | at (x, y), mm | heading, deg | clearance, mm | "
          "bearing, deg | nearest reading, mm |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    sx, sy, sh = start
    for c in contacts:
        before = [s for s in samples if s["t"] <= c["t"]]
        if not before:
            continue
        o = before[-1]["odometry"]
        x = sx + o["x_mm"] * math.cos(sh) - o["y_mm"] * math.sin(sh)
        y = sy + o["x_mm"] * math.sin(sh) + o["y_mm"] * math.cos(sh)
        heading = sh + o["theta_rad"]
        d, q = nearest_point((x, y), segments, circles)
        bearing = math.degrees(math.remainder(math.atan2(q[1] - y, q[0] - x) - heading,
                                              2 * math.pi))
        seen = [r for r in before[-1]["distance_mm"] if r is not None]
        reading = f"{min(seen):.0f}" if seen else "none"
        print(f"| {c['step']} | {c['state']} | {c['behaviour']} | {x:.0f}, {y:.0f} | "
              f"{math.degrees(heading) % 360:.0f} | {d - args.body_mm / 2:.1f} | "
              f"{bearing:+.0f} | {reading} |")


if __name__ == "__main__":
    main()
