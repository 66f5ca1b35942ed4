#!/usr/bin/python3
"""Convergence curves of a solver study, like paper Fig. 6.

Reads the output directory of `jump_planner compare` (convergence.csv, runs.csv) and draws
  1. the median best fitness against evaluations (log scale), one line per solver, one panel per task,
     for one fitness mode (fitness scales differ between modes);
  2. optionally, the share of runs that have found a feasible design against evaluations, one line per
     solver:mode arm, one panel per task (comparable across fitness modes: the ablation plot).

Median over seeds at each evaluation count: a run that has not evaluated yet counts as +inf, so a
median curve starts once half the runs have a value. Runs are step functions between improvements.

usage: /usr/bin/python3 scripts/plot_convergence.py STUDY_DIR [--mode priority] [--out FILE.png]
                                                    [--feasible-share FILE.png] [--beta 1000]
"""
import argparse
import csv
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def evaluation_grid(budget, points=200):
    return np.unique(np.round(np.logspace(0, math.log10(max(budget, 2)), points)).astype(int))


def step_values(history, grid):
    """Best fitness of one run at each grid evaluation count (inf before its first evaluation)."""
    evals = np.array([h[0] for h in history], dtype=float)
    fitness = np.array([h[1] for h in history], dtype=float)
    idx = np.searchsorted(evals, grid, side="right") - 1
    out = np.full(grid.shape, np.inf)
    ok = idx >= 0
    out[ok] = fitness[idx[ok]]
    return out


def panel_grid(n):
    cols = min(4, n)
    rows = int(math.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.3 * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat[:n])


