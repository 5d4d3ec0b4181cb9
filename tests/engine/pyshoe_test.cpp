// PYSHOE and PyShoe's detectors against PyShoe's own outputs (reference_pyshoe.json,
// docs/methods/pyshoe.md s2): stance counts, alignment index, aligned trajectory every 100th sample to 1e-9 m
// and ARMSE to 1e-12 m on three trials; and the stored labels of all 56 trials x 5 detectors
// recomputed from imu (and gt, ts for VICON) with W = 5 and the stored G.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "datasets/formats/pyshoe_vicon.hpp"
#include "datasets/sim/simulated_dataset.hpp"
#include "engine/filters/pyshoe_ins.hpp"
#include "engine/metrics/pyshoe_metrics.hpp"
#include "engine/registry.hpp"
#include "engine/stance/stance.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/support/truth_errors.hpp"

using namespace pdr::engine;
using pdr::datasets::Recording;
using pdr::datasets::TrajectoryTruth;

namespace {
const std::vector<Vec3>& truth_of(const Recording& r) { return std::get<TrajectoryTruth>(r.truth).pos_m; }

RunInput input_of(const Recording& r) {
  RunInput in(r.samples);
  in.labels = &r.labels;
  in.truth_pos = &truth_of(r);
  return in;
}

std::unique_ptr<Algorithm> pyshoe_with(const std::string& detector, double G) {
  auto a = make_algorithm("PYSHOE");
  REQUIRE(a->set_text_parameter("stance.detector", detector));
  REQUIRE(a->set_parameter("stance.threshold", G));
  return a;
}

/// PyShoe's frame: the engine's right-handed z-up output with y negated back (s4.6).
std::vector<Vec3> pyshoe_frame(std::vector<Vec3> p) {
  for (auto& x : p) x.y() = -x.y();
  return p;
}
}  // namespace

TEST_CASE("matrix -> quaternion: the power iteration finds the eigenvector the solver finds", "[engine][pyshoe]") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> nd(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Vec4 q = Vec4(nd(rng), nd(rng), nd(rng), nd(rng)).normalized();
    const double scale = i < 100 ? 1e-3 : 0.1;  // small and large injected rotations
    const Vec3 dtheta(scale * nd(rng), scale * nd(rng), scale * nd(rng));
    const Mat3 M = (Mat3::Identity() + skew(dtheta)) * pyshoe_quat_to_matrix(q);  // not orthogonal
    const Vec4 a = pyshoe_matrix_to_quat(M, q), b = pyshoe_matrix_to_quat_eigen(M);
    REQUIRE((a - b).cwiseAbs().maxCoeff() < 1e-14);
    REQUIRE(a(0) >= 0.0);
  }
}

TEST_CASE("PYSHOE reproduces PyShoe on the three reference trials", "[engine][pyshoe][shared]") {
  std::ifstream in(pdr::test::shared_file("spec/reference_pyshoe.json"));
  const auto ref = nlohmann::json::parse(in);
  for (const auto& [file, trial] : ref["trials"].items()) {
    const auto rec = pdr::datasets::read_pyshoe_vicon(pdr::test::shared_file("datasets/pyshoe-vicon/" + file));
    REQUIRE(rec.samples.size() == trial["N"].get<std::size_t>());
    for (const auto& [det, r] : trial["det"].items()) {
      INFO(file << " " << det);
      const double G = r["G"];
      CHECK(G == rec.scalars.at("G_" + det + "_opt"));
      // labels recomputed by the detector (the run uses them) equal the stored ones
      const auto run = pyshoe_with(det, G)->run(input_of(rec));
      REQUIRE(run.ok());
      CHECK(run.diag.stance == rec.labels.at("zv_" + det + "_opt"));
      CHECK(run.diag.stance_samples == r["stance_count"].get<std::size_t>());
      const auto a = pyshoe_align(pyshoe_frame(run.n_pos), truth_of(rec));
      CHECK(a.index == r["align_index"].get<std::size_t>());
      const auto& traj = r["traj_every_100"];
      double worst = 0.0;
      for (std::size_t j = 0; j < traj.size(); ++j)
        for (std::size_t c = 0; c < 3; ++c)
          worst =
              std::max(worst, std::abs(a.estimate[100 * j][static_cast<Eigen::Index>(c)] - traj[j][c].get<double>()));
      for (std::size_t c = 0; c < 3; ++c)
        worst = std::max(
            worst, std::abs(a.estimate.back()[static_cast<Eigen::Index>(c)] - r["final_aligned_pos"][c].get<double>()));
      CHECK(worst < 1e-9);  // m (docs/methods/pyshoe.md: reproduced within 1e-9 m)
      CHECK(std::abs(pyshoe_armse(a.estimate, a.truth, 2) - r["armse_2d"].get<double>()) < 1e-12);
      CHECK(std::abs(pyshoe_armse(a.estimate, a.truth, 3) - r["armse_3d"].get<double>()) < 1e-12);
      // and the run on the stored labels is the same run
      auto stored = make_algorithm("PYSHOE");
      REQUIRE(stored->set_text_parameter("stance.detector", "labels"));
      REQUIRE(stored->set_text_parameter("stance.labels", "zv_" + det + "_opt"));
      const auto run2 = stored->run(input_of(rec));
      REQUIRE(run2.ok());
      CHECK(run2.n_pos.back() == run.n_pos.back());
    }
  }
}

