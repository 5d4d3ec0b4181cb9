#pragma once
// One entry point for reading a recording from a file, whatever its format.
#include <optional>
#include <string>

#include "datasets/recording.hpp"

namespace pdr::datasets {

enum class FileFormat { kAuto, kIez, kSi };

struct LoadOptions {
  FileFormat format = FileFormat::kAuto;
  int imu = 1;                                ///< prototype files hold two IMUs
  std::optional<engine::RangeConfig> config;  ///< overrides the file name's configuration
  std::optional<double> true_length_m;        ///< D_T; the circuit's 22.1 m otherwise
};

/// kAuto: a header with t, ax, ... means SI CSV, otherwise the prototype's format.
Recording load_recording(const std::string& path, const LoadOptions& options = {});

/// "iez", "si", "auto"; nullopt for anything else.
std::optional<FileFormat> parse_file_format(const std::string& name);

}  // namespace pdr::datasets
