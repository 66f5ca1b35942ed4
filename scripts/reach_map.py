#!/usr/bin/python3
"""The robot's reach map with the current planner and the MuJoCo judge (docs/reach.md).

For every quantity (each family's landing distance along its axis, the yaw spin's rotation, and the front jump's
tallest ground obstacle, lowest aerial bar and highest desk) the task parameter is stepped outward from a value
the small library plans (config/library/small.yaml) by STEP until no seed plans it, then refined once by half a
step. A value counts as planned when `jump_planner plan ... --seed S --threads 1 --json` is feasible for one of
seeds 1-3, and as landed when such a plan succeeds in `sim_jump --trajectory DIR/plans/<id>.traj <task> --json`;
seeds are tried in order until one plans and lands. Every run's JSON is kept in OUT (<id>.plan.json,
<id>.sim.json), so a rerun resumes; OUT records the planner commit and the binaries' digests and refuses other binaries.

Prints the Markdown table of docs/reach.md (also OUT/reach_map.md) and draws planned vs landed limits.

usage: nice -n 10 /usr/bin/python3 scripts/reach_map.py [--bin build/bin] [--out build/reach_map]
           [--plot docs/img/reach_map.png] [--jobs N (default $JUMP_JOBS or 2)] [--only NAME,...]
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import re
import subprocess
import sys

SEEDS = (1, 2, 3)
MAX_COARSE_STEPS = 30  # stops a search that never fails (1.5 m of distance, 7.5 rad of rotation)


class Quantity:
    """One searched parameter. `step` is signed in the task flag's own sign (the direction the reach grows);
    `report_sign` turns the flag value into the reported figure (e.g. a rear jump's backward distance)."""

    def __init__(self, name, family, label, start, step, flags, report_sign=1.0, unit="m", over=False):
        self.name, self.family, self.label, self.over = name, family, label, over
        self.start, self.step, self.flags = start, step, flags
        self.report_sign, self.unit = report_sign, unit

    def task_args(self, value):
        return ["--family", self.family, *self.flags(value)]

    def report(self, value):
        return None if value is None else self.report_sign * value

    def reach(self, value):
        """How far `value` lies in the direction the reach grows."""
        return value if self.step > 0 else -value


def distance(value):
    return ["--distance", fmt(value)]


# Obstacle placement of the small library's groups (config/library/small.yaml), at round points of its ranges:
# front_jump_ground: distance 0.35 in [0.30, 0.37], centre 0.265 in [0.25, 0.28], width 0.04 in [0.03, 0.05];
# front_jump_aerial: distance 0.4 in [0.3, 0.55], centre at half the distance, width 0.20;
# front_jump_desk: distance 0.55 in [0.52, 0.58], desk edge 0.25 m short of the landing point.
GROUND_JUMP, GROUND_START, GROUND_END = 0.35, 0.245, 0.285
AERIAL_JUMP, AERIAL_START, AERIAL_END = 0.4, 0.1, 0.3
DESK_JUMP, DESK_START = 0.55, 0.30
# A low wall where the window_30cm preset has its wall's ground part (planner/include/jump_planner/presets.h): the
# whole robot passes it, so the task takes the bounds class of jumps over obstacles (obstacle_swing.over).
WALL_START, WALL_END, WALL_HEIGHT = 0.28, 0.33, 0.05

QUANTITIES = [
    Quantity("front_jump", "front_jump", "distance forward", 0.30, 0.05, distance),
    Quantity("rear_jump", "rear_jump", "distance backward", -0.20, -0.05, distance, -1.0),
    Quantity("left_jump", "left_jump", "distance left", 0.20, 0.05, distance),
    Quantity("right_jump", "right_jump", "distance right", -0.20, -0.05, distance, -1.0),
    Quantity("yaw_spin", "yaw_spin", "rotation (ccw)", 1.50, 0.25, lambda v: ["--rotation", fmt(v)], unit="rad"),
    Quantity("back_flip", "back_flip", "distance backward", 0.0, -0.05, distance, -1.0),
    Quantity("front_flip", "front_flip", "distance forward", 0.10, 0.05, distance),
    Quantity("left_flip", "left_flip", "distance left", 0.20, 0.05, distance),
    Quantity("right_flip", "right_flip", "distance right", -0.20, -0.05, distance, -1.0),
    Quantity("front_jump_ground", "front_jump", "tallest ground obstacle", 0.05, 0.05,
             lambda v: [*distance(GROUND_JUMP), "--ground-obstacle", f"{fmt(GROUND_START)},{fmt(GROUND_END)},{fmt(v)}"]),
    Quantity("front_jump_aerial", "front_jump", "lowest aerial bar", 0.70, -0.05,
             lambda v: [*distance(AERIAL_JUMP), "--aerial-obstacle", f"{fmt(AERIAL_START)},{fmt(AERIAL_END)},{fmt(v)}"]),
    Quantity("front_jump_desk", "front_jump", "highest desk", 0.10, 0.05,
             lambda v: [*distance(DESK_JUMP), "--landing-height", fmt(v), "--landing-surface-start", fmt(DESK_START)]),
    Quantity("front_jump_over_wall", "front_jump", "distance forward over a 5 cm wall", 0.80, 0.05,
             lambda v: [*distance(v), "--ground-obstacle", f"{fmt(WALL_START)},{fmt(WALL_END)},{fmt(WALL_HEIGHT)}"],
             over=True),
]


# Design vector entries in the order of config/planner/default.yaml's `bounds` keys (docs/formulation.md); an
# obstacle task's five extra entries are not checked.
PLANAR_NAMES = ["d1", "d2", "d3", "u1", "dz1", "th1", "du1", "dz1dot", "dth1", "du3", "dz3", "dth3", "tuck",
                "a1u", "a1z", "a2u", "a2z", "a1th"]
YAW_NAMES = ["d1", "d2", "d3", "dz1", "psi1", "dz1dot", "dpsi1", "dz3", "dpsi3", "tuck"]
AT_BOUND_FRACTION = 0.02  # of the bound's width: a design entry this close to a bound sits on it


def read_bounds(config_path):
    """The planner config's bounds classes, each family's class and the class substitutions of obstacle tasks, of
    jumps over obstacles and of plain tasks beyond a family's `long_bounds` distance ({family: (beyond, class)}),
    read from the config's flow-style lines (one key per line)."""
    classes, families, substitutions = {}, {}, {"obstacle": {}, "over": {}, "long": {}}
    section = current = sub = None
    with open(config_path) as f:
        for raw in f:
            line = raw.split("#", 1)[0].rstrip()
            if not line:
                continue
            indent = len(line) - len(line.lstrip())
            if indent == 0:
                section = line.rstrip(":")
                continue
            key, _, value = line.strip().partition(":")
            value = value.strip()
            if indent == 2:
                sub = key
            if section == "bounds" and indent == 2:
                current = classes.setdefault(key, {})
            elif section == "bounds" and indent == 4:
                current[key] = json.loads(value)
            elif section == "families" and indent == 2:
                families[key] = re.search(r"bounds:\s*(\w+)", value).group(1)
                long_bounds = re.search(r"long_bounds:\s*\{beyond:\s*([0-9.]+),\s*bounds:\s*(\w+)\}", value)
                if long_bounds:
                    substitutions["long"][key] = (float(long_bounds.group(1)), long_bounds.group(2))
            elif section == "obstacle_swing" and key == "bounds" and (indent == 2 or sub == "over"):
                substitutions["obstacle" if indent == 2 else "over"] = dict(re.findall(r"(\w+):\s*(\w+)", value))
    return classes, families, substitutions


def bound_list(bounds_class, yaw):
    keys = ["d", "s1", "touchdown", "tuck"] if yaw else ["d", "s1", "touchdown", "tuck", "shape", "shape", "shape",
                                                          "shape", "shape_rotation"]
    out = []
    for k in keys:
        v = bounds_class[k]
        out.extend(v if isinstance(v[0], list) else [v])
    return out


def at_bounds(design, bounds):
    """'name=value (lower|upper)' of each design entry on a bound."""
    names = YAW_NAMES if len(bounds) == len(YAW_NAMES) else PLANAR_NAMES
    hits = []
    for name, x, (lo, hi) in zip(names, design, bounds):
        tol = AT_BOUND_FRACTION * (hi - lo)
        if x <= lo + tol or x >= hi - tol:
            hits.append(f"{name} {x:.3g} ({'lower' if x <= lo + tol else 'upper'})")
    return hits


def fmt(value):
    return f"{round(value, 4):g}"


def run_json(cmd, ok_codes):
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if proc.returncode not in ok_codes:
        raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode}: {proc.stderr.strip()[-400:]}")
    return json.loads(proc.stdout)


