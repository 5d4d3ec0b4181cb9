#pragma once
// Where a sweep's recordings come from: one source per kind of dataset (config.hpp's DatasetKind),
// each listing its recordings, loading one inside its job and describing itself in the results.
// The runner asks a dataset's source and branches on no kind.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "datasets/recording.hpp"
#include "experiments/config.hpp"
#include "reports/sweep.hpp"

namespace pdr::experiments {

/// Where one recording of the sweep comes from; cheap to list, materialised inside its job.
struct RecordingRef {
  std::size_t dataset = 0;  ///< index into SweepConfig::datasets
  DatasetKind kind = DatasetKind::kSimulated;
  engine::RangeConfig config;  ///< the configuration the recording is analysed as
  int imu = 1;
  std::size_t walk_index = 0;         ///< simulated: 0 .. walks-1; files: index into DatasetSpec::files
  std::string path;                   ///< real and emulated: the prototype file
  engine::RangeConfig source_config;  ///< emulated: the file's own (wider) configuration
  std::string id;
  std::string column;  ///< the results column: the configuration's code, or the catalog dataset's name
};

/// The recording, and for files datasets the format it was read in (its algorithm defaults, an
/// x-io file's 400 Hz timing, apply before the sweep's own parameters).
struct Materialized {
  datasets::Recording recording;
  std::optional<datasets::CsvFormat> format;
};

class DatasetSource {
 public:
  virtual ~DatasetSource() = default;
  /// Appends the recordings of dataset `d` of `c` to `out`: configurations in config order,
  /// then walks or files (sorted by name), then IMUs.
  virtual void list(const SweepConfig& c, std::size_t d, std::vector<RecordingRef>& out) const = 0;
  /// Reads or generates one recording; throws datasets::InputError / std::invalid_argument.
  virtual Materialized load(const SweepConfig& c, const RecordingRef& ref) const = 0;
  /// Adds the dataset's provenance line (and, for a described dataset, its column and the
  /// owners' figures) to the results' skeleton.
  virtual void describe(const DatasetSpec& d, reports::SweepResults& r) const = 0;
  /// The walks' `dataset` in walks.csv: the kind's name, or a described dataset's own.
  virtual std::string name(const DatasetSpec& d) const = 0;
  /// A described dataset (a catalog entry or a user's description): a file that cannot be read
  /// fails its walks with the reason and the sweep goes on; its walks keep their truth figures
  /// whatever the truth (a length's EP and abs_ED included).
  virtual bool described() const { return false; }
};

/// The source of datasets of kind `k`.
const DatasetSource& dataset_source(DatasetKind k);

/// Range emulation (real walks re-quantised to a narrower configuration): counts are
/// re-expressed in the target LSB, rounded, clipped at the int16 limits; a reading saturated in
/// the source stays saturated. Needs target ranges <= source ranges.
datasets::Recording emulate_narrower(const std::string& path, int imu, engine::RangeConfig source,
                                     engine::RangeConfig target);

}  // namespace pdr::experiments
