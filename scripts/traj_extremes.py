#!/usr/bin/python3
"""Extremes of trajectory files (*.traj, version 1, docs/file-formats.md), against which the plausibility
margins of common/include/jump/trajectory_plausibility.h are chosen.

Usage: python3 scripts/traj_extremes.py tests/sim/data/*.traj
Prints each quantity's extreme over all files and the file that reaches it.
"""
import math
import struct
import sys


def frames(path):
    b = open(path, "rb").read()
    header_bytes = struct.unpack_from("<I", b, 12)[0]
    rate = struct.unpack_from("<d", b, 16)[0]
    count, columns, layout_bytes = struct.unpack_from("<III", b, 40)
    layout = b[52:52 + layout_bytes].decode().split(",")
    data = struct.unpack_from("<%dd" % (count * columns), b, header_bytes)
    rows = [dict(zip(layout, data[i * columns:(i + 1) * columns])) for i in range(count)]
    return rate, rows


def norm(r, prefix):
    return math.sqrt(sum(r[prefix + a] ** 2 for a in "xyz"))


def extremes(path, rate, rows, best):
    def keep(name, value):
        if name not in best or value > best[name][0]:
            best[name] = (value, path)
    legs, joints = ("FR", "FL", "RR", "RL"), ("abad", "hip", "knee")
    for r in rows:
        for leg in legs:
            for j in joints:
                keep("|qd| " + j + " (rad/s)", abs(r["qd_%s_%s" % (leg, j)]))
                keep("|tau_ff| (Nm)", abs(r["tau_ff_%s_%s" % (leg, j)]))
            keep("-q hip (rad)", -r["q_%s_hip" % leg])
            force = norm(r, "f_W_%s_" % leg)
            keep("|f_W| per foot (N)", force)
            keep("-f_W z (N)", -r["f_W_%s_z" % leg])
            if r["contact_" + leg] == 0:
                keep("|f_W| without contact (N)", force)
        keep("|CoM x|, |CoM y| (m)", max(abs(r["pos_W_x"]), abs(r["pos_W_y"])))
        keep("CoM z max (m)", r["pos_W_z"])
        keep("-CoM z min (m)", -r["pos_W_z"])
        keep("|rpy| (rad)", max(abs(r["rpy_" + a]) for a in "xyz"))
        keep("|vel_W| (m/s)", norm(r, "vel_W_"))
        keep("|omega_W| (rad/s)", norm(r, "omega_W_"))
    for p, q in zip(rows, rows[1:]):
        dt = q["t"] - p["t"]
        for a in "xyz":
            mean_v = 0.5 * (p["vel_W_" + a] + q["vel_W_" + a])
            keep("|dp/dt - mean v| (m/s)", abs((q["pos_W_" + a] - p["pos_W_" + a]) / dt - mean_v))
    keep("frame rate (Hz)", rate)
    keep("duration (s)", rows[-1]["t"] - rows[0]["t"])


def main():
    best = {}
    for path in sys.argv[1:]:
        rate, rows = frames(path)
        extremes(path, rate, rows, best)
    for name, (value, path) in best.items():
        print("%-28s %10.4f  %s" % (name, value, path))


if __name__ == "__main__":
    main()
