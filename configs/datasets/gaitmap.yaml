name: gaitmap
title: gaitmap example walk, two foot IMUs with motion capture (20 m out and back)
origin: "GitHub repository mad-lab-fau/gaitmap, folder example_data/"
licence: MIT (the repository's non-gaitmap_mad part)
citation: 'A. Küderle et al., "Gaitmap - An Open Ecosystem for IMU-Based Human Gait Analysis and Algorithm Benchmarking", IEEE Open Journal of Engineering in Medicine and Biology 5, 163-172, 2024, doi 10.1109/OJEMB.2024.3356791'
folder: gaitmap
files: [imu_sample.csv]
format: gaitmap
imus: [1, 2]  # 1 = left_sensor, 2 = right_sensor
rate: 204.8 # Hz
truth:
  kind: trajectory
  source: mocap_sample.csv, the toe marker of each foot at 100 Hz (mm, z up), the marker the owners score
floor: flat
published:
  - metric: max_dist_error_m
    value: 0.102
    method: gaitmap RtsKalman with SHOE, threshold grid-searched on this walk (mean of both feet)
    source: gaitmap examples/trajectory_reconstruction/zupt_dependency.py, asserted in its tests
