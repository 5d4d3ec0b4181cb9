#pragma once
// The byte layout of a MAT v5 file, checked against the file's own size before libmatio reads
// it. libmatio accepts partial reads: a truncated file loads with fewer bytes than a variable's
// shape (and the variables after the cut vanish), so a damaged file would give numbers. Here
// every top-level element must fit in the file, and every numeric or character array must hold
// exactly the bytes its dimensions and element type call for (compressed variables are inflated
// and checked the same way). Layout as in MathWorks' "MAT-File Format" (MATLAB 7 edition),
// sections "MAT-File Header", "Data Element Format" and "miMATRIX Format".
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pdr::datasets {

/// One top-level variable as laid out in the file.
struct MatLayoutVariable {
  std::string name;
  std::size_t offset = 0;  ///< byte of its element tag
  bool compressed = false;
};

/// Checks `bytes` (the whole file) and lists its variables in file order; throws InputError
/// naming `path` and the problem: empty, MAT v7.3 (HDF5), not MAT v5, truncated at byte N inside
/// variable 'x', or a variable whose data disagree with its header.
std::vector<MatLayoutVariable> check_mat_layout(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace pdr::datasets
