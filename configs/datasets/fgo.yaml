name: fgo
title: Constrained ZUPT FGO walk, one IMU per foot with motion capture (2 min, 60 Hz)
origin: "GitHub repository Azurehappen/Constrained-ZUPT-FGO, measData/"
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
