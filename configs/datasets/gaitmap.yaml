name: gaitmap
title: gaitmap example walk, two foot IMUs with motion capture (20 m out and back)
origin: "GitHub repository mad-lab-fau/gaitmap, folder example_data/"
url: https://github.com/mad-lab-fau/gaitmap/tree/05ad9716161cdfeb4ba9fcb28eb796df0420e48d/example_data  # the commit whose files the checksums below list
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
checksums:  # bytes and SHA-256 by pdrbench datasets --checksums gaitmap --with 'mocap_sample.csv'
  - {file: imu_sample.csv, bytes: 1836065, sha256: fdb91f0a1e58b1ac518a324d38c9177de6c4388137c1b1683e4a72460873bfd7}
  - {file: mocap_sample.csv, bytes: 1161037, sha256: e27e89a75b38cb53520385eb252786c951a74a8f4a3d252322330ab672f6c00e}