def cached(path, produce):
    if os.path.exists(path):
        with open(path) as f:
            return json.load(f)
    result = produce()
    with open(path + ".tmp", "w") as f:
        json.dump(result, f)
    os.replace(path + ".tmp", path)  # atomic: an interrupted map leaves no half result
    return result


class Runner:
    def __init__(self, bin_dir, out):
        self.planner = os.path.join(bin_dir, "jump_planner")
        self.sim = os.path.join(bin_dir, "sim_jump")
        self.out = out
        self.plans = os.path.join(out, "plans")
        os.makedirs(self.plans, exist_ok=True)

    def plan_args(self, q, value, seed):
        return ["plan", *q.task_args(value), "--seed", str(seed), "--threads", "1", "--json"]

    def run_id(self, q, value, seed):
        return f"{q.name}_{fmt(value)}_s{seed}"

    def plan(self, q, value, seed):
        rid = self.run_id(q, value, seed)
        cmd = [self.planner, *self.plan_args(q, value, seed), "--quiet", "--out", self.plans, "--id", rid]
        return cached(os.path.join(self.out, rid + ".plan.json"), lambda: run_json(cmd, (0, 3)))

    def land(self, q, value, seed):
        rid = self.run_id(q, value, seed)
        cmd = [self.sim, "--trajectory", os.path.join(self.plans, rid + ".traj"), *q.task_args(value), "--json",
               "--quiet"]
        return cached(os.path.join(self.out, rid + ".sim.json"), lambda: run_json(cmd, (0, 3)))

    def probe(self, q, value):
        """Seeds in order until one plans and lands: the seeds that planned, the one that landed."""
        planned, landed, cpu_s = [], None, 0.0
        for seed in SEEDS:
            summary = self.plan(q, value, seed)
            cpu_s += summary.get("seconds") or 0.0
            if not summary["feasible"]:
                continue
            planned.append(seed)
            sim = self.land(q, value, seed)
            cpu_s += sim.get("wall_time_s") or 0.0
            if sim.get("success"):
                landed = seed
                break
        return {"value": value, "planned": planned, "landed": landed, "seconds": cpu_s}


