#!/usr/bin/env python3
"""Planted feet roll: how far each foot sphere's centre moves while its foot is on the ground.

Reads a run CSV of `sim_jump --trajectory F.traj --log run.csv` (docs/simulation.md) and, for the front-right and
rear-right legs, prints every N-th sample between T0 and T1 (s, plan time): the foot centre's displacement in W
(from B, the pitch and the hip and knee angles: sagittal kinematics of jump/leg_kinematics.h) since T0, and
r * dphi, the displacement a sphere of radius r rolling without slip would have (phi = pitch - hip - knee, the
shank's turn about +y). Sagittal families only (roll and ab/ad ignored).

  foot_roll.py run.csv [--robot config/robot/mini_cheetah.yaml] [--from 0] [--to 0.66] [--every 20]
"""
import argparse
import csv
import math
import re


def robot_geometry(path):
    text = open(path).read()
    def number(key):
        return float(re.search(r'^%s:\s*([-0-9.eE+]+)' % key, text, re.M).group(1))
    hip_x = float(re.search(r'^hip_offset:\s*\[\s*([-0-9.eE+]+)', text, re.M).group(1))
    return number('thigh_link_length'), number('shank_link_length'), hip_x, number('foot_radius')


def foot_centre(row, leg, l1, l2, hip_x):
    pitch = float(row['rotation'])
    q1, q2 = float(row['q_%s_hip' % leg]), float(row['q_%s_knee' % leg])
    x = l1 * math.sin(q1) + l2 * math.sin(q1 + q2) + (hip_x if leg[0] == 'F' else -hip_x)
    z = -(l1 * math.cos(q1) + l2 * math.cos(q1 + q2))
    wx = float(row['x']) + x * math.cos(pitch) + z * math.sin(pitch)
    wz = float(row['z']) - x * math.sin(pitch) + z * math.cos(pitch)
    return wx, wz, pitch - q1 - q2


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('csv')
    ap.add_argument('--robot', default='config/robot/mini_cheetah.yaml')
    ap.add_argument('--from', dest='t0', type=float, default=0.0)
    ap.add_argument('--to', dest='t1', type=float, default=0.66)
    ap.add_argument('--every', type=int, default=20)
    a = ap.parse_args()
    l1, l2, hip_x, radius = robot_geometry(a.robot)
    start, k = None, 0
    for row in csv.DictReader(open(a.csv)):
        t = float(row['t'])
        if t < a.t0 or t > a.t1:
            continue
        feet = {leg: foot_centre(row, leg, l1, l2, hip_x) for leg in ('FR', 'RR')}
        start = start or feet
        k += 1
        if k % a.every:
            continue
        cells = ['%s on ground %s: centre dx %+.4f dz %+.4f m, r dphi %+.4f m' % (
            leg, row['contact_' + leg], f[0] - start[leg][0], f[1] - start[leg][1], radius * (f[2] - start[leg][2]))
            for leg, f in feet.items()]
        print('%.3f  ' % t + '  |  '.join(cells))


if __name__ == '__main__':
    main()
