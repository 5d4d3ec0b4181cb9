#include "reports/figures.hpp"

#include <catch2/catch.hpp>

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
