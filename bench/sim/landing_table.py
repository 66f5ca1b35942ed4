#!/usr/bin/python3
"""Closed-loop landing table of stored plans (docs/results.md).

Runs `sim_jump --trajectory PLAN.traj --json` for every PLAN.traj in the given directories (the task comes from
PLAN.yaml or index.yaml next to it) and prints one markdown row per plan: success, landing position / orientation
error, stood after, non-foot contacts, touchdown and final B, drift after touchdown, touchdown speed.

    /usr/bin/python3 bench/sim/landing_table.py --sim build/bin/sim_jump PLAN_DIR [DIR ...]
        [--controller-config FILE] [--json-out results.json] [--threads 2]
"""
import argparse
import concurrent.futures
import json
import math
import os
import subprocess
import sys


def run_one(sim, plan, extra):
    cmd = [sim, "--trajectory", plan, "--json"] + extra
    p = subprocess.run(cmd, capture_output=True, text=True)
    line = p.stdout.strip().splitlines()[-1] if p.stdout.strip() else ""
    try:
        return json.loads(line)
    except json.JSONDecodeError:
        return {"error": (p.stderr.strip() or line)[-200:], "rc": p.returncode}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--sim", default="build/bin/sim_jump")
    ap.add_argument("--controller-config", default="")
    ap.add_argument("--json-out", default="")
    ap.add_argument("--threads", type=int, default=1, help="plans or runs at once")
    ap.add_argument("--only", default="")
    a = ap.parse_args()
    extra = ["--controller-config", a.controller_config] if a.controller_config else []
    plans = []
    for d in a.dirs:
        for f in sorted(os.listdir(d)):
            if f.endswith(".traj") and a.only in f:
                plans.append(os.path.join(d, f))
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.threads) as ex:
        results = list(ex.map(lambda p: run_one(a.sim, p, extra), plans))
    print("| plan | ok | pos err m | ori err rad | stood | non-foot | touchdown B x,y (plan) | final B x,y | drift m | "
          "touchdown v_xy, v_z m/s | rate rad/s | failure |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    ok = 0
    for plan, r in zip(plans, results):
        name = os.path.basename(plan)[:-5]
        if "error" in r:
            print(f"| {name} | ERROR | | | | | | | | | | {r['error']} |")
            continue
        ok += r["success"]
        td, tp, fin = r["touchdown_pos_W"], r["planned_touchdown_pos_W"], r["final_pos_W"]
        v = r["touchdown_com_vel_W"]
        drift = math.hypot(fin[0] - td[0], fin[1] - td[1])
        print(f"| {name} | {'PASS' if r['success'] else 'FAIL'} | {r['landing_position_error_m']:.3f} | "
              f"{r['landing_orientation_error_rad']:.3f} | {'yes' if r['stood_after'] else 'no'} | "
              f"{r['non_foot_contacts']} | {td[0]:.2f},{td[1]:.2f} ({tp[0]:.2f},{tp[1]:.2f}) | {fin[0]:.2f},{fin[1]:.2f} | "
              f"{drift:.3f} | {math.hypot(v[0], v[1]):.2f}, {v[2]:.2f} | {r['flight_max_rate']:.1f} | "
              f"{r['failure'][:90]} |")
    print(f"\n{ok} of {len(plans)} succeed")
    if a.json_out:
        with open(a.json_out, "w") as f:
            json.dump({os.path.basename(p): r for p, r in zip(plans, results)}, f, indent=1)


if __name__ == "__main__":
    sys.exit(main())
