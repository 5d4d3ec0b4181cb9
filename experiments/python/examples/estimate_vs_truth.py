"""Two algorithms on a trial with a trajectory truth: a table of their figures and a plot of both
estimates on the truth, in the truth's own frame, with no alignment written here.

Run from the checkout, with a trial of the catalog's datasets (gaitmap's walk, a PyShoe VICON
trial, ...) and where to save the plot:
  PYTHONPATH=build/python python3 experiments/python/examples/estimate_vs_truth.py \\
      ../shared/datasets/gaitmap/imu_sample.csv estimate_vs_truth.png
The figures are also written beside the plot (same name, .csv).
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display needed: the plot goes to a file
import matplotlib.pyplot as plt  # noqa: E402
import pandas  # noqa: E402

import pdrbench  # noqa: E402

trial = sys.argv[1]
png = Path(sys.argv[2] if len(sys.argv) > 2 else "estimate_vs_truth.png")

# %% the trial, in the format its columns fit, with the truth its dataset ships
recording = pdrbench.load(trial)
truth = recording.truth
print(recording, truth, sep="\n")

# %% two algorithms, each an object holding its settings (sklearn-style get_params / set_params)
algorithms = [pdrbench.Algorithm("15IEZ+ZARU+RTS"), pdrbench.Algorithm("PYSHOE")]
results = {a.algorithm: a.run(recording) for a in algorithms}

# %% one row per algorithm: the figures the run computed against the truth
table = pandas.DataFrame({name: {"distance_m": r.metrics["distance_m"],
                                 **{k: v for k, v in r.metrics["ground_truth"].items() if k != "kind"}}
                          for name, r in results.items()}).T
table.index.name = "algorithm"
print(table.to_string(float_format="{:.4f}".format))
table.to_csv(png.with_suffix(".csv"), float_format="%.17g")  # exact doubles

# %% each estimate moved onto the truth by the ATE's own yaw and offset (Result.aligned)
fig, ax = plt.subplots(figsize=(7, 6))
ax.plot(truth.position[:, 0], truth.position[:, 1], color="black", linewidth=2.5, label="truth")
for name, result in results.items():
    aligned = result.aligned()
    ate = result.metrics["ground_truth"]["ate_2d_m"]
    ax.plot(aligned["pos_x_m"], aligned["pos_y_m"], linewidth=1.2, label=f"{name} (ATE 2D {ate:.3f} m)")
ax.set_aspect("equal", adjustable="datalim")
ax.set_xlabel("x [m]")
ax.set_ylabel("y [m]")
ax.set_title(f"{recording.id}\n{truth.frame}", fontsize=8)
ax.legend()
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"saved {png}")
