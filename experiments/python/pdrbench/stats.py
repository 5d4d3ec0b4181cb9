"""Statistical tests on sequences of numbers, as R computes them (the engine's stats library)."""
from ._core import stats as _stats

shapiro = _stats.shapiro
welch = _stats.welch
paired = _stats.paired
mannwhitney = _stats.mannwhitney
holm = _stats.holm

__all__ = ["shapiro", "welch", "paired", "mannwhitney", "holm"]
