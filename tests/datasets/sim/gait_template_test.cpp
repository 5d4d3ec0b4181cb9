#include "datasets/sim/gait_template.hpp"

#include <catch2/catch.hpp>

using namespace pdr::datasets::sim;

namespace {
// The template at stride phase u for a stride of T seconds, with its time derivatives.
Jet at(const BSpline40& c, double u, double T) { return bspline(c, Jet{u, 1.0 / T, 0.0}); }
}  // namespace

TEST_CASE("template strides join smoothly: value, rate and acceleration vanish at both ends", "[sim]") {
  const GaitTemplate& g = kRealGaitTemplate;
  for (const BSpline40* c : {&g.yaw_deg, &g.pitch_deg, &g.roll_deg}) {
    for (double u : {0.0, 1.0}) {
      const Jet x = at(*c, u, 1.3);
      CHECK(x.v == Approx(0.0).margin(1e-12));
      CHECK(x.d1 == Approx(0.0).margin(1e-9));
      CHECK(x.d2 == Approx(0.0).margin(1e-6));
    }
  }
  CHECK(at(g.progression, 0.0, 1.3).v == Approx(0.0).margin(1e-12));
  CHECK(at(g.progression, 1.0, 1.3).v == Approx(1.0).margin(1e-12));
  CHECK(at(g.progression, 1.0, 1.3).d1 == Approx(0.0).margin(1e-9));
}

TEST_CASE("the B-spline's derivatives are those of its value", "[sim]") {
  const double T = 1.3, h = 1e-5;
  for (double u : {0.2, 0.47, 0.52, 0.8}) {
    const Jet x = at(kRealGaitTemplate.pitch_deg, u, T);
    const double lo = at(kRealGaitTemplate.pitch_deg, u - h, T).v, hi = at(kRealGaitTemplate.pitch_deg, u + h, T).v;
    CHECK(x.d1 == Approx((hi - lo) / (2.0 * h * T)).epsilon(1e-6));
    CHECK(x.d2 == Approx((hi - 2.0 * x.v + lo) / (h * T * h * T)).epsilon(1e-3));
  }
}

TEST_CASE("the template's stride has the real walks' shape (docs/methods/simulator.md s1)", "[sim]") {
  // Pitch (toe down +) from the template at the median stride time: toe-off about 55 deg,
  // heel strike about -22 deg, and between loading and heel-off the foot keeps rolling forward
  // at 10-20 deg/s, below the detector's 0.6 rad/s (34 deg/s) but above half of it for part
  // of the time: that is why halving the threshold cuts real stance samples.
  const double T = 1.305;
  double peak = -1e9, low = 1e9, peak_rate = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const Jet p = at(kRealGaitTemplate.pitch_deg, k / 1000.0, T);
    peak = std::max(peak, p.v), low = std::min(low, p.v), peak_rate = std::max(peak_rate, p.d1);
  }
  CHECK(peak == Approx(56.0).margin(3.0));
  CHECK(low == Approx(-22.0).margin(2.0));
  CHECK(peak_rate == Approx(380.0).margin(40.0));  // real toe-off peak 283-442 deg/s
  int slow = 0;
  for (double u = 0.10; u < 0.30; u += 0.01) {
    const double rate = at(kRealGaitTemplate.pitch_deg, u, T).d1;
    CHECK(rate > 5.0);
    CHECK(rate < 34.0);
    slow += rate > 17.0;
  }
  CHECK(slow > 0);
}
