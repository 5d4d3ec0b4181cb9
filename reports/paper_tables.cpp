#include "reports/paper_tables.hpp"

#include <nlohmann/json.hpp>
#include <string_view>

namespace pdr::reports {

extern const std::string_view kPaperTablesJson;

std::optional<double> PaperTables::lookup(bool ep, const std::string& algorithm, const std::string& config) const {
  const auto& t = ep ? mean_EP : mean_abs_ED;
  const auto a = t.find(algorithm);
  if (a == t.end()) return std::nullopt;
  const auto c = a->second.find(config);
  if (c == a->second.end()) return std::nullopt;
  return c->second;
}

const PaperTables& paper_tables() {
  static const PaperTables tables = [] {
    const auto j = nlohmann::json::parse(kPaperTablesJson);
    PaperTables t;
    t.source = j.at("source").get<std::string>();
    j.at("table_III_mean_positioning_error_EP").get_to(t.mean_EP);
    j.at("table_IV_mean_accumulated_distance_error_ED").get_to(t.mean_abs_ED);
    j.at("findings").get_to(t.findings);
    return t;
  }();
  return tables;
}

}  // namespace pdr::reports
