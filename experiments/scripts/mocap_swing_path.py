#!/usr/bin/python3
"""The true foot's horizontal path in swing, from motion capture (docs/results/simulator.md, the path length).

Per swing (one stance run to the next; stance = horizontal marker speed below 0.1 m/s for at
least 50 ms, after a 4th-order 20 Hz zero-phase low-pass that removes marker jitter but keeps the
foot's motion, which lies below about 10 Hz):

  ratio      horizontal path length from mid-stance to mid-stance / footprint chord (the
             distance between the two stance means)
  lateral    range of the position across the chord (max - min) [m]
  back_toe   largest excursion behind the first footprint along the chord (toe-off) [m]
  over_heel  largest excursion beyond the second footprint along the chord (heel strike) [m]
  backward   total backward travel along the chord within the stride (sum of negative steps) [m]

Sources (their READMEs give the origins): the University of Toronto foot-mounted inertial
navigation dataset, VICON trials (Wagstaff, Peretroukhin, Kelly), foot position at 200 Hz; and
gaitmap's example walk (Kuederle et al.), heel, toe and fifth-metatarsal markers at 100 Hz.

Then the heel-strike transient the shoe IMUs of gaitmap's walk (204.8 Hz) record around each
initial contact of its motion-capture events: the content above 30 Hz (4th-order zero-phase
high-pass), peak per axis in [-50, +100] ms, and its width (samples above half the peak norm).

Usage: /usr/bin/python3 experiments/scripts/mocap_swing_path.py [DATASETS_DIR] [--estimates CSV...]
(default ../shared/datasets). Needs numpy and scipy (Debian's python3), nothing the build needs.
--estimates: the same figures on 9IEZ's ZUPT paths of prototype-format walks (real or simulated,
both IMUs), with the pdrbench module (PYTHONPATH=build/python), for comparison with the truth.
--truth JSON...: the same figures on the simulator's true sensor paths (`pdrbench simulate`'s
.truth.json files, 100 Hz).
"""
import csv
import os
import sys

import numpy as np
import scipy.io as sio
from scipy.signal import butter, filtfilt

STANCE_SPEED = 0.1   # m/s
MIN_STANCE_S = 0.05  # s
CUTOFF_HZ = 20.0


def smooth(p, fs):
    b, a = butter(4, CUTOFF_HZ / (fs / 2))
    return filtfilt(b, a, p, axis=0)


def stance_runs(p, fs):
    v = np.linalg.norm(np.gradient(p[:, :2], axis=0), axis=1) * fs
    still = v < STANCE_SPEED
    runs, k, n = [], 0, len(still)
    while k < n:
        if still[k]:
            j = k
            while j < n and still[j]:
                j += 1
            if j - k >= MIN_STANCE_S * fs:
                runs.append((k, j))
            k = j
        else:
            k += 1
    return runs


def strides(p, fs, jump_ok):
    """Per-stride figures of one horizontal track p (N x 2, m)."""
    out = []
    runs = stance_runs(p, fs)
    for (b0, e0), (b1, e1) in zip(runs, runs[1:]):
        m0, m1 = (b0 + e0) // 2, (b1 + e1) // 2
        if not jump_ok(m0, m1):
            continue
        P0, P1 = p[b0:e0, :2].mean(axis=0), p[b1:e1, :2].mean(axis=0)
        chord = np.linalg.norm(P1 - P0)
        if not 0.5 <= chord <= 2.0 or (b1 - e0) / fs > 1.5:
            continue  # shuffles, turns on the spot, pauses
        u = (P1 - P0) / chord
        n = np.array([-u[1], u[0]])
        seg = p[m0:m1 + 1, :2]
        s, c = (seg - P0) @ u, (seg - P0) @ n
        ds = np.diff(s)
        out.append(dict(
            ratio=np.sum(np.linalg.norm(np.diff(seg, axis=0), axis=1)) / chord,
            heading=np.arctan2(u[1], u[0]), chord=chord, lateral=c.max() - c.min(), back_toe=max(0.0, -s.min()),
            over_heel=max(0.0, s.max() - chord), backward=-ds[ds < 0].sum(),
            cross=np.abs(np.diff(c)).sum(), vertical=np.abs(np.diff(p[m0:m1 + 1, 2])).sum() if p.shape[1] > 2 else np.nan))
    # Straight strides: the chord turns less than 15 deg from the strides before and after.
    h = [s['heading'] for s in out]
    turn = lambda a, b: abs((a - b + np.pi) % (2 * np.pi) - np.pi)
    for k, s in enumerate(out):
        s['straight'] = 0 < k < len(out) - 1 and max(turn(h[k], h[k - 1]), turn(h[k], h[k + 1])) < np.radians(15)
    return out


