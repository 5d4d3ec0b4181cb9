# The adaptive detector's one setting, stance.adaptive_offset (decades above the recording's
# per-stride minima of log10 SHOE; docs/methods/adaptive-detector.md), swept on the datasets
# with a trajectory truth. The shipped value 0.5 was fixed before these runs; armse.md's
# protocol table gives, per entry, the figure at it (i), the best single offset (ii), the offset
# chosen without the scored recording and without the scored dataset (iii), and the per-walk
# oracle (iv). ATE 2D (after a yaw + offset fit) is the figure every one of these datasets has.
# `pdrbench run configs/adaptive-offset.yaml --threads 2` (about a minute).
name: adaptive-offset
description: the adaptive detector's offset on pyshoe-vicon, gaitmap and fgo, four protocols
datasets:
  - {name: pyshoe-vicon}
  - {name: gaitmap}
  - {name: fgo}
algorithms:
  - label: 15IEZ+ZARU+RTS/adaptive
    id: 15IEZ+ZARU+RTS
    parameters: {stance.detector: adaptive}
    grid: {stance.adaptive_offset: &offset [0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5]}   # decades
    best_by: ate_2d   # m
  - label: PYSHOE+RTS/adaptive
    id: PYSHOE+RTS
    parameters: {stance.detector: adaptive}
    grid: {stance.adaptive_offset: *offset}   # decades
    best_by: ate_2d   # m
  - label: 9IEZ+MAD/adaptive
    id: 9IEZ+MAD
    parameters: {stance.detector: adaptive}
    grid: {stance.adaptive_offset: *offset}   # decades
    best_by: ate_2d   # m
statistics:
  outliers: {rule: none}
  all_pairs: false
  comparisons: []
outputs:
  dir: pdrbench-results/adaptive-offset
  figures: false
