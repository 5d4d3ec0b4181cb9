#pragma once
// The results of one sweep as every writer sees them: plain data, no engine types, so that
// reports/ depends on stats/ only. Filled by experiments/runner (or read back from
// results.json by the merge and check commands).
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stats/descriptive.hpp"
#include "stats/t_tests.hpp"

namespace pdr::reports {

inline constexpr int kSchemaVersion = 1;

/// One algorithm entry of the sweep: `label` is unique, `id` a registered algorithm.
struct AlgorithmEntry {
  std::string label;
  std::string id;
  std::vector<std::pair<std::string, std::string>> parameters;  ///< key, value in field units
};

/// A horizontal point of a downsampled trajectory [m]; float is plenty for a figure.
using Point2 = std::array<float, 2>;

/// One walk reconstructed by one algorithm (one job of the sweep).
struct WalkRecord {
  std::size_t job = 0;    ///< index in the unsharded job list (recording-major)
  std::string algorithm;  ///< label
  std::string algorithm_id;
  std::string config;   ///< "C03"
  std::string walk;     ///< recording id
  std::string dataset;  ///< "simulated", "real", "emulated", "files" or a catalog dataset's name
  std::string walk_id;  ///< "<dataset>/<walk>": the same walk in another run (paired check)
  int imu = 1;
  std::size_t samples = 0;
  std::optional<double> true_length_m;  ///< D_T, when the dataset's truth gives one
  std::optional<double> EP;             ///< eq. (30); none without a walk length
  std::optional<double> ED;             ///< eq. (31), signed; none without a walk length
  double distance_m = 0.0;              ///< D_E
  double displacement_m = 0.0;          ///< D_if
  double stationary_fraction = 0.0;
  std::size_t clipped_accel = 0;  ///< samples with an accelerometer axis saturated
  std::size_t clipped_gyro = 0;
  std::string failure;  ///< empty when the run succeeded
  // Against a per-sample trajectory truth (PyShoe's metric, docs/methods/pyshoe.md s6-s7), when there is one.
  std::optional<double> armse_2d_m, armse_3d_m;
  std::string detector;                     ///< the run's stance detector (zv_<d>_opt labels: d)
  std::optional<double> stored_armse_2d_m;  ///< the recording's own figure for that detector (PyShoe's trial_error)
  std::string grid_base;                    ///< threshold search: the entry's label before the grid value
  std::string grid_value;                   ///< and the value, as written
  std::vector<Point2> trajectory;           ///< every `stride`-th sample plus the last; never written to results.json
  std::string truth_kind;  ///< trajectory, footsteps, closed_loop, length, none (experiments/truth_report.hpp)
  std::vector<std::pair<std::string, double>> truth;  ///< figures against the ground truth, by name
  std::vector<Point2> truth_path;                     ///< the truth, downsampled, for the figures (not in results.json)
  std::vector<Point2> aligned_path;  ///< the estimate in the truth's frame, downsampled (not in results.json)
  std::optional<double> truth_value(const std::string& key) const {
    for (const auto& [k, v] : truth)
      if (k == key) return v;
    return std::nullopt;
  }
  bool ok() const { return failure.empty(); }
};

/// Statistics of one metric within one cell, after outlier removal (docs/methods/iez-filters.md s9).
struct MetricStats {
  std::size_t n_valid = 0;  ///< successful walks before outlier removal
  std::vector<std::string> removed_walks;
  std::vector<double> removed_values;
  std::vector<double> kept;                   ///< values after outlier removal, in job order
  std::optional<stats::Descriptive> summary;  ///< of `kept`; none when nothing is left
  std::optional<double> sw_W, sw_p;           ///< Shapiro-Wilk on `kept`
  std::string sw_note;                        ///< why Shapiro-Wilk is missing
};

enum class Metric { kEP, kAbsED };
inline constexpr std::array<Metric, 2> kMetrics{Metric::kEP, Metric::kAbsED};
inline constexpr std::size_t metric_index(Metric m) { return m == Metric::kEP ? 0 : 1; }
inline const char* metric_key(Metric m) { return m == Metric::kEP ? "EP" : "abs_ED"; }
inline const char* metric_title(Metric m) { return m == Metric::kEP ? "EP" : "|ED|"; }
/// EP or |ED| of a walk; none without a walk length.
inline std::optional<double> metric_of(const WalkRecord& w, Metric m) {
  if (m == Metric::kEP) return w.EP;
  return w.ED ? std::optional(std::abs(*w.ED)) : std::nullopt;
}

struct Cell {
  std::string algorithm;  ///< label
  std::string config;
  std::size_t n_walks = 0;
  std::size_t n_failed = 0;
  std::array<MetricStats, 2> metric;  ///< indexed by Metric
  const MetricStats& of(Metric m) const { return metric[metric_index(m)]; }
};

/// Welch's test between two cells on one metric (a - b), or why it could not be computed.
struct PairTest {
  std::size_t a = 0, b = 0;  ///< indices into SweepResults::cells
  Metric metric = Metric::kEP;
  std::optional<stats::WelchResult> welch;
  std::string note;
  std::optional<double> p_holm;  ///< Holm-adjusted within the named comparisons of this metric
};

struct Provenance {
  std::string version;
  std::string git_revision;
  std::string config_path;
  std::string config_name;
  std::string config_hash;  ///< FNV-1a 64 of the config file's text, hex
  std::string command_line;
  std::vector<std::string> datasets;  ///< one line per dataset source (kind, path or seed)
  std::vector<std::uint64_t> seeds;
  std::size_t threads = 0;
  std::string shard;           ///< "K/N" or empty
  std::size_t total_jobs = 0;  ///< of the unsharded sweep
  /// Settings of a format or a parameter file an algorithm had no parameter for, each once
  /// ("format xio: alignment.seconds = 2 not applied: XIO has no such parameter"), sorted.
  std::vector<std::string> settings_not_applied;
  double seconds_load = 0.0, seconds_run = 0.0, seconds_stats = 0.0;
};

struct StatisticsOptions {
  std::string outlier_rule = "mean_sd";  ///< none, mean_sd, median_mad
  double outlier_k = 3.0;
  double alpha = 0.05;
  std::vector<std::string> comparison_sets;                           ///< e.g. same_algorithm, same_configuration
  std::vector<std::pair<std::string, std::string>> comparison_pairs;  ///< "LABEL@CODE"
  bool all_pairs = true;  ///< Welch tests of every pair of cells (off for big grids: cells^2 tests)
  /// `statistics.welch_tables`: print the named comparisons' Welch tables in tables.md and
  /// index.html; unset: only while a metric has at most kWelchTableRows of them.
  std::optional<bool> welch_tables;
};

/// Past this many named comparisons per metric the Welch tables are left out of tables.md
/// unless the config asks for them (a 13-entry sweep gives 78 per metric; the paper's 48).
inline constexpr std::size_t kWelchTableRows = 60;

/// An owners' published figure for a catalog dataset (configs/datasets/*.yaml).
struct PublishedFigure {
  std::string metric;  ///< a key of WalkRecord::truth
  std::optional<double> value;
  std::vector<std::pair<std::string, double>> per_file;  ///< file name, value
  std::string method, source;
};

/// A catalog dataset of the sweep: its column in the results is its name.
struct CatalogDataset {
  std::string name, title, citation, origin, truth_kind;
  std::vector<PublishedFigure> published;
};

struct SweepResults {
  Provenance provenance;
  std::vector<AlgorithmEntry> algorithms;
  std::vector<std::string> configurations;
  StatisticsOptions statistics;
  std::vector<WalkRecord> walks;                 ///< ascending job
  std::vector<Cell> cells;                       ///< algorithm-major, in config order
  std::vector<PairTest> all_pairs;               ///< every pair of cells, per metric
  std::vector<PairTest> comparisons;             ///< the named comparisons, per metric
  std::vector<CatalogDataset> catalog_datasets;  ///< catalog datasets run (one column each)
  /// Per grid entry (its label before the grid value): the metric its best-value table minimises
  /// (`best_by`, reports/armse_tables.hpp); an entry not listed uses kDefaultGridMetric.
  std::map<std::string, std::string> grid_best_by;
  bool figures = true;  ///< outputs.figures of the config; a shard passes it on to merge
  std::size_t failed() const {
    std::size_t n = 0;
    for (const auto& w : walks)
      if (!w.ok()) ++n;
    return n;
  }
  /// Index of the cell, or cells.size() when absent.
  std::size_t find_cell(const std::string& algorithm, const std::string& config) const {
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (cells[i].algorithm == algorithm && cells[i].config == config) return i;
    return cells.size();
  }
};

}  // namespace pdr::reports
