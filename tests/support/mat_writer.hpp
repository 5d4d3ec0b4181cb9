#pragma once
// Small MAT v5 fixtures written through libmatio for the bad-input tests (never the dataset's
// own files): a variable is a name, a shape and its values column-major, as MAT stores them.
#include <matio.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace pdr::test {

struct MatVar {
  std::string name;
  std::size_t rows = 1, cols = 1;
  std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::int32_t>, std::string> values;
};

inline void write_mat(const std::string& path, const std::vector<MatVar>& vars, bool compressed = false) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  if (!mat) throw std::runtime_error("cannot create " + path);
  for (const auto& v : vars) {
    size_t dims[2] = {v.rows, v.cols};
    matvar_t* m = nullptr;
    if (auto* d = std::get_if<std::vector<double>>(&v.values))
      m = Mat_VarCreate(v.name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(d->data()), 0);
    else if (auto* i = std::get_if<std::vector<std::int64_t>>(&v.values))
      m = Mat_VarCreate(v.name.c_str(), MAT_C_INT64, MAT_T_INT64, 2, dims, const_cast<std::int64_t*>(i->data()), 0);
    else if (auto* i32 = std::get_if<std::vector<std::int32_t>>(&v.values))
      m = Mat_VarCreate(v.name.c_str(), MAT_C_INT32, MAT_T_INT32, 2, dims, const_cast<std::int32_t*>(i32->data()), 0);
    else if (auto* s = std::get_if<std::string>(&v.values))
      m = Mat_VarCreate(v.name.c_str(), MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(s->data()), 0);
    if (!m || Mat_VarWrite(mat, m, compressed ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE) != 0)
      throw std::runtime_error("cannot write " + v.name);
    Mat_VarFree(m);
  }
  Mat_Close(mat);
}

/// A well-formed PyShoe trial of n samples at rest (z down, as PyShoe's first trial).
inline std::vector<MatVar> pyshoe_trial(std::size_t n) {
  std::vector<double> imu(n * 6, 0.0), ts(n), gt(n * 3, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    imu[2 * n + k] = -9.8029;  // column 2 (az), column-major
    ts[k] = 0.005 * static_cast<double>(k + 1);
    gt[2 * n + k] = 0.12;
  }
  std::vector<std::int64_t> zv(n, 1);
  return {{"imu", n, 6, imu},
          {"ts", 1, n, ts},
          {"gt", n, 3, gt},
          {"zv_shoe_opt", 1, n, zv},
          {"G_shoe_opt", 1, 1, std::vector<double>{2.75e6}},
          {"trial_error", 1, 5, std::vector<double>{0.032, 0.031, 0.031, 0.036, 0.443}},
          {"best_error", 1, 1, std::vector<double>{0.031}},
          {"best_detector", 1, 4, std::string("ared")}};
}

/// `vars` with the variable `name` replaced (or removed when `with` is nullptr).
inline std::vector<MatVar> replaced(std::vector<MatVar> vars, const std::string& name, const MatVar* with) {
  for (auto it = vars.begin(); it != vars.end(); ++it)
    if (it->name == name) {
      if (with)
        *it = *with;
      else
        vars.erase(it);
      return vars;
    }
  if (with) vars.push_back(*with);
  return vars;
}

}  // namespace pdr::test
