#include "datasets/sim/simulated_dataset.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "datasets/sim/sim_writer.hpp"
#include "engine/metrics/walk_metrics.hpp"
#include "engine/registry.hpp"

using namespace pdr::datasets::sim;

TEST_CASE("the same seed gives byte-identical files, walks do not depend on order", "[sim]") {
  SimulationRequest r;
  r.config = {0, 3};
  r.seed = 7;
  const auto a = simulate_walk(r, 3);
  const auto b = simulate_walk(r, 3);
  CHECK(pdr::datasets::format_iez_csv(a.rows) == pdr::datasets::format_iez_csv(b.rows));
  CHECK(format_truth_json(a, r, 3) == format_truth_json(b, r, 3));
  CHECK(a.name == "conf-0303-sim7-03.csv");
  r.first_index = 2;
  r.walks = 2;
  const auto recs = simulate_recordings(r);
  REQUIRE(recs.size() == 4);
  const auto direct = to_recording(a, 2, r.config);
  REQUIRE(recs[3].samples.size() == direct.samples.size());
  CHECK(recs[3].samples.back().b_omega == direct.samples.back().b_omega);
  CHECK(recs[3].true_length_m == 22.1);
  CHECK(pdr::datasets::format_iez_csv(simulate_walk(r, 4).rows) != pdr::datasets::format_iez_csv(a.rows));
}

TEST_CASE("a simulated file parses back to the same counts", "[sim]") {
  SimulationRequest r;
  const auto w = simulate_walk(r, 1);
  const auto rows = pdr::datasets::parse_iez_csv(pdr::datasets::format_iez_csv(w.rows), w.name);
  REQUIRE(rows.size() == w.rows.size());
  CHECK(rows.back().counts == w.rows.back().counts);
  CHECK(pdr::datasets::config_from_filename(w.name, 2) == r.config);
}

TEST_CASE("9IEZ on simulated C33 walks closes the loop like on the real ones", "[sim]") {
  SimulationRequest r;
  const auto algo = pdr::engine::make_algorithm("9IEZ");
  std::vector<double> ep, ed;
  for (int i = 1; i <= 4; ++i) {
    const auto w = simulate_walk(r, i);
    CHECK(w.truth.start == w.truth.end);
    for (int imu = 1; imu <= 2; ++imu) {
      const auto rec = to_recording(w, imu, r.config);
      const auto res = algo->run(rec.samples);
      REQUIRE(res.ok());
      const auto m = pdr::engine::compute_metrics(res.n_pos, rec.true_length_m);
      INFO("walk " << i << " imu " << imu);
      // The simulator's acceptance (docs/methods/simulator.md s5): abs(ED) below about 0.1 on
      // unclipped configurations (the real
      // unclipped walks: signed ED -0.095 to -0.002). Measured here 0.014-0.092.
      CHECK(std::abs(*m.ED) < 0.1);
      ep.push_back(*m.EP);
      ed.push_back(*m.ED);
    }
  }
  std::sort(ep.begin(), ep.end());
  std::sort(ed.begin(), ed.end());
  // docs/methods/simulator.md s5: 9IEZ EP below about 0.012 on unclipped configurations, as on the real walks
  // (0.002-0.011; the authors' 9IEZ: EP 0.0066 on the C33 reference walk). The median of the 8
  // (measured 0.0106); single walks reach 0.036, a wider tail than the real walks' (docs/results/simulator.md).
  CHECK(0.5 * (ep[3] + ep[4]) < 0.012);
  // Paths longer than the course, as on every unclipped real walk (docs/results/simulator.md): median signed ED
  // measured -0.047.
  INFO("median EP " << 0.5 * (ep[3] + ep[4]) << ", median signed ED " << 0.5 * (ed[3] + ed[4]));
  CHECK(0.5 * (ed[3] + ed[4]) < 0.0);
}
