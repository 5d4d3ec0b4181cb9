name: gdin
title: Gait-driven inertial navigation dataset, 13 walks with measured footstep positions
origin: "GitHub repository mtahakoroglu/gait-driven-inertial-navigation-dataset, data/own/"
licence: MIT
citation: 'G. Cetin, M. T. Koroglu, "A New Dataset for Gait Driven Inertial Navigation", 2025 (arXiv preprint)'
folder: gdin
files: ["SensorConnectData_[0-9][0-9].csv"]
format: gdin
imus: [1]
rate: 200 # Hz (walks 31-40; walks 42-45 are 250 Hz filter output)
truth:
  kind: footsteps
  source: "<walk>.gcp.csv, the floor position of every footfall of the instrumented foot, measured on a tiled floor"
  align_stride: 3
floor: flat
published:
  - metric: footstep_error_mean_m
    per_file: {SensorConnectData_31.csv: 0.3122, SensorConnectData_32.csv: 0.5368, SensorConnectData_33.csv: 1.1683,
               SensorConnectData_36.csv: 1.2390, SensorConnectData_39.csv: 1.1105, SensorConnectData_45.csv: 1.7969}  # m
    method: PyShoe EKF with its LSTM detector; scored only where it found every stride (6 of 13 walks)
    source: the owners' output.log ("Average RMSE", a mean footstep error)
