#include "experiments/score.hpp"

#include "experiments/pyshoe_truth.hpp"

namespace pdr::experiments {

Score score(const datasets::Recording& rec, const engine::RunResult& run, const engine::FootstepSettings& footsteps,
            TruthPaths* paths) {
  Score s;
  s.walk = engine::compute_metrics(run.n_pos, rec.true_length_m);
  s.stance_fraction = rec.samples.empty()
                          ? 0.0
                          : static_cast<double>(run.diag.stance_samples) / static_cast<double>(rec.samples.size());
  s.pyshoe = pyshoe_truth_score(rec, run);
  s.truth = truth_figures(rec, run, s.walk, s.pyshoe, footsteps, paths);
  return s;
}

}  // namespace pdr::experiments