def arm_styles(arms):
    """Distinct colour per arm (tab10), solid for the first ten, dashed for the next ten, ..."""
    cmap = plt.get_cmap("tab10")
    styles = ["-", "--", ":", "-."]
    return {a: dict(color=cmap(i % 10), ls=styles[(i // 10) % 4]) for i, a in enumerate(arms)}


def figure_legend(fig, axes, n_panels_wide):
    handles, labels = [], []
    for ax in axes:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    ncol = max(2, min(len(labels), 2 * n_panels_wide))
    fig.legend(handles, labels, loc="lower center", ncol=ncol, fontsize=8, frameon=False)
    rows = int(math.ceil(len(labels) / ncol))
    return rows


def plot_fitness(runs, conv, mode, out, beta):
    tasks = list(dict.fromkeys(r["task"] for r in runs))
    solvers = list(dict.fromkeys(r["solver"] for r in runs if r["mode"] == mode))
    budget = max(int(r["evaluations"]) for r in runs) or 1
    grid = evaluation_grid(budget)
    histories = defaultdict(list)
    for c in conv:
        if c["mode"] == mode:
            histories[(c["task"], c["solver"], c["seed"])].append((int(c["evaluations"]), float(c["best_fitness"])))
    seeds = defaultdict(list)
    for r in runs:
        if r["mode"] == mode:
            seeds[(r["task"], r["solver"])].append(r)
    styles = arm_styles(solvers)
    fig, axes = panel_grid(len(tasks))
    for ax, task in zip(axes, tasks):
        not_applicable = []
        for solver in solvers:
            members = seeds.get((task, solver), [])
            if not members:
                continue
            if all(m["stop_reason"].startswith("not applicable") for m in members):
                not_applicable.append(solver)
                continue
            curves = [step_values(sorted(histories[(task, solver, m["seed"])]), grid)
                      for m in members if histories.get((task, solver, m["seed"]))]
            if not curves:
                continue
            # Runs without any history (errors) count as never improving.
            curves += [np.full(grid.shape, np.inf)] * (len(members) - len(curves))
            med = np.median(np.vstack(curves), axis=0)
            med[~np.isfinite(med)] = np.nan
            med = np.where(med > 0, med, np.nan)
            ax.plot(grid, med, label=solver, lw=1.4, **styles[solver])
        if beta:
            ax.axhline(beta, color="k", ls=":", lw=0.8)
        ax.set_yscale("log")
        ax.set_xscale("log")
        ax.set_title(task, fontsize=9)
        ax.set_xlabel("evaluations", fontsize=8)
        ax.set_ylabel("median best fitness", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, which="major", alpha=0.3)
        if not_applicable:
            ax.text(0.02, 0.02, "n/a: " + ", ".join(not_applicable), transform=ax.transAxes, fontsize=6)
    legend_rows = figure_legend(fig, axes, min(4, len(tasks)))
    n_seeds = max(len(v) for v in seeds.values()) if seeds else 0
    fig.suptitle(f"median best fitness over {n_seeds} seeds, fitness mode '{mode}'"
                 + (f" (dotted: beta = {beta:g}, feasible below)" if beta else ""), fontsize=10)
    fig.tight_layout(rect=(0, legend_rows * 0.2 / fig.get_figheight(), 1, 1 - 0.35 / fig.get_figheight()))
    fig.savefig(out, dpi=110)
    print(f"plot_convergence: wrote {out}")


def first_feasible(run):
    """Evaluations until the run first had a feasible best: by the planner's final 1 ms check where the run
    has one (final_feasible != -1), else by the optimised problem's own verdict."""
    if run.get("final_feasible", "-1") != "-1":
        return int(run["evals_to_first_final_feasible"])
    return int(run["evals_to_first_feasible"])


def plot_feasible_share(runs, out):
    tasks = list(dict.fromkeys(r["task"] for r in runs))
    arms = list(dict.fromkeys(f'{r["solver"]}:{r["mode"]}' for r in runs))
    budget = max(int(r["evaluations"]) for r in runs) or 1
    grid = evaluation_grid(budget)
    groups = defaultdict(list)
    for r in runs:
        groups[(r["task"], f'{r["solver"]}:{r["mode"]}')].append(r)
    styles = arm_styles(arms)
    fig, axes = panel_grid(len(tasks))
    for ax, task in zip(axes, tasks):
        for arm in arms:
            members = groups.get((task, arm), [])
            if not members or all(m["stop_reason"].startswith("not applicable") for m in members):
                continue
            first = np.array([first_feasible(m) for m in members])
            share = [(np.count_nonzero((first >= 0) & (first <= g)) / len(members)) for g in grid]
            ax.plot(grid, share, label=arm, lw=1.4, **styles[arm])
        ax.set_xscale("log")
        ax.set_ylim(-0.02, 1.02)
        ax.set_title(task, fontsize=9)
        ax.set_xlabel("evaluations", fontsize=8)
        ax.set_ylabel("share of runs feasible", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, alpha=0.3)
    legend_rows = figure_legend(fig, axes, min(4, len(tasks)))
    fig.suptitle("share of runs whose best design passes the planner's final check, against evaluations", fontsize=10)
    fig.tight_layout(rect=(0, legend_rows * 0.2 / fig.get_figheight(), 1, 1 - 0.35 / fig.get_figheight()))
    fig.savefig(out, dpi=110)
    print(f"plot_convergence: wrote {out}")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("study_dir", help="output directory of jump_planner compare")
    p.add_argument("--mode", default="priority", help="fitness mode of the fitness plot (default priority)")
    p.add_argument("--out", help="fitness plot (default STUDY_DIR/convergence.png)")
    p.add_argument("--feasible-share", help="also draw the share-of-feasible-runs plot to this file")
    p.add_argument("--beta", type=float, default=1000.0, help="draw the feasibility level (0 = none)")
    a = p.parse_args()
    def study_file(name):
        """DIR/name.csv, or DIR/name.partial.csv of an interrupted study."""
        path = os.path.join(a.study_dir, name + ".csv")
        partial = os.path.join(a.study_dir, name + ".partial.csv")
        return path if os.path.exists(path) or not os.path.exists(partial) else partial

    try:
        runs = read_csv(study_file("runs"))
        conv = read_csv(study_file("convergence"))
    except OSError as e:
        sys.exit(f"plot_convergence: {e}")
    if not runs:
        sys.exit("plot_convergence: runs.csv has no runs")
    if not any(r["mode"] == a.mode for r in runs):
        sys.exit(f"plot_convergence: no runs in mode '{a.mode}'")
    plot_fitness(runs, conv, a.mode, a.out or os.path.join(a.study_dir, "convergence.png"), a.beta)
    if a.feasible_share:
        plot_feasible_share(runs, a.feasible_share)


if __name__ == "__main__":
    main()
