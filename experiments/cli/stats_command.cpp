// pdrbench stats {shapiro, welch, paired, wilcoxon, mannwhitney}: the statistics of stats/ on columns of
// numbers, one JSON object on stdout, so results can be checked against R.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "datasets/input_error.hpp"
#include "datasets/formats/number_list.hpp"
#include "experiments/cli/commands.hpp"
#include "stats/nonparametric.hpp"
#include "stats/shapiro_wilk.hpp"
#include "stats/t_tests.hpp"

namespace pdr::cli {

namespace {

using Json = nlohmann::ordered_json;

/// The numbers of `path`; InputError naming the file when it holds fewer than `min_count`.
std::vector<double> read_column(const std::string& path, std::size_t min_count, const char* test) {
  auto values = datasets::read_number_list(path);
  if (values.size() < min_count)
    throw datasets::InputError(path, 0,
                               std::string(test) + " needs at least " + std::to_string(min_count) +
                                   (min_count == 1 ? " value" : " values") + ", found " +
                                   std::to_string(values.size()));
  return values;
}

/// Runs `test`, turning the statistics' std::invalid_argument into a message naming the files.
template <typename F>
auto naming_files(const std::string& files, F&& test) {
  try {
    return test();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(files + ": " + e.what());
  }
}

void print(const Json& j) { std::cout << j.dump() << "\n"; }

void run_shapiro(const std::string& file) {
  const auto x = read_column(file, 3, "Shapiro-Wilk");
  if (x.size() > 5000)
    throw datasets::InputError(file, 0,
                               "Shapiro-Wilk is defined for at most 5000 values, found " + std::to_string(x.size()));
  const auto r = naming_files(file, [&] { return stats::shapiro_wilk(x); });
  print(Json{{"n", r.n}, {"W", r.W}, {"p", r.p}});
}

void run_welch(const std::string& file_a, const std::string& file_b) {
  const auto a = read_column(file_a, 2, "Welch t-test"), b = read_column(file_b, 2, "Welch t-test");
  const auto r = naming_files(file_a + ", " + file_b, [&] { return stats::welch_t_test(a, b, 0.95); });
  print(Json{{"n_a", r.n_a},
             {"n_b", r.n_b},
             {"mean_a", r.mean_a},
             {"mean_b", r.mean_b},
             {"t", r.t},
             {"df", r.df},
             {"p", r.p},
             {"ci_low", r.ci_low},
             {"ci_high", r.ci_high}});
}

/// Both columns of a paired test; they must be of the same length.
std::pair<std::vector<double>, std::vector<double>> read_pairs(const std::string& file_a, const std::string& file_b,
                                                               std::size_t min_count, const char* test) {
  auto a = read_column(file_a, min_count, test), b = read_column(file_b, min_count, test);
  if (a.size() != b.size())
    throw std::invalid_argument(std::string(test) + " needs as many values in " + file_a + " (" +
                                std::to_string(a.size()) + ") as in " + file_b + " (" + std::to_string(b.size()) + ")");
  return {std::move(a), std::move(b)};
}

void run_paired(const std::string& file_a, const std::string& file_b) {
  const auto [a, b] = read_pairs(file_a, file_b, 2, "paired t-test");
  const auto r = naming_files(file_a + ", " + file_b, [&, &x = a, &y = b] { return stats::paired_t_test(x, y, 0.95); });
  print(Json{{"n", r.n}, {"mean_diff", r.mean_diff}, {"t", r.t}, {"df", r.df}, {"p", r.p}});
}

void run_wilcoxon(const std::string& file_a, const std::string& file_b) {
  const auto [a, b] = read_pairs(file_a, file_b, 1, "Wilcoxon signed-rank test");
  const auto r =
      naming_files(file_a + ", " + file_b, [&, &x = a, &y = b] { return stats::wilcoxon_signed_rank(x, y); });
  print(Json{{"n", r.n}, {"zeros", r.zeros}, {"V", r.V}, {"p", r.p}, {"exact", r.exact}});
}

void run_mann_whitney(const std::string& file_a, const std::string& file_b) {
  const auto a = read_column(file_a, 1, "Mann-Whitney U"), b = read_column(file_b, 1, "Mann-Whitney U");
  const auto r = naming_files(file_a + ", " + file_b, [&] { return stats::mann_whitney_u(a, b); });
  print(Json{{"n_a", r.n_a}, {"n_b", r.n_b}, {"U", r.U}, {"p", r.p}});
}

}  // namespace

void add_stats_command(CLI::App& app, int& exit_code) {
  auto* stats = app.add_subcommand("stats", "Statistical tests on files of one number per line; prints JSON");
  stats->require_subcommand(1);
  auto files = std::make_shared<std::vector<std::string>>(2);

  auto* shapiro = stats->add_subcommand("shapiro", "Shapiro-Wilk normality test (AS R94, as R's shapiro.test)");
  shapiro->add_option("FILE", (*files)[0], "Numbers, one per line (3 to 5000)")->required();
  shapiro->callback([&exit_code, files] {
    run_shapiro((*files)[0]);
    exit_code = 0;
  });

  struct TwoSample {
    const char* name;
    const char* doc;
    void (*run)(const std::string&, const std::string&);
  };
  for (const TwoSample& t : {TwoSample{"welch", "Welch two-sample t-test, 95 % interval of mean_a - mean_b", run_welch},
                             TwoSample{"paired", "Paired t-test of FILE_A - FILE_B (same length)", run_paired},
                             TwoSample{"wilcoxon",
                                       "Wilcoxon signed-rank test of FILE_A - FILE_B (same length), as R's "
                                       "wilcox.test(paired = TRUE)",
                                       run_wilcoxon},
                             TwoSample{"mannwhitney",
                                       "Mann-Whitney U, normal approximation with tie and continuity "
                                       "correction (R's wilcox.test exact = FALSE)",
                                       run_mann_whitney}}) {
    auto* sub = stats->add_subcommand(t.name, t.doc);
    sub->add_option("FILE_A", (*files)[0], "First sample, one number per line")->required();
    sub->add_option("FILE_B", (*files)[1], "Second sample, one number per line")->required();
    sub->callback([&exit_code, files, run = t.run] {
      run((*files)[0], (*files)[1]);
      exit_code = 0;
    });
  }
}

}  // namespace pdr::cli
