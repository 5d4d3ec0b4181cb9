#include "datasets/formats/csv_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "datasets/input_error.hpp"

namespace pdr::datasets {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "read error");
  return std::move(ss).str();
}

void for_each_line(std::string_view text, const std::function<void(std::size_t, std::string_view)>& f) {
  std::size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    std::string_view line = text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    ++line_no;
    pos = end == std::string_view::npos ? text.size() : end + 1;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    if (!line.empty()) f(line_no, line);
  }
}

std::vector<std::string_view> split_fields(std::string_view line, char delimiter) {
  std::vector<std::string_view> out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t end = line.find(delimiter, pos);
    std::string_view field = line.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    while (!field.empty() && (field.front() == ' ' || field.front() == '\t')) field.remove_prefix(1);
    while (!field.empty() && (field.back() == ' ' || field.back() == '\t' || field.back() == '\r'))
      field.remove_suffix(1);
    out.push_back(field);
    if (end == std::string_view::npos) break;
    pos = end + 1;
  }
  return out;
}

namespace {
std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 40;
  return "'" + std::string(s.substr(0, kMax)) + (s.size() > kMax ? "...'" : "'");
}
bool is_non_finite_word(std::string_view f) {
  std::string lower;
  for (char c : f) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  return lower == "nan" || lower == "inf" || lower == "infinity";
}
}  // namespace

std::int64_t parse_int(std::string_view field, const std::string& file, std::size_t line, std::string_view what) {
  if (field.empty()) throw InputError(file, line, "empty field for " + std::string(what));
  std::string_view f = field;
  if (f.front() == '+') f.remove_prefix(1);
  std::int64_t v = 0;
  const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec == std::errc::result_out_of_range)
    throw InputError(file, line, std::string(what) + " out of range: " + quoted(field));
  if (ec != std::errc() || ptr != f.data() + f.size()) {
    if (is_non_finite_word(field)) throw InputError(file, line, std::string(what) + " is not finite: " + quoted(field));
    throw InputError(file, line, "not an integer for " + std::string(what) + ": " + quoted(field));
  }
  return v;
}

double parse_double(std::string_view field, const std::string& file, std::size_t line, std::string_view what) {
  if (field.empty()) throw InputError(file, line, "empty field for " + std::string(what));
  std::string_view f = field;
  if (f.front() == '+') f.remove_prefix(1);
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec == std::errc::result_out_of_range)
    throw InputError(file, line, std::string(what) + " out of range: " + quoted(field));
  if (ec != std::errc() || ptr != f.data() + f.size())
    throw InputError(file, line, "not a number for " + std::string(what) + ": " + quoted(field));
  if (!std::isfinite(v)) throw InputError(file, line, std::string(what) + " is not finite: " + quoted(field));
  return v;
}

std::string exact_decimal(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace pdr::datasets
