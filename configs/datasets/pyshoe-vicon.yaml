name: pyshoe-vicon
title: University of Toronto foot-mounted inertial navigation dataset, the 56 VICON trials
origin: "IEEE DataPort, doi 10.21227/v1z6-9z84 (code: GitHub utiasSTARS/pyshoe); the MAT files as redistributed in GitHub mtahakoroglu/gait-driven-inertial-navigation-dataset, data/vicon/processed/"
licence: unclear (the redistributor's MIT notice; the publishers give none)
citation: 'B. Wagstaff, V. Peretroukhin, J. Kelly, "Robust Data-Driven Zero-Velocity Detection for Foot-Mounted Inertial Navigation", IEEE Sensors Journal 20(2), 957-967, 2019; dataset: "University of Toronto Foot-Mounted Inertial Navigation Dataset", IEEE DataPort, 2021, doi 10.21227/v1z6-9z84'
folder: pyshoe-vicon
files: ["*.mat"]
format: pyshoe-vicon
imus: [1]
rate: 200 # Hz
truth:
  kind: trajectory
  source: VICON foot position per IMU sample (variable gt, m, z up)
floor: uneven  # walking, running, stairs and crawling in one motion-capture area
published:
  - metric: armse_2d_m
    value: 0.054
    method: PyShoe EKF, best of five detectors, threshold tuned on each trial (best_error, mean of 56)
    source: best_error stored in each trial file (dataset README)
  - metric: armse_2d_m
    value: 0.059
    method: PyShoe EKF with SHOE, threshold tuned on each trial (trial_error[0], mean of 56)
    source: trial_error stored in each trial file (dataset README)
