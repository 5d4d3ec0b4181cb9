# All 16 MPU-6050 range configurations (accelerometer +-2/4/8/16 g x gyroscope
# +-250/500/1000/2000 deg/s), 30 simulated walks each, the four algorithms of Table I.
name: grid
description: The four algorithms on all 16 range configurations, 30 simulated walks each
datasets:
  - kind: simulated
    walks: 30       # per configuration
    seed: 1
    regime: seed
    length: 22.1    # m
    imus: [1]
algorithms:
  - {label: 9IEZ, id: 9IEZ}
  - {label: 9IEZ+MAD, id: 9IEZ+MAD}
  - {label: 15IEZ+ZARU, id: 15IEZ+ZARU}
  - {label: 15IEZ+ZARU+MAD, id: 15IEZ+ZARU+MAD}
configurations: all
statistics:
  outliers: {rule: mean_sd, k: 3}  # k in standard deviations
  alpha: 0.05
  comparisons: [same_algorithm]
outputs:
  dir: pdrbench-results/grid
  trajectory_stride: 10            # samples
