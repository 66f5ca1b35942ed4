#!/usr/bin/python3
"""Planned vs simulated joint angles and torques of a closed-loop MuJoCo run (paper Fig. 10-12 style).

Usage: /usr/bin/python3 scripts/plot_joints.py RUN.csv OUT.png [--title TEXT] [--legs FR,RR]
RUN.csv comes from `sim_jump --render DIR` (DIR/<name>_run.csv) or `sim_jump --log FILE`; time 0 is the first
planned frame. Planned columns are NaN outside the plan.
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    cols = {name: [] for name in header}
    for row in data:
        for name, value in zip(header, row):
            cols[name].append(float(value))
    return cols


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    ap.add_argument("--legs", default="FR,RR", help="legs to plot (FR, FL, RR, RL)")
    ap.add_argument("--tmin", type=float, default=-0.2)
    ap.add_argument("--tmax", type=float, default=None, help="default: 0.6 s after the plan ends")
    args = ap.parse_args()
    c = read_csv(args.csv)
    t = c["t"]
    if args.tmax is None:
        planned = [tv for tv, q in zip(t, c["q_plan_FR_hip"]) if q == q]  # not NaN
        args.tmax = (planned[-1] if planned else t[-1]) + 0.6
    keep = [i for i, v in enumerate(t) if args.tmin <= v <= args.tmax]
    tt = [t[i] for i in keep]
    legs = args.legs.split(",")
    joints = ["abad", "hip", "knee"]
    fig, axes = plt.subplots(2 * len(legs), 3, figsize=(13, 3.0 * 2 * len(legs)), sharex=True)
    for li, leg in enumerate(legs):
        for j, joint in enumerate(joints):
            name = f"{leg}_{joint}"
            ax = axes[2 * li][j]
            ax.plot(tt, [c["q_plan_" + name][i] for i in keep], "k--", lw=1.2, label="planned")
            ax.plot(tt, [c["q_" + name][i] for i in keep], "C0", lw=1.2, label="simulated")
            ax.set_ylabel(f"{name} q [rad]")
            ax.grid(alpha=0.3)
            ax = axes[2 * li + 1][j]
            ax.plot(tt, [c["tau_plan_" + name][i] for i in keep], "k--", lw=1.2, label="planned feed-forward")
            ax.plot(tt, [c["tau_" + name][i] for i in keep], "C3", lw=1.0, label="simulated (applied)")
            ax.axhline(24, color="grey", lw=0.6, ls=":")
            ax.axhline(-24, color="grey", lw=0.6, ls=":")
            ax.set_ylabel(f"{name} tau [Nm]")
            ax.grid(alpha=0.3)
    for j in range(3):
        axes[-1][j].set_xlabel("time since the first planned frame [s]")
    axes[0][0].legend(loc="best", fontsize=8)
    axes[1][0].legend(loc="best", fontsize=8)
    # Shade the simulated flight (no foot on the ground).
    flight = [all(c[f"contact_{l}"][i] == 0 for l in ("FR", "FL", "RR", "RL")) for i in keep]
    for row in axes:
        for ax in row:
            start = None
            for k, f in enumerate(flight + [False]):
                if f and start is None:
                    start = tt[k]
                if not f and start is not None:
                    ax.axvspan(start, tt[k - 1], color="C2", alpha=0.08, lw=0)
                    start = None
    if args.title:
        fig.suptitle(args.title + "  (green: simulated flight)")
    fig.tight_layout()
    fig.savefig(args.png, dpi=90)
    print(f"plot_joints: wrote {args.png}")


if __name__ == "__main__":
    main()
