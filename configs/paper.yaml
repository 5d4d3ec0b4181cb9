# The paper's experiment (section IV, Tables III and IV): 4 algorithms x 4 MPU-6050 range
# configurations x 30 walks of a 22.1 m closed circuit, IMU 1; 3-sigma outliers removed per cell,
# Shapiro-Wilk per cell, Welch's t-tests between cells. The walks come from the embedded
# simulator (one public walk per configuration exists; the paper's 30 do not).
name: paper
description: Tables III and IV of the paper on 30 simulated walks per configuration
datasets:
  - kind: simulated
    walks: 30          # per configuration
    seed: 1            # fixed: the baseline reports/baselines/paper.json was made with it
    regime: seed       # 0.82-0.98 m/s, like the real walks
    length: 22.1       # m
    imus: [1]
algorithms:
  - {label: 9IEZ, id: 9IEZ}
  - {label: 9IEZ+MAD, id: 9IEZ+MAD}
  - {label: 15IEZ+ZARU, id: 15IEZ+ZARU}
  - {label: 15IEZ+ZARU+MAD, id: 15IEZ+ZARU+MAD}
configurations: [C00, C03, C30, C33]   # C<accel range><gyro range>: 0 = +-2 g / +-250 deg/s, 3 = +-16 g / +-2000 deg/s
statistics:
  outliers: {rule: mean_sd, k: 3}      # k in standard deviations (n - 1)
  alpha: 0.05
  comparisons:
    - same_algorithm                   # each algorithm across configurations
    - same_configuration               # each configuration across algorithms
    - {a: 15IEZ+ZARU@C03, b: 15IEZ+ZARU@C33}   # the paper finds these two equal
outputs:
  dir: pdrbench-results/paper
  figures: true
  trajectory_stride: 5                 # samples: keep every 5th point of each walk for the figures
