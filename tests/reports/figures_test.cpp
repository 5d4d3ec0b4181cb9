#include "reports/figures.hpp"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <set>
#include <string>

using namespace pdr::reports;

namespace {
std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}
}  // namespace

TEST_CASE("figures: one trajectory figure per configuration, six box plots, every walk drawn") {
  SweepResults r;
  r.algorithms = {{"A", "9IEZ", {}}, {"B", "9IEZ+MAD", {}}};
  r.configurations = {"C00", "C33"};
  std::size_t job = 0;
  for (const auto& c : r.configurations)
    for (const auto& a : r.algorithms)
      for (int k = 0; k < 3; ++k) {
        WalkRecord w;
        w.job = job++;
        w.algorithm = a.label;
        w.config = c;
        w.EP = 0.01 * (k + 1);
        w.ED = -0.1 * (k + 1);
        w.trajectory = {{0.f, 0.f}, {8.f, 0.f}, {8.f, -2.f}, {0.f, -2.f}, {0.1f * float(k), 0.f}};
        if (k == 2 && c == "C33") w.failure = "x", w.trajectory.clear();
        r.walks.push_back(w);
      }
  const auto figs = make_figures(r);
  REQUIRE(figs.size() == 2 + 6);
  CHECK(figs[0].file == "trajectories_C00.svg");
  CHECK(count(figs[0].svg, "<polyline") == 6);
  CHECK(count(figs[1].svg, "<polyline") == 4);  // the failed walks have no path
  CHECK(count(figs[1].svg, "(2 walks)") == 2);
  for (const auto& f : figs) {
    CHECK(f.svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
    CHECK(f.svg.find("</svg>") != std::string::npos);
    CHECK(f.svg.find("nan") == std::string::npos);
  }
  // by algorithm and configuration: one box per cell
  CHECK(figs[4].file == "box_EP_by_algorithm_configuration.svg");
  CHECK(count(figs[4].svg, "fill-opacity=\"0.55\" stroke=\"#222\"/>") == 4 + 2);  // 4 boxes + 2 legend swatches
}

namespace {
/// CIE 1976 L*a*b* of an sRGB "#rrggbb" (D65 white).
std::array<double, 3> lab(const std::string& hex) {
  double rgb[3];
  for (int i = 0; i < 3; ++i) {
    const double c = std::stoi(hex.substr(1 + 2 * static_cast<std::size_t>(i), 2), nullptr, 16) / 255.0;
    rgb[i] = c > 0.04045 ? std::pow((c + 0.055) / 1.055, 2.4) : c / 12.92;
  }
  const double X = (0.4124 * rgb[0] + 0.3576 * rgb[1] + 0.1805 * rgb[2]) / 0.95047;
  const double Y = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
  const double Z = (0.0193 * rgb[0] + 0.1192 * rgb[1] + 0.9505 * rgb[2]) / 1.08883;
  const auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
  return {116.0 * f(Y) - 16.0, 500.0 * (f(X) - f(Y)), 200.0 * (f(Y) - f(Z))};
}

/// `n` algorithms on one dataset column "d" of kind `kind`, one walk each, `value(a)` its headline.
SweepResults one_dataset(std::size_t n, const std::string& kind, const std::string& metric,
                         const std::function<double(std::size_t)>& value) {
  SweepResults r;
  r.configurations = {"d"};
  for (std::size_t a = 0; a < n; ++a) {
    const auto label = "A" + std::to_string(a);
    r.algorithms.push_back({label, "9IEZ", {}});
    for (int k = 0; k < 3; ++k) {
      WalkRecord w;
      w.algorithm = label;
      w.config = "d";
      w.dataset = "files";
      w.walk = "walk" + std::to_string(k) + ".csv";
      w.truth_kind = kind;
      w.truth = {{metric, value(a) * (1.0 + 0.1 * k)}};
      const float s = 1.0f + 0.1f * float(a);
      w.trajectory = {{0.f, 0.f}, {5.f * s, 0.f}, {5.f * s, 3.f}, {0.2f, 0.1f}};
      r.walks.push_back(w);
    }
  }
  return r;
}

const Figure& named(const std::vector<Figure>& figs, const std::string& file) {
  const auto it = std::find_if(figs.begin(), figs.end(), [&](const Figure& f) { return f.file == file; });
  REQUIRE(it != figs.end());
  return *it;
}
}  // namespace

TEST_CASE("figures: at least 16 algorithms get colours apart by more than 20 CIE76 units") {
  // 20 units is well past a just noticeable difference (about 2.3); the palette's closest pair is 26.5.
  STATIC_REQUIRE(kSeriesColors >= 16);
  double closest = 1e9;
  for (std::size_t i = 0; i < kSeriesColors; ++i)
    for (std::size_t j = i + 1; j < kSeriesColors; ++j) {
      const auto a = lab(series_color(i)), b = lab(series_color(j));
      closest = std::min(closest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
    }
  CHECK(closest > 20.0);
  // And a 16-algorithm figure draws 16 colours.
  const auto figs =
      make_figures(one_dataset(16, "closed_loop", "final_displacement_3d_m", [](std::size_t) { return 1.0; }));
  const auto& svg = named(figs, "trajectory_d.svg").svg;
  std::set<std::string> strokes;
  for (auto at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) {
    const auto s = svg.find("stroke=\"", at) + 8;
    strokes.insert(svg.substr(s, 7));
  }
  CHECK(strokes.size() == 16);
}

TEST_CASE("figures: a listed-files loop gets its trajectory figure with start, end and displacement, and a box plot") {
  const auto r =
      one_dataset(2, "closed_loop", "final_displacement_3d_m", [](std::size_t a) { return 0.1 + 0.1 * double(a); });
  const auto figs = make_figures(r);
  REQUIRE(figs.size() == 2);  // no paper column: no Figs. 4-13
  const auto& traj = named(figs, "trajectory_d.svg");
  CHECK(count(traj.svg, "<polyline") == 2);         // the first walk, each algorithm
  CHECK(count(traj.svg, "stroke-dasharray") == 2);  // end to start, per algorithm
  CHECK(count(traj.svg, "<circle") == 2);
  CHECK_THAT(traj.caption, Catch::Contains("final displacement"));
  CHECK(named(figs, "box_d_final_displacement_3d_m.svg").svg.find("fill-opacity=\"0.55\"") != std::string::npos);
}

TEST_CASE("figures: a box plot whose values spread over more than a decade has a log axis, else a linear one") {
  // Values 0.01-1.2 m (a decade and more): log; 0.5-1.2 m: linear.
  const auto wide = make_figures(
      one_dataset(3, "trajectory", "ate_2d_m", [](std::size_t a) { return std::pow(10.0, double(a) - 2.0); }));
  const auto& log_box = named(wide, "box_d_ate_2d_m.svg");
  CHECK_THAT(log_box.svg, Catch::Contains("ate_2d_m (log scale)"));
  CHECK_THAT(log_box.caption, Catch::Contains("log axis"));
  for (const auto* tick : {">0.01<", ">0.1<", ">1<"}) CHECK_THAT(log_box.svg, Catch::Contains(tick));
  const auto narrow =
      make_figures(one_dataset(3, "trajectory", "ate_2d_m", [](std::size_t a) { return 0.5 + 0.25 * double(a); }));
  CHECK_THAT(named(narrow, "box_d_ate_2d_m.svg").svg, !Catch::Contains("log scale"));
  // A zero cannot sit on a log axis: linear, whatever the spread.
  const auto zero = make_figures(one_dataset(3, "trajectory", "ate_2d_m", [](std::size_t a) { return double(a); }));
  CHECK_THAT(named(zero, "box_d_ate_2d_m.svg").svg, !Catch::Contains("log scale"));
}
