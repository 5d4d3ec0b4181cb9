# PyShoe's 56 VICON trials (Wagstaff, Peretroukhin and Kelly, University of Toronto Foot-Mounted
# Inertial Navigation Dataset, IEEE DataPort doi 10.21227/v1z6-9z84), scored by PyShoe's own ARMSE
# (heading aligned at 0.8 m, mean per-sample RMS over 2 or 3 axes). PYSHOE and the paper's four
# algorithms, each with PyShoe's SHOE, ARED, AMVD and MBGTD detectors at the threshold each trial
# stores (G_<d>_opt), with the stored VICON labels, and (the paper's algorithms) with the paper's own
# detector. armse.md in the output folder has the table, the stored trial_error beside ours.
# The pyshoe-vicon format's defaults apply first: PyShoe's fixed 1/200 s step (dt 0.005 s) and the
# paper detector's 0.1 s window.
name: pyshoe-vicon
description: PyShoe's VICON trials, five algorithms x PyShoe's detectors at the stored thresholds
datasets:
  - kind: files
    format: pyshoe-vicon           # MAT v5: imu, ts, gt, zv_<d>_opt, G_<d>_opt, trial_error
    config: C33                    # a column label only: the MicroStrain's ranges are not the MPU-6050's
    files:
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-22-03.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-22-46.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-23-25.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-25-20.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-26-05.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-26-46.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-27-30.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-28-03.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-28-39.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-30-14.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-35-59.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-36-45.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-37-47.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-38-45.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-39-47.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-40-44.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-44-47.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-48-35.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-49-03.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-49-29.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-50-42.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-51-23.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-22-11-52-02.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-11-24.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-11-53.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-12-18.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-12-44.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-13-10.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-13-41.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-14-03.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-14-52.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-17-28.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-18-11.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-19-16.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-22-22.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-23-18.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-24-07.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-11-27-11-25-12.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-12-15-17-59-19.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-12-15-17-59-50.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-12-15-18-00-13.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-12-15-18-00-40.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-12-15-18-01-18.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-12-15-18-01-51.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-12-15-18-02-28.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2017-12-15-18-03-05.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2018-02-09-11-16-53.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2018-02-09-11-18-04.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2018-02-09-11-19-39.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2018-02-09-11-22-01.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2018-02-09-11-29-43.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2018-02-09-11-32-01.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2018-02-22-10-08-52.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2018-02-22-10-09-36.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2018-02-22-10-10-29.mat}
      - {path: ../shared/datasets/pyshoe-vicon/2018-02-22-10-10-56.mat}
algorithms:
  - {label: PYSHOE/shoe, id: PYSHOE, parameters: {stance.detector: shoe, stance.threshold: G_shoe_opt}}
  - {label: PYSHOE/ared, id: PYSHOE, parameters: {stance.detector: ared, stance.threshold: G_ared_opt}}
  - {label: PYSHOE/amvd, id: PYSHOE, parameters: {stance.detector: amvd, stance.threshold: G_amvd_opt}}
  - {label: PYSHOE/mbgtd, id: PYSHOE, parameters: {stance.detector: mbgtd, stance.threshold: G_mbgtd_opt}}
  - {label: PYSHOE/labels-vicon, id: PYSHOE, parameters: {stance.detector: labels, stance.labels: zv_vicon_opt}}
  - {label: 9IEZ/shoe, id: 9IEZ, parameters: {stance.detector: shoe, stance.threshold: G_shoe_opt}}
  - {label: 9IEZ/ared, id: 9IEZ, parameters: {stance.detector: ared, stance.threshold: G_ared_opt}}
  - {label: 9IEZ/amvd, id: 9IEZ, parameters: {stance.detector: amvd, stance.threshold: G_amvd_opt}}
  - {label: 9IEZ/mbgtd, id: 9IEZ, parameters: {stance.detector: mbgtd, stance.threshold: G_mbgtd_opt}}
  - {label: 9IEZ/labels-vicon, id: 9IEZ, parameters: {stance.detector: labels, stance.labels: zv_vicon_opt}}
  - {label: 9IEZ/paper, id: 9IEZ}
  - {label: 9IEZ+MAD/shoe, id: 9IEZ+MAD, parameters: {stance.detector: shoe, stance.threshold: G_shoe_opt}}
  - {label: 9IEZ+MAD/ared, id: 9IEZ+MAD, parameters: {stance.detector: ared, stance.threshold: G_ared_opt}}
  - {label: 9IEZ+MAD/amvd, id: 9IEZ+MAD, parameters: {stance.detector: amvd, stance.threshold: G_amvd_opt}}
  - {label: 9IEZ+MAD/mbgtd, id: 9IEZ+MAD, parameters: {stance.detector: mbgtd, stance.threshold: G_mbgtd_opt}}
  - {label: 9IEZ+MAD/labels-vicon, id: 9IEZ+MAD, parameters: {stance.detector: labels, stance.labels: zv_vicon_opt}}
  - {label: 9IEZ+MAD/paper, id: 9IEZ+MAD}
  - {label: 15IEZ+ZARU/shoe, id: 15IEZ+ZARU, parameters: {stance.detector: shoe, stance.threshold: G_shoe_opt}}
  - {label: 15IEZ+ZARU/ared, id: 15IEZ+ZARU, parameters: {stance.detector: ared, stance.threshold: G_ared_opt}}
  - {label: 15IEZ+ZARU/amvd, id: 15IEZ+ZARU, parameters: {stance.detector: amvd, stance.threshold: G_amvd_opt}}
  - {label: 15IEZ+ZARU/mbgtd, id: 15IEZ+ZARU, parameters: {stance.detector: mbgtd, stance.threshold: G_mbgtd_opt}}
  - {label: 15IEZ+ZARU/labels-vicon, id: 15IEZ+ZARU, parameters: {stance.detector: labels, stance.labels: zv_vicon_opt}}
  - {label: 15IEZ+ZARU/paper, id: 15IEZ+ZARU}
  - {label: 15IEZ+ZARU+MAD/shoe, id: 15IEZ+ZARU+MAD, parameters: {stance.detector: shoe, stance.threshold: G_shoe_opt}}
  - {label: 15IEZ+ZARU+MAD/ared, id: 15IEZ+ZARU+MAD, parameters: {stance.detector: ared, stance.threshold: G_ared_opt}}
  - {label: 15IEZ+ZARU+MAD/amvd, id: 15IEZ+ZARU+MAD, parameters: {stance.detector: amvd, stance.threshold: G_amvd_opt}}
  - {label: 15IEZ+ZARU+MAD/mbgtd, id: 15IEZ+ZARU+MAD, parameters: {stance.detector: mbgtd, stance.threshold: G_mbgtd_opt}}
  - {label: 15IEZ+ZARU+MAD/labels-vicon, id: 15IEZ+ZARU+MAD, parameters: {stance.detector: labels, stance.labels: zv_vicon_opt}}
  - {label: 15IEZ+ZARU+MAD/paper, id: 15IEZ+ZARU+MAD}
configurations: [C33]
statistics:
  outliers: {rule: none}
  alpha: 0.05
  comparisons: [same_configuration]
outputs:
  dir: pdrbench-results/pyshoe-vicon
  figures: false
