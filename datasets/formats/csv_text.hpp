#pragma once
// Text helpers shared by the CSV loaders: whole-file read, line iteration (CRLF and blank
// lines tolerated), strict field parsing with errors that name file and line.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace pdr::datasets {

/// The file's bytes; InputError when it cannot be opened or read.
std::string read_text_file(const std::string& path);

/// Calls f(line_number, line) for each non-blank line, '\r' stripped.
void for_each_line(std::string_view text, const std::function<void(std::size_t, std::string_view)>& f);

/// Splits at `delimiter`, trimming spaces and tabs around each field.
std::vector<std::string_view> split_fields(std::string_view line, char delimiter);

/// 17 significant digits: text that reads back as the same double (a setting written as text).
std::string exact_decimal(double v);

/// Strict parses: the whole field must be a number; InputError otherwise. NaN and inf are
/// rejected with their own message.
std::int64_t parse_int(std::string_view field, const std::string& file, std::size_t line, std::string_view what);
double parse_double(std::string_view field, const std::string& file, std::size_t line, std::string_view what);

}  // namespace pdr::datasets
