// pdrbench._core.stats: the statistical tests.
#include "experiments/python/bindings.hpp"

namespace pdr::python {

// ---- statistics --------------------------------------------------------------------------

py::dict welch_dict(const stats::WelchResult& r) {
  return py::dict("n_a"_a = r.n_a, "n_b"_a = r.n_b, "mean_a"_a = r.mean_a, "mean_b"_a = r.mean_b, "t"_a = r.t,
                  "df"_a = r.df, "p"_a = r.p, "p_less"_a = r.p_less, "p_greater"_a = r.p_greater, "ci_low"_a = r.ci_low,
                  "ci_high"_a = r.ci_high, "conf_level"_a = r.conf_level);
}

void bind_stats(py::module_& m) {
  m.def(
      "shapiro",
      [](const std::vector<double>& x) {
        const auto r = stats::shapiro_wilk(x);
        return py::dict("n"_a = r.n, "W"_a = r.W, "p"_a = r.p);
      },
      "x"_a, "Shapiro-Wilk normality test (Royston's AS R94, as R's shapiro.test); 3 to 5000 values.");
  m.def(
      "welch",
      [](const std::vector<double>& a, const std::vector<double>& b, double conf_level) {
        return welch_dict(stats::welch_t_test(a, b, conf_level));
      },
      "a"_a, "b"_a, "conf_level"_a = 0.95,
      "Welch two-sample t-test (R's t.test(a, b)); the interval is of mean_a - mean_b.");
  m.def(
      "paired",
      [](const std::vector<double>& a, const std::vector<double>& b, double conf_level) {
        if (a.size() != b.size())
          throw py::value_error("paired t-test needs as many values in a (" + std::to_string(a.size()) + ") as in b (" +
                                std::to_string(b.size()) + ")");
        const auto r = stats::paired_t_test(a, b, conf_level);
        return py::dict("n"_a = r.n, "mean_diff"_a = r.mean_diff, "t"_a = r.t, "df"_a = r.df, "p"_a = r.p,
                        "ci_low"_a = r.ci_low, "ci_high"_a = r.ci_high, "conf_level"_a = r.conf_level);
      },
      "a"_a, "b"_a, "conf_level"_a = 0.95, "Paired t-test of a - b (R's t.test(a, b, paired = TRUE)).");
  m.def(
      "mannwhitney",
      [](const std::vector<double>& a, const std::vector<double>& b) {
        const auto r = stats::mann_whitney_u(a, b);
        return py::dict("n_a"_a = r.n_a, "n_b"_a = r.n_b, "U"_a = r.U, "p"_a = r.p);
      },
      "a"_a, "b"_a,
      "Mann-Whitney U, normal approximation with tie and continuity correction (R's wilcox.test(exact = FALSE)).");
  m.def(
      "holm", [](const std::vector<double>& p) { return stats::holm_adjust(p); }, "p"_a,
      "Holm's step-down adjusted p-values in input order (R's p.adjust(p, 'holm')).");
}

}  // namespace pdr::python