TEST_CASE("PyShoe's detectors reproduce the stored labels of all 56 trials x 5 detectors", "[engine][pyshoe][shared]") {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(pdr::test::shared_file("datasets/pyshoe-vicon")))
    if (e.path().extension() == ".mat") files.push_back(e.path().string());
  REQUIRE(files.size() == 56);
  std::size_t cases = 0, equal = 0;
  for (const auto& f : files) {
    const auto rec = pdr::datasets::read_pyshoe_vicon(f);
    for (const char* det : pdr::datasets::kPyshoeDetectors) {
      StanceSettings s;
      REQUIRE(parse_parameter_text(det, s.detector));
      s.threshold = rec.scalars.at(std::string("G_") + det + "_opt");
      s.lrt_window = 5;
      const auto out = detect(s, input_of(rec), 0.005);
      REQUIRE(out.failure.empty());
      ++cases;
      if (out.stance == rec.labels.at(std::string("zv_") + det + "_opt"))
        ++equal;
      else
        WARN(f << " " << det << ": labels differ");
    }
  }
  CHECK(cases == 280);
  CHECK(equal == 280);
}

TEST_CASE("PYSHOE+RTS on the 56 VICON trials: closer to the truth than PYSHOE, velocity ~0 at stance, same end",
          "[engine][pyshoe][rts][shared]") {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(pdr::test::shared_file("datasets/pyshoe-vicon")))
    if (e.path().extension() == ".mat") files.push_back(e.path().string());
  REQUIRE(files.size() == 56);
  double filtered_armse = 0.0, smoothed_armse = 0.0;
  std::vector<double> stance_vel, filtered_vel;  // |v| at every stance sample [m/s]
  std::size_t trials_better = 0;
  for (const auto& f : files) {
    INFO(f);
    const auto rec = pdr::datasets::read_pyshoe_vicon(f);
    const double G = rec.scalars.at("G_shoe_opt");  // each trial's stored SHOE threshold
    auto smoother = pyshoe_with("shoe", G);
    REQUIRE(smoother->set_parameter("smoother.rts", 1.0));
    const auto a = pyshoe_with("shoe", G)->run(input_of(rec));
    const auto b = smoother->run(input_of(rec));
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(b.n_pos.back() == a.n_pos.back());  // the last smoothed state is the filtered one
    CHECK(b.diag.stance == a.diag.stance);
    const auto sa = pyshoe_score(pyshoe_frame(a.n_pos), truth_of(rec));
    const auto sb = pyshoe_score(pyshoe_frame(b.n_pos), truth_of(rec));
    filtered_armse += sa.armse_2d_m / 56.0;
    smoothed_armse += sb.armse_2d_m / 56.0;
    trials_better += sb.armse_2d_m < sa.armse_2d_m;
    for (std::size_t k = 1; k < b.n_pos.size(); ++k)
      if (b.diag.stance[k]) {
        stance_vel.push_back(b.diag.n_vel[k].norm());
        filtered_vel.push_back(a.diag.n_vel[k].norm());
      }
  }
  // Real stances are labelled by a detector, so a few labelled samples are not at rest (the
  // largest |v| at stance is 0.55 m/s filtered): judged by the 99th percentile, not the maximum.
  const auto p99 = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() * 99 / 100];
  };
  const double v99 = p99(stance_vel), f99 = p99(filtered_vel);
  INFO("mean ARMSE 2D filtered " << filtered_armse << " m, smoothed " << smoothed_armse << "; better on "
                                 << trials_better << " of 56; stance |v| 99th percentile smoothed " << v99
                                 << ", filtered " << f99 << " m/s");
  CHECK(smoothed_armse < filtered_armse);  // measured 54.7 vs 58.9 mm
  CHECK(trials_better > 28);               // measured 43 of 56
  CHECK(v99 < 0.05);                       // m/s: 5 x the ZUPT noise sigma_zupt = 0.01 m/s (as the IEZ test)
  CHECK(v99 < f99);
}

TEST_CASE("PYSHOE+RTS on simulated walks: closer to the truth than PYSHOE, velocity ~0 at stance, same end",
          "[engine][pyshoe][rts]") {
  pdr::datasets::sim::SimulationRequest req;  // C33, seed 1, as the IEZ smoother test
  auto filter = make_algorithm("PYSHOE");
  REQUIRE(filter->set_parameter("dt", 0.01));  // the simulator's 100 Hz and 9.81 m/s^2
  REQUIRE(filter->set_parameter("gravity", 9.81));
  auto smoother = filter->clone();
  REQUIRE(smoother->set_parameter("smoother.rts", 1.0));
  const auto c = pdr::test::compare_on_walks(*filter, *smoother, req, 4);
  REQUIRE(c.all_ok);
  CHECK(c.same_end);
  INFO(c.describe());
  const auto& sum = c.mean;
  CHECK(sum[1].horizontal < sum[0].horizontal);  // measured 197.4 vs 200.5 mm
  CHECK(sum[1].swing < sum[0].swing);            // measured 49.5 vs 139.6 mm
  CHECK(c.worst_stance_speed_smoothed <
        0.05);  // m/s: 5 x the ZUPT noise sigma_zupt = 0.01 m/s; measured 0.020 (filtered 0.067)
  CHECK(c.worst_stance_speed_smoothed < c.worst_stance_speed_filtered);
}