def pyshoe(root):
    d = os.path.join(root, 'pyshoe-vicon')
    files = sorted(f for f in os.listdir(d) if f.endswith('.mat'))
    res = []
    for i, f in enumerate(files, 1):
        if 47 <= i <= 56:  # crawling and shuffling trials (README "Motions")
            continue
        m = sio.loadmat(os.path.join(d, f))
        gt = m['gt']
        speed = np.sum(np.linalg.norm(np.diff(gt[:, :2], axis=0), axis=1)) / (m['ts'][0, -1] - m['ts'][0, 0])
        if speed > 1.15:  # running (README: the fastest trials, 1.2-1.55 m/s)
            continue
        jumps = np.linalg.norm(np.diff(gt, axis=0), axis=1) > 0.1
        cum = np.concatenate([[0], np.cumsum(jumps)])
        res += strides(smooth(gt, 200.0), 200.0, lambda a, b: cum[b] == cum[a])
    return res


def gaitmap(root):
    path = os.path.join(root, 'gaitmap', 'mocap_sample.csv')
    with open(path) as fh:
        rows = list(csv.reader(fh))
    names, axes = rows[0], rows[1]
    data = np.array([[float(x) for x in r[1:]] for r in rows[2:]]) / 1000.0  # mm -> m
    res = {}
    for marker in ('TOE', 'FM5', 'FCC'):
        res[marker] = []
        for side in 'LR':
            cols = [j - 1 for j in range(1, len(names)) if names[j] == f'{side}_{marker}']
            cols = sorted(cols, key=lambda j: axes[j + 1])
            res[marker] += strides(smooth(data[:, cols], 100.0), 100.0, lambda a, b: True)
    return res


def impact(root):
    """Median per foot of the heel-strike transient above 30 Hz (gaitmap's foot frame)."""
    d = os.path.join(root, 'gaitmap')
    with open(os.path.join(d, 'imu_sample.csv')) as fh:
        rows = list(csv.reader(fh))
    sensors, axes = rows[0], rows[1]
    data = np.array([[float(x) for x in r[1:]] for r in rows[2:]])
    with open(os.path.join(d, 'stride_events_sample.csv')) as fh:
        events = list(csv.DictReader(fh))
    fs = 204.8
    b, a = butter(4, 30.0 / (fs / 2), 'high')
    for side in ('left', 'right'):
        cols = lambda kind: [j - 1 for j in range(1, len(sensors)) if sensors[j] == side + '_sensor' and axes[j].startswith(kind)]
        acc, gyr = filtfilt(b, a, data[:, cols('acc')], axis=0), filtfilt(b, a, data[:, cols('gyr')], axis=0)
        pa, pg, width = [], [], []
        for e in events:
            if e['foot'] != side:
                continue
            ic = int(float(e['ic']))
            w = slice(ic - 10, ic + 21)
            pa.append(np.abs(acc[w]).max(axis=0) / 9.81)
            pg.append(np.abs(gyr[w]).max(axis=0))
            n = np.linalg.norm(acc[w], axis=1)
            width.append((n > 0.5 * n.max()).sum() / fs * 1e3)
        print(f'gaitmap {side} shoe IMU, heel strike above 30 Hz ({len(pa)} strikes, medians): '
              f'accel x y z {np.round(np.median(pa, axis=0), 2)} g, gyro x y z {np.round(np.median(pg, axis=0), 0)} deg/s, '
              f'width {np.median(width):.1f} ms')


def report(name, st):
    straight = [s for s in st if s['straight']]
    if straight and len(straight) < len(st):
        report(name + ', straight strides', straight)
    if not st:
        print(f'{name}: no strides')
        return
    keys = ['ratio', 'chord', 'lateral', 'back_toe', 'over_heel', 'backward', 'cross', 'vertical']
    print(f'{name}: {len(st)} strides; median [p10, p90]')
    for k in keys:
        v = np.array([s[k] for s in st])
        print(f'  {k:10s} {np.median(v):8.4f} [{np.percentile(v, 10):.4f}, {np.percentile(v, 90):.4f}]')


def estimates(files):
    import pdrbench
    res = []
    for f in files:
        for imu in (1, 2):
            r = pdrbench.run('9IEZ', pdrbench.load(f, imu=imu))
            res += strides(np.asarray(r.position), 100.0, lambda a, b: True)
    report(f'9IEZ ZUPT paths of {len(files)} files (100 Hz, both IMUs)', res)


def truths(files):
    import json
    res = []
    for f in files:
        with open(f) as fh:
            rows = np.array(json.load(fh)['trajectory']['rows'])
        res += strides(smooth(rows[:, 1:4], 100.0), 100.0, lambda a, b: True)
    report(f'simulated true sensor paths of {len(files)} walks (100 Hz)', res)


def main():
    args = sys.argv[1:]
    if '--truth' in args:
        truths(args[args.index('--truth') + 1:])
        return
    if '--estimates' in args:
        k = args.index('--estimates')
        estimates(args[k + 1:])
        return
    root = args[0] if args else os.path.join('..', 'shared', 'datasets')
    report('pyshoe-vicon (VICON foot position, 200 Hz, walking trials)', pyshoe(root))
    for marker, st in gaitmap(root).items():
        report(f'gaitmap {marker} marker (100 Hz, both feet)', st)
    impact(root)


if __name__ == '__main__':
    main()
