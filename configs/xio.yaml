# The two public x-io NGIMU walks (shared/datasets/xio, 400 Hz with uneven steps, deg/s and g,
# normal walking speed) through the four algorithms, x-io's own method and the offline options. The NGIMU's ranges (+-2000 deg/s, +-16 g)
# are those of the MPU-6050's widest setting, so the walks sit in column C33. The publisher
# gives the loops as about 25 m and 60 m and reports 82 mm and 421 mm final displacement for its
# own method; n = 1 per cell, so the statistics are not computable: read walks.csv.
name: xio
description: x-io Gait-Tracking short and long walks, four algorithms, XIO and the offline options, timestamped integration
datasets:
  - kind: files
    format: xio                    # iez, xio, si or a format description file
    config: C33                    # the table column these walks appear in
    files:
      - {path: ../shared/datasets/xio/short_walk.csv, truth: {length_m: 25}}   # m (publisher: about 25 m)
      - {path: ../shared/datasets/xio/long_walk.csv, truth: {length_m: 60}}    # m (publisher: about 60 m)
# The xio format's defaults (0.0025 s step, timestamped integration, 2 s alignment, 0.1 s
# detector window) apply first; parameters given here would go over them.
algorithms:
  - {label: 9IEZ, id: 9IEZ}
  - {label: 9IEZ+MAD, id: 9IEZ+MAD}
  - {label: 15IEZ+ZARU, id: 15IEZ+ZARU}
  - {label: 15IEZ+ZARU+MAD, id: 15IEZ+ZARU+MAD}
  - {label: XIO, id: XIO}                         # the publisher's own method
  - {label: 15IEZ+ZARU+RTS, id: 15IEZ+ZARU+RTS}
  # both loops are walked on one floor:
  - {label: 15IEZ+ZARU+RTS+floor, id: 15IEZ+ZARU+RTS, parameters: {floor.level: true}}  # bool
configurations: [C33]
statistics:
  outliers: {rule: mean_sd, k: 3}  # k in standard deviations
  alpha: 0.05
  comparisons: [same_configuration]
outputs:
  dir: pdrbench-results/xio
