"""One cell of Table III from Python: mean EP of 15IEZ+ZARU on 30 simulated C33 walks.

The same walks (seed 1, IMU 1), the same 3-sigma outlier rule and the same mean as
`pdrbench run configs/paper.yaml`; the script prints the cell and the p-value of Shapiro-Wilk
on what remains. Run: PYTHONPATH=build/python python3 experiments/python/examples/table3_cell.py
"""
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import pdrbench

# %% 30 walks of the 22.1 m circuit with both sensors at +-16 g / +-2000 deg/s, with their truth
walks = pdrbench.simulate("C33", walks=30, seed=1)
print(f"{len(walks)} walks of {walks[0].true_length_m} m, the first {walks[0].scalars['speed_mps']:.2f} m/s")


# %% reconstruct each walk; runs release the GIL, so the threads share the cores
def ep(rec):
    try:
        return pdrbench.run("15IEZ+ZARU", rec).metrics["EP"]
    except ValueError:  # a failed run, excluded from the statistics as in the sweep
        return np.nan


with ThreadPoolExecutor() as pool:
    values = np.array(list(pool.map(ep, walks)))
values = values[~np.isnan(values)]

# %% one pass of 3-sigma outlier removal (sd with n - 1), then the cell: mean EP
kept = values[np.abs(values - values.mean()) <= 3 * values.std(ddof=1)]
print(f"15IEZ+ZARU @ C33: mean EP {kept.mean():.5f} over {kept.size} of {values.size} walks "
      f"(Shapiro-Wilk p = {pdrbench.stats.shapiro(kept)['p']:.3f})")
