# The real walks of the prototype (shared/datasets/iez: one walk per configuration, two IMUs in
# one box), grouped by configuration. Both IMUs count as walks, so each cell holds n = 2:
# Shapiro-Wilk is not computable and Welch's test has little power. Override the folder with
# `pdrbench run configs/real.yaml --data DIR`.
name: real
description: The 14 public walks of the prototype, both IMUs, by configuration
datasets:
  - kind: real
    path: ../shared/datasets/iez   # relative to the project root
    imus: [1, 2]
    true_length: 22.1              # m
algorithms:
  - {label: 9IEZ, id: 9IEZ}
  - {label: 9IEZ+MAD, id: 9IEZ+MAD}
  - {label: 15IEZ+ZARU, id: 15IEZ+ZARU}
  - {label: 15IEZ+ZARU+MAD, id: 15IEZ+ZARU+MAD}
configurations: [C00, C01, C02, C03, C10, C11, C13, C20, C22, C23, C30, C31, C32, C33]  # the 14 recorded
statistics:
  outliers: {rule: mean_sd, k: 3}  # k in standard deviations
  alpha: 0.05
  comparisons: [same_configuration]
outputs:
  dir: pdrbench-results/real
