#include "datasets/formats/number_list.hpp"

#include "datasets/formats/csv_text.hpp"

namespace pdr::datasets {

std::vector<double> read_number_list(const std::string& path) {
  std::vector<double> values;
  const std::string text = read_text_file(path);
  for_each_line(text, [&](std::size_t line, std::string_view field) {
    values.push_back(parse_double(field, path, line, "value"));
  });
  return values;
}

}  // namespace pdr::datasets