def search(runner, q):
    """Coarse steps outward while a seed plans, then one half step past the last planned value."""
    probes, last_ok, failed = [], None, False
    value = q.start
    for _ in range(MAX_COARSE_STEPS):
        p = runner.probe(q, value)
        probes.append(p)
        if not p["planned"]:
            failed = True
            break
        last_ok = value
        value = round(value + q.step, 4)
    if failed and last_ok is not None:
        p = runner.probe(q, round(last_ok + q.step / 2, 4))
        probes.append(p)
        if p["planned"]:
            last_ok = p["value"]
    landed = [p for p in probes if p["landed"] is not None]
    best_landed = max(landed, key=lambda p: q.reach(p["value"]), default=None)
    at_limit = next((p for p in probes if p["value"] == last_ok), None)
    return {"quantity": q, "probes": probes, "planned": last_ok, "planned_seeds": at_limit["planned"] if at_limit
            else [], "landed": best_landed, "capped": not failed}


def command_text(runner, q, value, seed):
    return "`build/bin/jump_planner " + " ".join(runner.plan_args(q, value, seed)) + " --out DIR`"


def value_text(q, value):
    return "-" if value is None else f"{q.report(value):.4g} {q.unit}"


def seeds_text(q, r):
    landed = r["landed"]
    text = ",".join(map(str, r["planned_seeds"])) or "-"
    return text + "; " + (f"{landed['landed']} (at {value_text(q, landed['value'])})" if landed else "-")


