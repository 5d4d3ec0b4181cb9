# A parameter sweep, the example for sharded runs (docs/usage/cluster-sweeps.md): the stance detector's
# gyro threshold x Madgwick's gain, over 100 simulated walks of each of the 16 range
# configurations: 12 labelled algorithms x 1600 walks = 19,200 walk runs. An algorithm id may
# appear under several labels with different parameters; each label is one row of the tables.
#   pdrbench run configs/sweep-example.yaml --shard 1/8 --out parts/1   (one shard per node)
#   pdrbench merge parts/* --out pdrbench-results/sweep-example
name: sweep-example
description: stance gyro threshold x Madgwick beta, 9IEZ and 9IEZ+MAD, 16 configurations x 100 walks
datasets:
  - kind: simulated
    walks: 100        # per configuration
    seed: 7
    regime: seed      # 0.82-0.98 m/s, like the real walks
    length: 22.1      # m
    imus: [1]
algorithms:
  - label: 9IEZ w0.3
    id: 9IEZ
    parameters:
      stance.gyro_threshold: 0.3   # rad/s
  - label: 9IEZ w0.6
    id: 9IEZ
    parameters:
      stance.gyro_threshold: 0.6   # rad/s
  - label: 9IEZ w1.0
    id: 9IEZ
    parameters:
      stance.gyro_threshold: 1.0   # rad/s
  - label: MAD w0.3 b0.01
    id: 9IEZ+MAD
    parameters:
      stance.gyro_threshold: 0.3   # rad/s
      madgwick.beta: 0.01          # rad/s
  - label: MAD w0.3 b0.033
    id: 9IEZ+MAD
    parameters:
      stance.gyro_threshold: 0.3   # rad/s
      madgwick.beta: 0.033          # rad/s
  - label: MAD w0.3 b0.1
    id: 9IEZ+MAD
    parameters:
      stance.gyro_threshold: 0.3   # rad/s
      madgwick.beta: 0.1          # rad/s
  - label: MAD w0.6 b0.01
    id: 9IEZ+MAD
    parameters:
      stance.gyro_threshold: 0.6   # rad/s
      madgwick.beta: 0.01          # rad/s
  - label: MAD w0.6 b0.033
    id: 9IEZ+MAD
    parameters:
      stance.gyro_threshold: 0.6   # rad/s
      madgwick.beta: 0.033          # rad/s
  - label: MAD w0.6 b0.1
    id: 9IEZ+MAD
    parameters:
      stance.gyro_threshold: 0.6   # rad/s
      madgwick.beta: 0.1          # rad/s
  - label: MAD w1.0 b0.01
    id: 9IEZ+MAD
    parameters:
      stance.gyro_threshold: 1.0   # rad/s
      madgwick.beta: 0.01          # rad/s
  - label: MAD w1.0 b0.033
    id: 9IEZ+MAD
    parameters:
      stance.gyro_threshold: 1.0   # rad/s
      madgwick.beta: 0.033          # rad/s
  - label: MAD w1.0 b0.1
    id: 9IEZ+MAD
    parameters:
      stance.gyro_threshold: 1.0   # rad/s
      madgwick.beta: 0.1          # rad/s
configurations: all
statistics:
  outliers: {rule: mean_sd, k: 3}   # k in standard deviations (n - 1)
  alpha: 0.05
  comparisons: [same_configuration]
outputs:
  dir: pdrbench-results/sweep-example
  figures: false                    # 12 panels x 1600 overlaid walks would be unreadable
