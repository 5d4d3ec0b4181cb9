# Parameters of the registered algorithms, in field units (the unit is beside each value).
# `pdrbench walk FILE --params configs/algorithms.yaml` applies them; `--set key=value` overrides
# one. Converted to SI in exactly one place (experiments/algorithm_config.cpp). The values below
# are the compiled defaults (engine/filters/iez_filter.hpp); tests/experiments/algorithm_params_test.cpp
# checks that they agree and that every unit written here is the parameter's unit.
# `pdrbench algorithms --parameters` lists every key with its unit and meaning.

common:
  # Reference semantics of the authors' 9IEZ (docs/methods/iez-filters.md s2-s5).
  alignment.samples: 200          # samples
  alignment.gyro_bias_from_rest: true  # bool
  stance.gyro_threshold: 0.6      # rad/s
  stance.accel_low: 9.0           # m/s^2
  stance.accel_high: 11.0         # m/s^2
  stance.window: 10               # samples
  dt: 0.01                        # s
  gravity: 9.81                   # m/s^2
  ekf.sigma_gyro: 0.01            # rad/s
  ekf.sigma_accel: 0.1            # m/s^2
  ekf.sigma_zupt: 0.01            # m/s
  # Level floor (offline option, off): 1 cm of foot-flat height repeatability, set a priori,
  # not tuned (docs/results/xio.md). smoother.rts is on in the +RTS ids, off otherwise.
  floor.level: false              # bool
  floor.sigma: 0.01               # m

15IEZ+ZARU:
  # The paper gives no values. Chosen on the 28 real recordings (14 files x 2 IMUs):
  # - gyro bias: the prior and random walk that docs/methods/iez-filters.md s6 measured as "about equal
  #   to 9IEZ"; larger priors (0.05-0.3 rad/s) let ZARU read real foot roll at stance (rates up
  #   to 0.6 rad/s pass the detector) as bias and raise median EP from 0.007 to 0.02-0.05.
  # - ZARU noise 0.1 rad/s for the same reason (0.01 rad/s made EP worse; 0.1-0.35 equal).
  # - accelerometer bias: prior 20 mg = the datasheet's +-50..80 mg zero-g offset read as 3 sigma;
  #   with it the median abs(ED) over the 28 recordings falls from 0.040 to 0.025 (9IEZ: 0.038)
  #   and median EP moves from 0.0070 to 0.0080 (9IEZ: 0.0066).
  ekf.sigma_zaru: 0.1             # rad/s
  ekf.prior_gyro_bias: 0.0001     # rad/s
  ekf.sigma_gyro_bias_rw: 0.000001  # rad/s/sqrt(s)
  ekf.prior_accel_bias: 20        # mg
  ekf.sigma_accel_bias_rw: 0.1    # mg/sqrt(s)

15IEZ+ZARU+MAD:
  ekf.sigma_zaru: 0.1             # rad/s
  ekf.prior_gyro_bias: 0.0001     # rad/s
  ekf.sigma_gyro_bias_rw: 0.000001  # rad/s/sqrt(s)
  ekf.prior_accel_bias: 20        # mg
  ekf.sigma_accel_bias_rw: 0.1    # mg/sqrt(s)
  # Paper reproduction (docs/methods/madgwick.md s2): Madgwick runs on its own (no EKF feedback);
  # with beta = 0.033 the Madgwick variants' abs(ED) reaches the size of the paper's Table IV.
  madgwick.beta: 0.033            # rad/s
  madgwick.feedback: false        # bool

9IEZ+MAD:
  madgwick.beta: 0.033            # rad/s
  madgwick.feedback: false        # bool

PYSHOE: &pyshoe
  # PyShoe's own settings (utiasSTARS/pyshoe ins_tools/INS.py), over the common ones: its fixed 1/200 s
  # step, g = 9.8029 m/s^2, Q from 0.5 m/s^2 and 0.5 deg/s.
  dt: 0.005                       # s
  gravity: 9.8029                 # m/s^2
  ekf.sigma_accel: 0.5            # m/s^2
  ekf.sigma_gyro: 0.008726646259971648  # rad/s (0.5 deg/s)
  ekf.sigma_zupt: 0.01            # m/s

PYSHOE+RTS: *pyshoe               # the same filter, smoothed