def table(runner, results):
    lines = ["| family | quantity | planned limit | landed limit | seeds planned at the limit; seed landed | "
             "command (planned limit) |", "|---" * 6 + "|"]
    for r in results:
        q, landed = r["quantity"], r["landed"]
        cmd = command_text(runner, q, r["planned"], r["planned_seeds"][0]) if r["planned"] is not None else "-"
        lines.append(f"| {q.family} | {q.label} | {value_text(q, r['planned'])} | "
                     f"{value_text(q, landed['value'] if landed else None)} | {seeds_text(q, r)} | {cmd} |")
    return "\n".join(lines)


def diagnosis(runner, results, bounds):
    """What stops each search: the bounds class, the design entries on a bound at the planned limit, the groups
    the nearest unplanned value still violates (highest tier first, per seed) and the planned values that fell."""
    classes, families, substitutions = bounds
    lines = ["| family | quantity | bounds class | on a bound at the planned limit | nearest unplanned value: "
             "violated (seeds 1 / 2 / 3) | planned, not landed |", "|---" * 6 + "|"]
    for r in results:
        q = r["quantity"]
        cls = families[q.family]
        if q.name != q.family:
            cls = substitutions["over" if q.over else "obstacle"].get(cls, cls)
        elif q.family in substitutions["long"] and r["planned"] is not None:
            beyond, long_cls = substitutions["long"][q.family]
            cls = long_cls if abs(r["planned"]) > beyond else cls
        hits = "-"
        if r["planned"] is not None:
            summary = runner.plan(q, r["planned"], r["planned_seeds"][0])
            hits = ", ".join(at_bounds(summary["design"], bound_list(classes[cls], q.family == "yaw_spin"))) or "none"
        failing = [p["value"] for p in r["probes"] if not p["planned"]]
        fail_text = "none (search capped)"
        if failing:
            per_seed = [runner.plan(q, failing[-1], s)["violated"] for s in SEEDS]
            fail_text = f"{value_text(q, failing[-1])}: " + " / ".join(",".join(v[:2]) for v in per_seed)
        unlanded = [value_text(q, p["value"]) for p in r["probes"] if p["planned"] and p["landed"] is None]
        lines.append(f"| {q.family} | {q.label} | {cls} | {hits} | {fail_text} | {', '.join(unlanded) or '-'} |")
    return "\n".join(lines)


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [("landing distance along the family's axis (m)", lambda q: q.unit == "m" and "distance" in q.label),
              ("front jump obstacles (m)", lambda q: q.unit == "m" and "distance" not in q.label),
              ("yaw spin (rad)", lambda q: q.unit == "rad")]
    widths = [sum(1 for r in results if keep(r["quantity"])) for _, keep in panels]
    panels = [p for p, w in zip(panels, widths) if w]
    fig, axes = plt.subplots(1, len(panels), figsize=(13, 4.2), gridspec_kw={"width_ratios": [w for w in widths if w]},
                             squeeze=False)
    for ax, (title, keep) in zip(axes[0], panels):
        rows = [r for r in results if keep(r["quantity"])]
        xs = range(len(rows))
        planned = [r["quantity"].report(r["planned"]) or 0.0 for r in rows]
        landed = [r["quantity"].report(r["landed"]["value"]) if r["landed"] else 0.0 for r in rows]
        ax.bar([x - 0.2 for x in xs], planned, 0.4, label="planned (a seed of 1-3 feasible)", color="#4c72b0")
        ax.bar([x + 0.2 for x in xs], landed, 0.4, label="landed in MuJoCo", color="#55a868")
        ax.set_xticks(list(xs))
        ax.set_xticklabels([r["quantity"].name.replace("front_jump_", "") + "\n" + r["quantity"].label.split(" (")[0]
                            for r in rows], rotation=30, ha="right", fontsize=8)
        ax.set_title(title, fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    fig.savefig(path, dpi=110)


def planner_commit(bin_dir):
    source = os.path.dirname(os.path.dirname(os.path.abspath(bin_dir)))  # <source>/build/bin
    proc = subprocess.run(["git", "-C", source, "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                          stderr=subprocess.DEVNULL, text=True)
    return proc.stdout.strip() or "unknown"


def binary_digests(bin_dir):
    digests = {}
    for name in ("jump_planner", "sim_jump"):
        with open(os.path.join(bin_dir, name), "rb") as f:
            digests[name] = hashlib.sha256(f.read()).hexdigest()
    return digests


def check_meta(out, bin_dir):
    """The planner commit OUT's runs belong to: recorded with the binaries' digests by the first run; a rerun
    with other binaries is refused (their source tree may have moved on without a rebuild, or the reverse)."""
    path = os.path.join(out, "meta.json")
    digests = binary_digests(bin_dir)
    if os.path.exists(path):
        with open(path) as f:
            meta = json.load(f)
        if meta.get("binaries") != digests:
            sys.exit(f"reach_map: {out} holds runs of other binaries (planner commit {meta.get('commit')}); "
                     "use another --out")
        return meta["commit"]
    commit = planner_commit(bin_dir)
    with open(path, "w") as f:
        json.dump({"commit": commit, "binaries": digests}, f)
    return commit


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default="build/bin", help="directory of jump_planner and sim_jump")
    ap.add_argument("--out", default="build/reach_map", help="run cache and outputs")
    ap.add_argument("--plot", default="docs/img/reach_map.png", help="PNG to draw ('' = none)")
    ap.add_argument("--planner-config", default="config/planner/default.yaml", help="for its bounds classes")
    ap.add_argument("--jobs", type=int, default=int(os.environ.get("JUMP_JOBS", "2")), help="searches at a time")
    ap.add_argument("--only", default="", help="comma-separated quantity names (default: all)")
    args = ap.parse_args()
    quantities = [q for q in QUANTITIES if not args.only or q.name in args.only.split(",")]
    os.makedirs(args.out, exist_ok=True)
    commit = check_meta(args.out, args.bin)
    binary_digests_at_start = binary_digests(args.bin)
    runner = Runner(args.bin, args.out)
    with concurrent.futures.ThreadPoolExecutor(max(1, args.jobs)) as pool:
        results = list(pool.map(lambda q: search(runner, q), quantities))
    if binary_digests(args.bin) != binary_digests_at_start:
        sys.exit("reach_map: the binaries changed during the map; run it again with another --out")
    text = table(runner, results) + "\n\n" + diagnosis(runner, results, read_bounds(args.planner_config))
    seconds = sum(p["seconds"] for r in results for p in r["probes"])
    text += (f"\n\nPlanner commit {commit}; {sum(len(r['probes']) for r in results)} probed values; "
             f"{seconds / 60:.1f} min of planner and simulator run time (one thread per run).\n")
    with open(os.path.join(args.out, "reach_map.md"), "w") as f:
        f.write(text)
    print(text)
    if args.plot:
        plot(results, args.plot)


if __name__ == "__main__":
    main()
