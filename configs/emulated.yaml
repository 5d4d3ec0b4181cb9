# Range emulation on real walks: each real recording made at +-2000 deg/s (C03, C13, C23, C33;
# both IMUs: 8 walks) is re-quantised and clipped as the narrower gyroscope ranges +-250, 500,
# 1000 and 2000 deg/s at +-2 g would have recorded it, so the gyro range is compared on the same
# physical walks. Only sources at least as wide as every configuration below are used.
name: emulated
description: Gyroscope range emulated on the real walks recorded at +-2000 deg/s
datasets:
  - kind: emulated
    path: ../shared/datasets/iez   # relative to the project root; --data overrides
    imus: [1, 2]
    true_length: 22.1              # m
algorithms:
  - {label: 9IEZ, id: 9IEZ}
  - {label: 9IEZ+MAD, id: 9IEZ+MAD}
  - {label: 15IEZ+ZARU, id: 15IEZ+ZARU}
  - {label: 15IEZ+ZARU+MAD, id: 15IEZ+ZARU+MAD}
configurations: [C00, C01, C02, C03]
statistics:
  outliers: {rule: mean_sd, k: 3}  # k in standard deviations
  alpha: 0.05
  comparisons: [same_algorithm, same_configuration]
outputs:
  dir: pdrbench-results/emulated
