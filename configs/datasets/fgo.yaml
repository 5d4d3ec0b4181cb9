name: fgo
title: Constrained ZUPT FGO walk, one IMU per foot with motion capture (2 min, 60 Hz)
origin: "GitHub repository Azurehappen/Constrained-ZUPT-FGO, measData/"
url: https://github.com/Azurehappen/Constrained-ZUPT-FGO/tree/792dcee57c71414208d9198bc6047309929ed3d7/measData  # the commit whose files the checksums below list
licence: MIT
citation: 'Y. Hu, W. Hu, "Constrained Factor Graph Optimization for Robust Networked Pedestrian Inertial Navigation", IEEE/ION PLANS 2025 (arXiv 2505.08229)'
folder: fgo
files: [imuMeasLeft.csv, imuMeasRight.csv]
format: fgo
imus: [1]
rate: 60 # Hz
truth:
  kind: trajectory
  source: positionGt.csv, both feet per IMU sample (m, z down; read as z up)
floor: flat
published:
  - metric: h_err_start_aligned_m
    per_file: {imuMeasRight.csv: 0.446, imuMeasLeft.csv: 1.788}  # m
    method: FGO-ZUPT, each foot alone, started from the true position and yaw 0
    source: results/statistics_report_hor.csv (H-Err R / L Mean)
  - metric: h_err_start_aligned_m
    per_file: {imuMeasRight.csv: 3.367, imuMeasLeft.csv: 1.241}  # m
    method: EKF-ZUPT, feet swapped back as the dataset README recomputes (published 1.310 / 3.338 pair each foot with the other's truth)
    source: results/results_ekf_zupt.csv against positionGt.csv (dataset README)
checksums:  # bytes and SHA-256 by pdrbench datasets --checksums fgo --with 'positionGt.csv'
  - {file: imuMeasLeft.csv, bytes: 827383, sha256: e6f6251b9d32960fda2e900e680e736063e71a91b2490ed1c643352d642fda01}
  - {file: imuMeasRight.csv, bytes: 825209, sha256: de3e2039080169d94d2cd5c0c81c89ef1908d1ea8dd045548bffc558527e7e06}
  - {file: positionGt.csv, bytes: 755521, sha256: 0abcefcdeb4cef03b2e0462f8227c6a0d227edab26ff177e7bad878a335f95c1}
