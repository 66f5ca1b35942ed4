#!/usr/bin/python3
"""Feasibility of every motion family and showcase preset over seeds at the default budget (docs/planner.md).

Runs `jump_planner plan --family F --seed S --threads 1 --json` (and `--preset P`) for every task and seed, THREADS
runs at a time, keeps each run's JSON summary in OUT/<task>_s<seed>.json (a rerun skips finished runs), then
prints the markdown table of docs/planner.md: feasible seeds, median energy, median evaluations and seconds to
the first feasible design, median run time, the worst re-simulation error of the feasible plans, and the groups
still violated by the infeasible seeds.

usage: /usr/bin/python3 scripts/feasibility_table.py [--bin build/bin/jump_planner] [--out build/feasibility]
           [--seeds 5] [--threads 2] [--tasks front_jump,preset:window_30cm,...] [extra plan flags after --]
"""
import argparse
import collections
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys

FAMILIES = ["front_jump", "rear_jump", "left_jump", "right_jump", "yaw_spin", "front_flip", "back_flip",
            "left_flip", "right_flip"]
PRESETS = ["back_flip", "left_flip_over_27cm", "window_30cm", "desk_27cm"]


def task_args(task):
    if task.startswith("preset:"):
        return ["--preset", task.split(":", 1)[1]]
    return ["--family", task]


def task_label(task):
    return "preset_" + task.split(":", 1)[1] if task.startswith("preset:") else task


def run_one(binary, out, task, seed, extra):
    path = os.path.join(out, f"{task_label(task)}_s{seed}.json")
    if os.path.exists(path):
        with open(path) as f:
            return task, seed, json.load(f)
    cmd = [binary, "plan", *task_args(task), "--seed", str(seed), "--threads", "1", "--json", "--quiet",
           "--out", os.path.join(out, "plans"), "--id", f"{task_label(task)}_s{seed}", *extra]
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if proc.returncode not in (0, 3):  # 3 = infeasible, still a result
        raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode}: {proc.stderr.strip()[-400:]}")
    summary = json.loads(proc.stdout)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(summary, f)
    os.replace(tmp, path)  # atomic: a killed table run leaves no half summary
    return task, seed, summary


def median_text(values, fmt="%.1f"):
    return fmt % statistics.median(values) if values else "-"


def table(results, tasks):
    lines = ["| task | feasible / seeds | energy J (median of feasible) | first feasible: evals, s (median) | "
             "run s (median) | max landing error m / rad (feasible) | still violated (infeasible seeds) |",
             "|---|---|---|---|---|---|---|"]
    for task in tasks:
        runs = results.get(task, [])
        feasible = [r for r in runs if r["feasible"]]
        firsts = [r for r in runs if r.get("evaluations_to_first_feasible", -1) >= 0]
        violated = collections.Counter(g for r in runs if not r["feasible"] for g in r.get("violated", []))
        errors = "-"
        if feasible:
            errors = "%.1e / %.1e" % (max(r["landing_position_error_m"] for r in feasible),
                                      max(r["landing_orientation_error_rad"] for r in feasible))
        first_s = [r["seconds_to_first_feasible"] for r in firsts if r.get("seconds_to_first_feasible") is not None]
        lines.append("| %s | %d / %d | %s | %s, %s | %s | %s | %s |" % (
            task_label(task), len(feasible), len(runs), median_text([r["energy_j"] for r in feasible]),
            median_text([r["evaluations_to_first_feasible"] for r in firsts], "%d"), median_text(first_s),
            median_text([r["seconds"] for r in runs]), errors,
            ", ".join("%s (%d)" % kv for kv in violated.most_common()) or "-"))
    return "\n".join(lines)


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(root, "build", "bin", "jump_planner"))
    ap.add_argument("--out", default=os.path.join(root, "build", "feasibility"))
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2, help="plans or runs at once")
    ap.add_argument("--tasks", default=",".join(FAMILIES + ["preset:" + p for p in PRESETS]))
    ap.add_argument("extra", nargs="*", help="extra `jump_planner plan` flags (after --)")
    args = ap.parse_args()
    if not os.access(args.bin, os.X_OK):
        sys.exit(f"feasibility_table: no planner binary at {args.bin} (build first: bash scripts/build.sh)")
    tasks = [t for t in args.tasks.split(",") if t]
    unknown = [t for t in tasks if (t.split(":", 1)[1] not in PRESETS if t.startswith("preset:") else t not in FAMILIES)]
    if unknown:
        sys.exit(f"feasibility_table: unknown task(s) {unknown}; families {FAMILIES}, presets preset:{PRESETS}")
    os.makedirs(os.path.join(args.out, "plans"), exist_ok=True)
    results = collections.defaultdict(list)
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.threads) as pool:
        futures = [pool.submit(run_one, args.bin, args.out, t, s, args.extra)
                   for s in range(1, args.seeds + 1) for t in tasks]
        for fut in concurrent.futures.as_completed(futures):
            task, seed, summary = fut.result()
            results[task].append(summary)
            print(f"{task_label(task)} seed {seed}: {'feasible' if summary['feasible'] else 'infeasible'}",
                  file=sys.stderr)
    print(table(results, tasks))


if __name__ == "__main__":
    main()
