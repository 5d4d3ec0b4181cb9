name: xio
title: x-io Gait-Tracking short and long walks (NGIMU on one foot)
origin: "GitHub repository xioTechnologies/Gait-Tracking"
licence: MIT
citation: x-io Technologies, Gait-Tracking (GitHub repository xioTechnologies/Gait-Tracking)
folder: xio
files:
  - {path: short_walk.csv, true_length: 25}  # m, the publisher's "about 25 m"
  - {path: long_walk.csv, true_length: 60}   # m, "about 60 m"
format: xio
imus: [1]
rate: 400 # Hz, nominal (uneven steps: integrated with the timestamps)
ground_truth:
  kind: closed_loop
  source: the walker returns to the starting point (publisher's README)
closed_loop: true
flat_floor: true
published:
  - metric: final_displacement_3d_m
    per_file: {short_walk.csv: 0.082, long_walk.csv: 0.421}  # m
    method: the publisher's AHRS with zero-velocity velocity correction and per-stride drift removal
    source: the Gait-Tracking README (distance between the first and last foot position)
