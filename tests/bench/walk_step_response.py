#!/usr/bin/env python3
"""Velocity step response of the simulated A1's trot controller (issue 14: where the arrival-at-T
error comes from). Runs `ptnav walk --cmds "0:0,0,0;1:STEP;5:0,0,0" --duration 7 --trace CSV` for
steps in v_x, v_y and omega, and prints per step: the steady-state gain (mean achieved / commanded
over 3-4 s, trot oscillation averaged out), the 63 % rise time (a first-order lag's time constant,
from the 0.1 s moving average of the achieved velocity), the 63 % fall time after the stop command,
and the rms ripple about the steady state.

Usage: python3 tests/bench/walk_step_response.py [--ptnav build/release/app/ptnav] [--out DIR]
"""
import argparse
import csv
import os
import subprocess
import sys

STEPS = [("vx", (0.2, 0, 0)), ("vx", (0.5, 0, 0)), ("vx", (1.0, 0, 0)),
         ("vy", (0, 0.2, 0)), ("vy", (0, 0.4, 0)), ("wz", (0, 0, 0.5)), ("wz", (0, 0, 1.0))]
COL = {"vx": ("cmd_vx", "vx"), "vy": ("cmd_vy", "vy"), "wz": ("cmd_wz", "wz")}
T_ON, T_OFF = 1.0, 5.0


def moving_average(x, n):
    out, acc = [], 0.0
    for i, v in enumerate(x):
        acc += v
        if i >= n:
            acc -= x[i - n]
        out.append(acc / min(i + 1, n))
    return out


def crossing(t, y, t_from, level, rising):
    for ti, yi in zip(t, y):
        if ti < t_from:
            continue
        if (rising and yi >= level) or (not rising and yi <= level):
            return ti - t_from
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ptnav", default="build/release/app/ptnav")
    ap.add_argument("--out", default="out/step_response")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    print("| axis | step | steady-state gain | 63 % rise [s] | 63 % fall [s] | ripple rms |")
    print("|---|---|---|---|---|---|")
    for axis, step in STEPS:
        cmd_s = ",".join(str(v) for v in step)
        trace = os.path.join(a.out, f"{axis}-{cmd_s.replace(',', '_')}.csv")
        subprocess.run([a.ptnav, "walk", "--cmds", f"0:0,0,0;{T_ON}:{cmd_s};{T_OFF}:0,0,0", "--duration", "7",
                        "--trace", trace], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(trace) as f:
            rows = list(csv.DictReader(f))
        t = [float(r["t"]) for r in rows]
        c_key, v_key = COL[axis]
        target = max(step, key=abs)
        y = moving_average([float(r[v_key]) for r in rows], 10)
        ss = [yi for ti, yi in zip(t, y) if T_ON + 2.0 <= ti <= T_OFF - 1.0]
        mean = sum(ss) / len(ss)
        ripple = (sum((v - mean) ** 2 for v in ss) / len(ss)) ** 0.5
        rise = crossing(t, y, T_ON, 0.63 * mean, mean > 0)
        fall = crossing(t, y, T_OFF, 0.37 * mean, mean < 0)
        fmt = lambda v: "–" if v is None else f"{v:.2f}"
        print(f"| {axis} | {target:g} | {mean / target:.2f} | {fmt(rise)} | {fmt(fall)} | {ripple:.3f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
