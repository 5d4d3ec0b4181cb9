#pragma once
// The paper's Tables III (mean EP) and IV (mean |ED|), compiled in from
// reports/data/paper_tables.json (the paper's Tables III and IV as published).
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pdr::reports {

struct PaperTables {
  std::string source;
  std::map<std::string, std::map<std::string, double>> mean_EP;  ///< [algorithm][config]
  std::map<std::string, std::map<std::string, double>> mean_abs_ED;
  std::vector<std::string> findings;
  std::optional<double> lookup(bool ep, const std::string& algorithm, const std::string& config) const;
};

const PaperTables& paper_tables();

}  // namespace pdr::reports
