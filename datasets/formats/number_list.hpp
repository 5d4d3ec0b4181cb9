#pragma once
// A column of numbers: one number per line, blank lines and CRLF ignored.
#include <string>
#include <vector>

namespace pdr::datasets {

/// The numbers of `path` in file order. InputError (file:line) for a line that is not one finite
/// number; InputError (file) when the file cannot be read. An empty file gives an empty vector.
std::vector<double> read_number_list(const std::string& path);

}  // namespace pdr::datasets
