// Measurement models (engine/filters/measurements.hpp): what each one selects, and what one update does.
#include "engine/filters/measurements.hpp"

#include <catch2/catch.hpp>

using namespace pdr::engine;

TEST_CASE("level floor: H picks the height error, the update pulls the height to the first stance's",
          "[engine][measurements]") {
  for (int layout = 9; layout <= 15; layout += 6) {
    INFO(layout << " states");
    const auto check = [](auto tag) {
      using L = decltype(tag);
      const auto m = level_floor_selection<L>(0.03, 0.01);  // 3 cm above the first stance, sigma 1 cm
      CHECK(m.index[0] == L::kPos + 2);
      CHECK(m.r_diag(0) == Approx(1e-4));
      CHECK(m.z(0) == 0.03);
      const auto H = m.H();
      CHECK(H.sum() == 1.0);
      CHECK(H(0, L::kPos + 2) == 1.0);
      // P with the height correlated with the vertical velocity: the scalar Kalman update.
      ErrorStateEkf<L::kSize> ekf;
      ekf.P.setIdentity();
      ekf.P *= 1e-4;
      ekf.P(L::kPos + 2, L::kPos + 2) = 4e-4;
      ekf.P(L::kPos + 2, L::kVel + 2) = ekf.P(L::kVel + 2, L::kPos + 2) = 1e-4;
      const auto dx = ekf.update(m);
      const double k_h = 4e-4 / (4e-4 + 1e-4), k_v = 1e-4 / (4e-4 + 1e-4);
      CHECK(dx(L::kPos + 2) == Approx(k_h * 0.03).epsilon(1e-12));  // 2.4 cm of the 3 removed
      CHECK(dx(L::kVel + 2) == Approx(k_v * 0.03).epsilon(1e-12));  // the correlated velocity follows
      CHECK(dx(L::kPos) == 0.0);                                    // horizontal untouched
      CHECK(ekf.P(L::kPos + 2, L::kPos + 2) == Approx(4e-4 * 1e-4 / 5e-4).epsilon(1e-12));
    };
    if (layout == 9)
      check(ErrorState9{});
    else
      check(ErrorState15{});
  }
}
