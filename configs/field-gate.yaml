# The CI gate on the catalog's ground-truth datasets: the paper's four algorithms on
# every catalog dataset with a truth of its own (the prototype's walks, iez, have the real-walk
# gate, configs/real.yaml). `pdrbench check` compares each cell's truth figure with
# reports/baselines/field.json: ATE 2D on trajectories (pyshoe-vicon, gaitmap, fgo, pooled per
# algorithm), the mean footstep error (gdin) and the loop's final displacement (xio).
#   pdrbench run configs/field-gate.yaml --data-root DIR --out OUT && pdrbench check OUT --baseline reports/baselines/field.json
name: field-gate
description: The gate on other labs' ground truth, the paper's four algorithms
datasets:
  - {name: xio}
  - {name: pyshoe-vicon}
  - {name: gdin}
  - {name: gaitmap}
  - {name: fgo}
algorithms:
  - {label: 9IEZ, id: 9IEZ}
  - {label: 9IEZ+MAD, id: 9IEZ+MAD}
  - {label: 15IEZ+ZARU, id: 15IEZ+ZARU}
  - {label: 15IEZ+ZARU+MAD, id: 15IEZ+ZARU+MAD}
statistics:
  outliers: {rule: none}
  alpha: 0.05
  comparisons: [same_configuration]
outputs:
  dir: pdrbench-results/field-gate
  figures: false
