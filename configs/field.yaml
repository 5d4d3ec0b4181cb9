# Every registered algorithm on every dataset of the catalog (configs/datasets/), each in its
# owners' metric, beside the figures they published. The files are found below the data root:
# `pdrbench run configs/field.yaml --data-root DIR` (or PDR_DATA_ROOT; default
# ../shared/datasets relative to the working folder); `pdrbench datasets` lists what is found.
# Each dataset's format brings its own step, alignment length and detector window.
name: field
description: Other labs' foot-mounted datasets with ground truth, every algorithm
datasets:
  - {name: iez}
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
  - {label: ZVR, id: ZVR}
  - {label: PYSHOE, id: PYSHOE}
  - {label: PYSHOE+RTS, id: PYSHOE+RTS}
  - {label: GAITMAP, id: GAITMAP}
  - {label: XIO, id: XIO}
  - {label: 9IEZ+RTS, id: 9IEZ+RTS}
  - {label: 15IEZ+ZARU+RTS, id: 15IEZ+ZARU+RTS}
  - {label: 15IEZ+ZARU+RTS+floor, id: 15IEZ+ZARU+RTS, parameters: {floor.level: true}}
  # The adaptive detector on every ZUPT algorithm (XIO has its own detector), one setting for
  # every dataset: docs/methods/adaptive-detector.md, docs/results/protocols.md.
  - {label: 9IEZ/adaptive, id: 9IEZ, parameters: {stance.detector: adaptive}}
  - {label: 9IEZ+MAD/adaptive, id: 9IEZ+MAD, parameters: {stance.detector: adaptive}}
  - {label: 15IEZ+ZARU/adaptive, id: 15IEZ+ZARU, parameters: {stance.detector: adaptive}}
  - {label: 15IEZ+ZARU+MAD/adaptive, id: 15IEZ+ZARU+MAD, parameters: {stance.detector: adaptive}}
  - {label: ZVR/adaptive, id: ZVR, parameters: {stance.detector: adaptive}}
  - {label: PYSHOE/adaptive, id: PYSHOE, parameters: {stance.detector: adaptive}}
  - {label: PYSHOE+RTS/adaptive, id: PYSHOE+RTS, parameters: {stance.detector: adaptive}}
  - {label: 9IEZ+RTS/adaptive, id: 9IEZ+RTS, parameters: {stance.detector: adaptive}}
  - {label: 15IEZ+ZARU+RTS/adaptive, id: 15IEZ+ZARU+RTS, parameters: {stance.detector: adaptive}}
  - {label: GAITMAP/adaptive, id: GAITMAP, parameters: {stance.detector: adaptive}}
statistics:
  outliers: {rule: none}
  alpha: 0.05
  comparisons: [same_configuration]
outputs:
  dir: pdrbench-results/field
  figures: true
  trajectory_stride: 5   # samples: keep every 5th point of each walk for the figures
