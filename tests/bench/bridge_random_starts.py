#!/usr/bin/env python3
"""The bridge from N random start poses (issue 17: how often the robot crosses with a given
narrow-terrain rule, as a rate with its 95 % interval, not from a handful of hand-picked starts).

Starts are drawn from a seeded generator: x in [-7.5, -4] (west of the ramp's foot at x = -3.3),
y in [-5, 5], yaw in [-pi, pi), at least 0.8 m from the cylinder at (-3.5, -0.8). Each start runs
`ptnav run bridge-variant --headless --fast --report R.json [--set ...]` (the bridge scenario with
that start), --jobs at a time. Prints one line per start and a summary: crossed n of N with the
Wilson 95 % interval, falls, planner faults, mean time of the crossings.

Usage: python3 tests/bench/bridge_random_starts.py [--ptnav build/release/app/ptnav] [--n 40]
       [--seed 1] [--jobs 2] [--out DIR] [--set KEY=VALUE ...]
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIO = os.path.join(HERE, "..", "..", "config", "scenarios", "bridge.yaml")


def starts(n, seed):
    rng = random.Random(seed)
    out = []
    while len(out) < n:
        x, y, yaw = rng.uniform(-7.5, -4.0), rng.uniform(-5.0, 5.0), rng.uniform(-math.pi, math.pi)
        if math.hypot(x + 3.5, y + 0.8) < 0.8:
            continue
        out.append((round(x, 2), round(y, 2), round(yaw, 2)))
    return out


def wilson(k, n, z=1.96):
    if n == 0:
        return (0.0, 1.0)
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (max(0.0, c - h), min(1.0, c + h))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ptnav", default="build/release/app/ptnav")
    ap.add_argument("--n", type=int, default=40)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="out/bridge_random_starts")
    ap.add_argument("--set", action="append", default=[], dest="sets", metavar="KEY=VALUE")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    base = open(SCENARIO).read()
    if "start: [-6.0, -2.0, 0.0]" not in base:
        sys.exit(f"{SCENARIO}: the start line this script replaces is not there")

    def one(i_st):
        i, st = i_st
        sc = os.path.join(a.out, f"start{i:03d}.yaml")
        rep = os.path.join(a.out, f"start{i:03d}.json")
        with open(sc, "w") as f:
            f.write(base.replace("start: [-6.0, -2.0, 0.0]", f"start: [{st[0]}, {st[1]}, {st[2]}]")
                    .replace("name: bridge", f"name: bridge-start{i:03d}", 1))
        cmd = [a.ptnav]
        for kv in a.sets:
            cmd += ["--set", kv]
        cmd += ["run", sc, "--headless", "--fast", "--report", rep]
        with open(os.path.join(a.out, f"start{i:03d}.log"), "w") as log:
            subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT)
        try:
            return i, st, json.load(open(rep))
        except (OSError, ValueError) as e:
            return i, st, {"outcome": f"no report ({e})"}

    with ThreadPoolExecutor(max_workers=a.jobs) as ex:
        results = sorted(ex.map(one, enumerate(starts(a.n, a.seed))))
    crossed, falls, faults, times = 0, 0, 0, []
    for i, st, r in results:
        ok = r.get("outcome") == "all goals reached"
        crossed += ok
        falls += 1 if r.get("falls", 0) else 0
        faults += 1 if r.get("outcome") == "planner fault" else 0
        if ok:
            times.append(r["sim_time_s"])
        print(f"start {i:3d} ({st[0]:6.2f}, {st[1]:6.2f}, {st[2]:5.2f}): {r.get('outcome')}"
              + (f", sim {r['sim_time_s']:.1f} s, falls {r.get('falls')}" if "sim_time_s" in r else ""))
    lo, hi = wilson(crossed, len(results))
    mean_t = sum(times) / len(times) if times else float("nan")
    print(f"crossed {crossed} of {len(results)} ({100 * crossed / len(results):.0f} %, 95 % interval "
          f"{100 * lo:.0f}-{100 * hi:.0f} %); runs with a fall {falls}, planner faults {faults}; "
          f"mean time of the crossings {mean_t:.1f} s; --set {' '.join(a.sets) or '(none)'}, seed {a.seed}")


if __name__ == "__main__":
    main()
