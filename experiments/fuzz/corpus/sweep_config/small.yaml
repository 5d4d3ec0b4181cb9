name: tiny
datasets:
  - kind: simulated
    walks: 2
    seed: 7
    regime: normal
    length: 22.1
    imus: [1, 2]
algorithms:
  - id: 9IEZ
  - label: 15IEZ+ZARU fast
    id: 15IEZ+ZARU
    parameters:
      stance.gyro_threshold: 0.5 # rad/s
      ekf.sigma_zaru: 5 # deg/s
configurations: [C00, C33]
statistics:
  outliers: {rule: mean_sd, k: 3}
  alpha: 0.05
  comparisons:
    - same_algorithm
    - {a: 9IEZ@C00, b: 9IEZ@C33}
outputs:
  dir: out/tiny
  figures: false
  trajectory_stride: 10
