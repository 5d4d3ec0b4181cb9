# Threshold search as PyShoe's run_threshold_optimization.py does it, here for PYSHOE with SHOE on
# the first eight VICON trials: the grid expands into one labelled run per value, and armse.md (and
# tables.md) list per trial the value with the smallest unrounded figure named by best_by (any
# ground-truth figure: armse_2d, armse_3d, ate_2d, ...; exact ties to the later value; PyShoe itself
# compares 2-D ARMSE rounded to mm).
name: pyshoe-grid
description: PYSHOE's SHOE threshold searched on a log grid, best value per trial
datasets:
  - kind: files
    format: pyshoe-vicon
    config: C33                    # a column label only
    files:
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-22-03.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-22-46.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-23-25.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-25-20.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-26-05.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-26-46.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-27-30.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-28-03.mat}
algorithms:
  - label: PYSHOE/shoe
    id: PYSHOE
    parameters: {stance.detector: shoe}
    grid: {stance.threshold: {from: 1e6, to: 1e9, count: 13, scale: log}}   # 1 (SHOE is dimensionless)
    best_by: armse_2d  # m
configurations: [C33]
statistics:
  outliers: {rule: none}
  comparisons: [same_configuration]
outputs:
  dir: pdrbench-results/pyshoe-grid
  figures: false
