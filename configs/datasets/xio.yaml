name: xio
title: x-io Gait-Tracking short and long walks (NGIMU on one foot)
origin: "GitHub repository xioTechnologies/Gait-Tracking"
url: https://github.com/xioTechnologies/Gait-Tracking/tree/ac0dbf6271d1ceb3d6ea90cec09976ec4bd9dc76  # the commit whose files the checksums below list
licence: MIT
citation: x-io Technologies, Gait-Tracking (GitHub repository xioTechnologies/Gait-Tracking)
folder: xio
files:
  - {path: long_walk.csv, truth: {length_m: 60}}   # m (the publisher's "about 60 m")
  - {path: short_walk.csv, truth: {length_m: 25}}  # m ("about 25 m")
format: xio
imus: [1]
rate: 400 # Hz, nominal (uneven steps: integrated with the timestamps)
truth:
  kind: closed_loop
  source: the walker returns to the starting point (publisher's README)
  closed_loop: true
floor: flat
published:
  - metric: final_displacement_3d_m
    per_file: {short_walk.csv: 0.082, long_walk.csv: 0.421}  # m
    method: the publisher's AHRS with zero-velocity velocity correction and per-stride drift removal
    source: the Gait-Tracking README (distance between the first and last foot position)
checksums:  # bytes and SHA-256 by pdrbench datasets --checksums xio
  - {file: long_walk.csv, bytes: 2017413, sha256: b2108b2af3ffdb54c3b91ee700cb7f8ca7564257af4207edc8dfe181bdcc6796}
  - {file: short_walk.csv, bytes: 1203193, sha256: 35abfa9b3224cb69962917e945f2dc299595c8e5a8c427f77019dc09c27710e0}
