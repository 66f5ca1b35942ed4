#!/usr/bin/python3
"""Paired comparisons of a solver study (jump_planner compare): every arm ran the same seeds on the same tasks,
so arms compare seed by seed. Writes markdown to stdout (scripts/solver_study.sh saves it as paired.md).

  /usr/bin/python3 scripts/study_paired.py STUDY_DIR [--baseline lshade:priority]

For the fitness ablation (the baseline solver in every mode) and for chosen solver pairs:
  - feasible runs (the planner's final check, as summary.md counts them);
  - first feasible: in how many seeds each arm got there first (a never-feasible run counts as never), with an
    exact two-sided sign test (ties dropped);
  - energy: over the seeds where both are feasible, in how many each is lower, the median paired difference,
    and the sign test.
Only the standard library: Debian's python3 without scipy.
"""
import argparse
import csv
import math
import os
import statistics
import sys


def sign_test(wins, losses):
    """Exact two-sided sign test p-value for wins vs losses (ties already dropped)."""
    n = wins + losses
    if n == 0:
        return float("nan")
    k = min(wins, losses)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def fmt_p(p):
    if p != p:
        return "-"
    return "<0.001" if p < 0.001 else f"{p:.3f}"


def load(study_dir):
    path = os.path.join(study_dir, "runs.csv")
    if not os.path.exists(path):
        path = os.path.join(study_dir, "runs.partial.csv")
    runs = {}  # (task, arm) -> {seed: row}
    tasks = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            arm = f"{row['solver']}:{row['mode']}"
            if row["task"] not in tasks:
                tasks.append(row["task"])
            runs.setdefault((row["task"], arm), {})[int(row["seed"])] = row
    return path, tasks, runs


def first_feasible(row):
    if row["final_feasible"] != "1":
        return math.inf
    e = int(row["evals_to_first_final_feasible"])
    return e if e >= 0 else math.inf


def energy(row):
    return float(row["final_energy_j"]) if row["final_feasible"] == "1" else None


class Pair:
    """Counts of arm A against arm B over paired seeds."""

    def __init__(self):
        self.feasible_a = self.feasible_b = self.seeds = 0
        self.earlier_a = self.earlier_b = 0
        self.lower_a = self.lower_b = 0
        self.diffs = []

    def add(self, ra, rb):
        self.seeds += 1
        fa, fb = first_feasible(ra), first_feasible(rb)
        self.feasible_a += fa < math.inf
        self.feasible_b += fb < math.inf
        if fa < fb:
            self.earlier_a += 1
        elif fb < fa:
            self.earlier_b += 1
        ea, eb = energy(ra), energy(rb)
        if ea is not None and eb is not None:
            self.diffs.append(ea - eb)
            if ea < eb - 1e-9:
                self.lower_a += 1
            elif eb < ea - 1e-9:
                self.lower_b += 1

    def cells(self):
        med = f"{statistics.median(self.diffs):+.2f}" if self.diffs else "-"
        return [
            f"{self.feasible_a} / {self.feasible_b} of {self.seeds}",
            f"{self.earlier_a} : {self.earlier_b} (p {fmt_p(sign_test(self.earlier_a, self.earlier_b))})",
            f"{self.lower_a} : {self.lower_b} of {len(self.diffs)} (p {fmt_p(sign_test(self.lower_a, self.lower_b))})",
            med,
        ]


def pair_table(title, tasks, runs, a, b, out):
    out.append(f"### {title}\n")
    out.append(f"A = `{a}`, B = `{b}`; first feasible and energy: seeds where A wins : seeds where B wins.\n")
    out.append("| task | feasible A / B | first feasible earlier, A : B | lower energy, A : B (both feasible) | "
               "median E_A - E_B [J] |")
    out.append("|---|---|---|---|---|")
    pooled = Pair()
    for task in tasks:
        ra, rb = runs.get((task, a)), runs.get((task, b))
        if not ra or not rb:
            continue
        p = Pair()
        for seed in sorted(set(ra) & set(rb)):
            if ra[seed]["stop_reason"].startswith("not applicable") or rb[seed]["stop_reason"].startswith(
                    "not applicable"):
                continue
            p.add(ra[seed], rb[seed])
            pooled.add(ra[seed], rb[seed])
        if p.seeds:
            out.append("| " + " | ".join([task] + p.cells()) + " |")
    out.append("| **all tasks** | " + " | ".join(pooled.cells()) + " |\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("study_dir")
    ap.add_argument("--baseline", default="lshade:priority", help="solver:mode the others are paired with")
    ap.add_argument("--pairs", default="jso:priority/lshade:priority,sade:priority/lshade:priority,"
                    "de:priority/lshade:priority,nlopt_crs2_lm:priority/lshade:priority",
                    help="comma-separated A/B solver pairs")
    args = ap.parse_args()
    path, tasks, runs = load(args.study_dir)
    solver = args.baseline.split(":")[0]
    modes = [arm for (_, arm) in runs if arm.startswith(solver + ":")]
    modes = list(dict.fromkeys(modes))
    out = [f"# Paired comparisons of {os.path.basename(os.path.abspath(args.study_dir))}\n",
           f"From `{path}` by `scripts/study_paired.py`. Seeds pair the runs: every arm started from the same "
           "seed on the same task. p: exact two-sided sign test over the seeds that differ (ties dropped); "
           "with many tasks and pairs tested, read p < 0.01 as a difference, not p < 0.05.\n",
           "## Fitness ablation\n"]
    for arm in modes:
        if arm != args.baseline:
            pair_table(f"{arm} against {args.baseline}", tasks, runs, arm, args.baseline, out)
    out.append("## Solver pairs\n")
    for spec in args.pairs.split(","):
        a, b = spec.split("/")
        if any((t, a) in runs for t in tasks) and any((t, b) in runs for t in tasks):
            pair_table(f"{a} against {b}", tasks, runs, a, b, out)
    sys.stdout.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
