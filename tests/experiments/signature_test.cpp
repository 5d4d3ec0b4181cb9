#include "experiments/signature.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "datasets/formats/loader.hpp"
#include "datasets/sim/simulated_dataset.hpp"
#include "support/shared_data.hpp"

using namespace pdr::datasets;
using namespace pdr::experiments;

namespace {
double value(const std::vector<double>& v, const std::string& key) {
  const auto& q = signature_quantities();
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q[i].key == key) return v.at(i);
  FAIL("no quantity " << key);
  return 0.0;
}
}  // namespace

TEST_CASE("signature of a simulated walk recovers its truth", "[sim]") {
  sim::SimulationRequest r;
  const auto w = sim::simulate_walk(r, 2);
  const auto rec = sim::to_recording(w, 1, r.config);
  const auto v = measure_signature(rec);
  REQUIRE(v.size() == signature_quantities().size());
  CHECK(value(v, "strides") == w.truth.strides);
  CHECK(value(v, "heading_change_deg") == Approx(-270.0).margin(15.0));
  CHECK(value(v, "walking_time_s") == Approx(w.truth.walking_time_s).margin(0.3));
  CHECK(value(v, "clipped_gyro_per_stride") == 0.0);
  CHECK(value(v, "noise_gyro_dps") == Approx(0.105).epsilon(0.25));
}

TEST_CASE("signature of a real walk matches the real walks' table (docs/methods/simulator.md s1)", "[shared]") {
  const std::string path = pdr::test::shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv");
  LoadOptions o;
  o.imu = 2;
  const auto v = measure_signature(load_recording(path, o));
  CHECK(value(v, "strides") == 19);
  CHECK(value(v, "heading_change_deg") == Approx(-270.0).margin(25.0));
  CHECK(value(v, "stance_fraction") > 0.31);
  CHECK(value(v, "stance_fraction") < 0.34);
  CHECK(value(v, "gyro_y_energy") > 0.6);
  CHECK(value(v, "stride_time_median_s") == Approx(1.3).margin(0.15));
}
