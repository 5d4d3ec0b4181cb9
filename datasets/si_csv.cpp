#include "datasets/si_csv.hpp"

#include <array>
#include <filesystem>

#include "datasets/csv_text.hpp"
#include "datasets/input_error.hpp"

namespace pdr::datasets {

Recording parse_si_csv(std::string_view text, const std::string& name) {
  constexpr std::array<std::string_view, 7> kNames{"t", "ax", "ay", "az", "gx", "gy", "gz"};
  std::array<std::size_t, 7> col{};
  std::size_t n_header = 0;
  bool have_header = false;
  Recording r;
  r.source = name;
  r.id = std::filesystem::path(name).filename().string();
  for_each_line(text, [&](std::size_t line, std::string_view s) {
    const auto fields = split_fields(s, ',');
    if (!have_header) {
      for (std::size_t i = 0; i < kNames.size(); ++i) {
        std::size_t found = fields.size();
        for (std::size_t j = 0; j < fields.size(); ++j)
          if (fields[j] == kNames[i]) found = j;
        if (found == fields.size())
          throw InputError(name, line, "header lacks column '" + std::string(kNames[i]) + "' (need t, ax, ay, az, gx, gy, gz)");
        col[i] = found;
      }
      n_header = fields.size();
      have_header = true;
      return;
    }
    if (fields.size() != n_header)
      throw InputError(name, line, "expected " + std::to_string(n_header) + " columns as the header, found " + std::to_string(fields.size()));
    engine::ImuSample m;
    m.t_s = parse_double(fields[col[0]], name, line, "t");
    for (int i = 0; i < 3; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      m.b_f[i] = parse_double(fields[col[1 + ui]], name, line, kNames[1 + ui]);
      m.b_omega[i] = parse_double(fields[col[4 + ui]], name, line, kNames[4 + ui]);
    }
    r.samples.push_back(m);
  });
  if (!have_header) throw InputError(name, 0, "empty file: no header and no data rows");
  if (r.samples.empty()) throw InputError(name, 0, "header only: no data rows");
  return r;
}

Recording load_si_recording(const std::string& path) { return parse_si_csv(read_text_file(path), path); }

}  // namespace pdr::datasets
