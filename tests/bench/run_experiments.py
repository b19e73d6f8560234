#!/usr/bin/env python3
"""The five experiments of Section IV-B, measured: runs `ptnav run SCENARIO --headless --fast`
for every built-in experiment with the PT law and with the CLF baseline (same planner, same
local-target rule), and prints the README's two tables (markdown) from the run reports.

Usage: python3 tests/bench/run_experiments.py [--ptnav build/release/app/ptnav] [--out DIR]
                                              [--map sensed|exact] [--seed N] [--only NAME ...]
                                              [--backend sim|kinematic] [--jobs N] [--set KEY=VALUE ...]
A third table (the arrival promise of issue 14) follows: r(T), the fraction of local targets reached
within the arrival tolerance by T, saturated ticks, real-time factor and map update time.
--backend kinematic implies --map exact (the ideal body has no LiDAR).
Progress goes to stderr, the tables to stdout; the reports stay in DIR (default out/experiments).
A failed run is a row that says how it ended; the script then exits 1.
The report format is app/nav/run_report.schema.json.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import time

SCENARIOS = ["indoor", "disturbances", "bridge", "bridge-detour", "grassland"]


def run(ptnav, scenario, controller, mapping, seed, out_dir, backend="sim", sets=()):
    report = os.path.join(out_dir, f"{scenario}-{controller}-{backend}.json")
    cmd = [ptnav, "run", scenario, "--headless", "--fast", "--map", mapping, "--seed", str(seed),
           "--controller", controller, "--backend", backend, "--report", report]
    for kv in sets:
        cmd += ["--set", kv]
    t0 = time.monotonic()
    proc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.monotonic() - t0
    if not os.path.exists(report):
        raise SystemExit(f"{' '.join(cmd)}: exit {proc.returncode}, no report:\n{proc.stderr[-2000:]}")
    with open(report) as f:
        r = json.load(f)
    r["_exit"] = proc.returncode
    r["_wall"] = wall
    return r


def fmt(x, spec=".1f", none="–"):
    return none if x is None else format(x, spec)


def arrival(r):
    a = r.get("arrival_time_error", {})
    if not a.get("arrived"):
        return "none arrived"
    return f"{a['mean_s']:+.2f} ({a['max_abs_s']:.2f})"


def r_at_t(r):
    rt = r.get("arrival_time_error", {}).get("r_at_T", {})
    return fmt(rt.get("mean") if rt.get("count") else None, ".2f")


def time_to_goals(r):
    goals = r.get("goals", [])
    return fmt(r["sim_time_s"] if goals and all(g.get("reached") for g in goals) else None)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ptnav", default="build/release/app/ptnav")
    ap.add_argument("--out", default="out/experiments")
    ap.add_argument("--map", default="sensed", choices=["sensed", "exact"])
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--only", nargs="*", default=SCENARIOS)
    ap.add_argument("--backend", default="sim", choices=["sim", "kinematic"])
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--set", dest="sets", action="append", default=[], help="passed to ptnav run --set")
    a = ap.parse_args()
    if a.backend == "kinematic":
        a.map = "exact"
    os.makedirs(a.out, exist_ok=True)
    results = {}
    failed = False
    todo = [(s, c) for s in a.only for c in ("ptc", "clf")]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as ex:
        futs = {ex.submit(run, a.ptnav, s, c, a.map, a.seed, a.out, a.backend, a.sets): (s, c) for s, c in todo}
        for f in concurrent.futures.as_completed(futs):
            s, c = futs[f]
            r = f.result()
            results[(s, c)] = r
            failed |= c == "ptc" and r["_exit"] != 0
            print(f"[{len(results)}/{len(todo)}] {s} {c}: {r['outcome']} (exit {r['_exit']}) in {r['_wall']:.1f} s wall",
                  file=sys.stderr, flush=True)

    print("| experiment | goals reached | time to goals [s] | collisions | falls | replans "
          "| arrival-time error at 5 cm, mean (max abs) [s] | r(T) mean [m] | wall [s] | outcome |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for s in a.only:
        r = results[(s, "ptc")]
        g = r.get("goals", [])
        print(f"| {s} | {sum(1 for x in g if x.get('reached'))}/{len(g)} | {time_to_goals(r)} | {r['collisions']} "
              f"| {r['falls']} | {r['replans']} | {arrival(r)} | {r_at_t(r)} | {r['_wall']:.1f} | {r['outcome']} |")
    print()
    print("| scenario | controller | time to goals [s] | local targets arrived within 5 cm "
          "| arrival-time error mean (max abs) [s] | r(T) mean [m] | replans |")
    print("|---|---|---|---|---|---|---|")
    for s in a.only:
        for c in ("ptc", "clf"):
            r = results[(s, c)]
            at = r.get("arrival_time_error", {})
            n = at.get("arrived", 0) + at.get("r_at_T", {}).get("count", 0) + at.get("superseded", 0)
            print(f"| {s} | {c} | {time_to_goals(r)} | {at.get('arrived', 0)} of {n} | {arrival(r)} "
                  f"| {r_at_t(r)} | {r['replans']} |")
    print()
    print(f"Arrival promise ({a.backend} backend, {a.map} map): r(T) over the targets still active at T; "
          "reached by T = targets within the tolerance by the first tick at or after t0 + T, of all targets set.")
    print()
    print("| scenario | controller | r(T) mean (max) [m] | reached by T | superseded | saturated ticks "
          "| real-time factor | map update mean [ms] |")
    print("|---|---|---|---|---|---|---|---|")
    for s in a.only:
        for c in ("ptc", "clf"):
            r = results[(s, c)]
            at = r.get("arrival_time_error", {})
            rt = at.get("r_at_T", {})
            n = at.get("targets")
            frac = at.get("reached_by_T_fraction")
            ticks = r.get("control_loop", {}).get("ticks", 0) or 1
            mu = r.get("planner_time", {}).get("map_update", {})
            rmax = rt.get("max") if rt.get("count") else None
            print(f"| {s} | {c} | {r_at_t(r)} ({fmt(rmax, '.2f')}) | "
                  f"{at.get('reached_by_T', 0)} of {n} ({fmt(None if frac is None else 100 * frac, '.0f')} %) "
                  f"| {at.get('superseded', 0)} | {r['saturated_ticks']} ({100.0 * r['saturated_ticks'] / ticks:.1f} %) "
                  f"| {fmt(r.get('real_time_factor'))} | {fmt(None if not mu.get('count') else 1e3 * mu['mean'], '.2f')} |")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
