#include "experiments/runner.hpp"

#include <catch2/catch.hpp>

#include "datasets/loader.hpp"
#include "support/shared_data.hpp"

using namespace pdr::experiments;

TEST_CASE("runner: shards K/N") {
  CHECK(parse_shard("2/3").index == 1);
  CHECK(parse_shard("2/3").count == 3);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "1/3x", "/3", ""})
    CHECK_THROWS_AS(parse_shard(bad), std::invalid_argument);
}

TEST_CASE("runner: shard ranges cover the job list once, in order") {
  for (std::size_t total : {0u, 1u, 7u, 480u})
    for (std::size_t n : {1u, 2u, 3u, 7u, 500u}) {
      std::size_t next = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const auto [b, e] = shard_range(total, {k, n});
        CHECK(b == next);
        CHECK(e >= b);
        next = e;
      }
      CHECK(next == total);
    }
}

TEST_CASE("runner: emulating a recording's own configuration changes nothing", "[shared]") {
  const auto file = pdr::test::shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv");
  const auto real = pdr::datasets::load_recording(file, {});
  const auto same = emulate_narrower(file, 1, {3, 3}, {3, 3});
  REQUIRE(same.samples.size() == real.samples.size());
  for (std::size_t k = 0; k < real.samples.size(); k += 97) {
    CHECK(same.samples[k].b_f == real.samples[k].b_f);
    CHECK(same.samples[k].b_omega == real.samples[k].b_omega);
  }
}

TEST_CASE("runner: a narrower gyro range clips what the wide one recorded", "[shared]") {
  const auto file = pdr::test::shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv");
  const auto wide = pdr::datasets::load_recording(file, {});
  const auto narrow = emulate_narrower(file, 1, {3, 3}, {3, 0});
  CHECK(wide.clipped.gyro_samples == 0);
  CHECK(narrow.clipped.gyro_samples > 0);
  const double limit = 32767.0 / 131.0 * (3.14159265358979323846 / 180.0);  // +-250 deg/s [rad/s]
  for (std::size_t k = 0; k < narrow.samples.size(); ++k) {
    REQUIRE(narrow.samples[k].b_omega.cwiseAbs().maxCoeff() <= limit * (32768.0 / 32767.0) + 1e-12);
    // Below the limit the value is the wide reading re-quantised: within half an LSB of 250 deg/s.
    if (narrow.samples[k].b_omega.cwiseAbs().maxCoeff() < 0.9 * limit)
      REQUIRE((narrow.samples[k].b_omega - wide.samples[k].b_omega).cwiseAbs().maxCoeff() <= 0.5 / 131.0 * 3.14159265358979323846 / 180.0 + 1e-12);
  }
  CHECK_THROWS_AS(emulate_narrower(file, 1, {3, 0}, {3, 3}), std::invalid_argument);
}

TEST_CASE("runner: real walks grouped by configuration; results do not depend on threads", "[shared]") {
  auto c = parse_sweep_config("datasets: [{kind: real, imus: [1, 2]}]\nalgorithms: [{id: 9IEZ}, {id: 15IEZ+ZARU}]\n"
                              "configurations: [C33, C03]\noutputs: {trajectory_stride: 7}\n",
                              std::string(PDR_SOURCE_DIR) + "/configs/t.yaml", pdr::test::shared_dir() + "/datasets/iez");
  const auto refs = list_recordings(c);
  REQUIRE(refs.size() == 4);
  CHECK(pdr::engine::config_code(refs[0].config) == "C33");
  CHECK(refs[1].imu == 2);
  CHECK(pdr::engine::config_code(refs[2].config) == "C03");
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = run_sweep(c, one);
  const auto b = run_sweep(c, two);
  REQUIRE(a.walks.size() == 8);
  REQUIRE(b.walks.size() == 8);
  for (std::size_t i = 0; i < a.walks.size(); ++i) {
    CHECK(a.walks[i].job == i);
    CHECK(a.walks[i].EP == b.walks[i].EP);
    CHECK(a.walks[i].ED == b.walks[i].ED);
    CHECK(a.walks[i].trajectory == b.walks[i].trajectory);
    CHECK(a.walks[i].EP > 0.0);
    CHECK(a.walks[i].EP < 0.2);  // a 22 m walk closes within a few metres
    // every 7th sample plus the last one
    CHECK(a.walks[i].trajectory.size() == (a.walks[i].samples - 1) / 7 + 1 + ((a.walks[i].samples - 1) % 7 != 0));
  }
  CHECK(a.walks[0].algorithm == "9IEZ");
  CHECK(a.walks[1].algorithm == "15IEZ+ZARU");
  CHECK(a.walks[0].walk == a.walks[1].walk);
  // a shard holds exactly its slice of the same records
  RunOptions shard;
  shard.shard = parse_shard("2/3");
  const auto s = run_sweep(c, shard);
  const auto [begin, end] = shard_range(8, shard.shard);
  REQUIRE(s.walks.size() == end - begin);
  for (std::size_t i = 0; i < s.walks.size(); ++i) CHECK(s.walks[i].EP == a.walks[begin + i].EP);
}

TEST_CASE("runner: a file format's algorithm defaults apply first, the sweep's parameters over them", "[shared]") {
  // The x-io format sets a 0.0025 s step, timestamped integration, 2 s alignment and a 0.1 s
  // detector window; listing them again must change nothing, overriding one must.
  const std::string file = pdr::test::shared_file("datasets/xio/short_walk.csv");
  const std::string head = "datasets: [{kind: files, format: xio, config: C33, files: [{path: " + file +
                           ", true_length: 25}]}]\nconfigurations: [C33]\nalgorithms:\n";
  const auto run = [&](const std::string& algorithms) {
    const auto c = parse_sweep_config(head + algorithms, std::string(PDR_SOURCE_DIR) + "/configs/t.yaml");
    return run_sweep(c, RunOptions{}).walks.at(0);
  };
  const auto plain = run("  - {id: 9IEZ}\n");
  const auto listed = run("  - {id: 9IEZ, parameters: {dt: 0.0025, time.use_timestamps: true, alignment.seconds: 2, "
                          "stance.window_s: 0.1}}\n");
  const auto fixed_step = run("  - {id: 9IEZ, parameters: {time.use_timestamps: false}}\n");
  REQUIRE(plain.failure.empty());
  CHECK(plain.EP == listed.EP);
  CHECK(plain.ED == listed.ED);
  CHECK(plain.EP < 0.02);  // the x-io short walk closes within 0.5 m with the format's timing
  CHECK(fixed_step.ED != plain.ED);
}
