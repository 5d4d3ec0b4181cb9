// libFuzzer target: MAT v5 bytes through libmatio (datasets/formats/mat_file.hpp) and the PyShoe trial
// loader (datasets/formats/pyshoe_vicon.hpp). libmatio reads files, so each input is written to one
// temporary file first. Anything refused must be an InputError; anything accepted must satisfy
// the loader's contract and run every algorithm, PYSHOE also on its stored labels.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "datasets/input_error.hpp"
#include "datasets/formats/mat_file.hpp"
#include "datasets/formats/pyshoe_vicon.hpp"
#include "engine/registry.hpp"
#include "experiments/fuzz/fuzz_support.hpp"

using namespace pdr;

namespace {
const std::string& temp_path() {
  static const std::string path = [] {
    char name[] = "/tmp/pdr_fuzz_mat_XXXXXX";
    const int fd = mkstemp(name);
    if (fd < 0) fuzz::finding("cannot create a temporary file");
    close(fd);
    return std::string(name);
  }();
  return path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& path = temp_path();
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size > 0 && std::fwrite(data, 1, size, f) != size) fuzz::finding("short write");
    std::fclose(f);
  } else {
    fuzz::finding("cannot write the temporary file");
  }
  try {  // the generic reader on any variable name the loader does not ask for
    const datasets::MatFile mat(path);
    (void)mat.has("x");
    try {
      (void)mat.read_string("best_detector");
    } catch (const datasets::InputError&) {}
  } catch (const datasets::InputError&) {}
  try {
    const auto rec = datasets::read_pyshoe_vicon(path);
    const auto& truth = std::get<datasets::TrajectoryTruth>(rec.truth);
    if (truth.pos_m.size() != rec.samples.size()) fuzz::finding("truth not one per sample");
    for (const auto& [name, labels] : rec.labels)
      if (labels.size() != rec.samples.size()) fuzz::finding("labels not one per sample");
    for (const auto& s : rec.samples)
      if (!s.b_f.allFinite() || !s.b_omega.allFinite() || !std::isfinite(s.t_s))
        fuzz::finding("non-finite sample accepted");
    fuzz::run_all_algorithms(rec.samples, {{"dt", 0.005}});
    for (const auto& [name, labels] : rec.labels) {
      auto a = engine::make_algorithm("PYSHOE");
      a->set_text_parameter("stance.detector", "labels");
      a->set_text_parameter("stance.labels", name);
      const auto r = a->run(datasets::run_input(rec));
      if (r.ok() && r.n_pos.size() != rec.samples.size()) fuzz::finding("PYSHOE: not one position per sample");
    }
  } catch (const datasets::InputError&) {}
  return 0;
}
