#pragma once
// The stance (zero-velocity) detector as a component every algorithm shares: the paper's
// detector (eqs. 27-28, engine/stance/paper_detector.hpp), PyShoe's SHOE, ARED, AMVD, MBGTD and
// VICON (engine/stance/zv_detectors.hpp, docs/methods/pyshoe.md s5), labels stored with the recording,
// gaitmap's ShoeZuptDetector (engine/stance/gaitmap_detector.hpp), or the adaptive detector: SHOE
// thresholded at the recording's own per-stride minima (docs/methods/adaptive-detector.md), no
// threshold to tune.
// Parameters: stance.detector, stance.threshold (the chosen detector's unit), stance.lrt_window
// (PyShoe's W), stance.labels (a label variable of the recording), and the paper detector's own.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/stance/gaitmap_detector.hpp"
#include "engine/parameter_info.hpp"
#include "engine/run_input.hpp"
#include "engine/stance/paper_detector.hpp"

namespace pdr::engine {

enum class StanceDetectorKind { kPaper, kShoe, kAred, kAmvd, kMbgtd, kVicon, kLabels, kGaitmap, kAdaptive };
inline constexpr std::array<const char*, 9> kStanceDetectorNames{"paper", "shoe",   "ared",    "amvd",    "mbgtd",
                                                                 "vicon", "labels", "gaitmap", "adaptive"};
/// Each detector's threshold unit, in kStanceDetectorNames order ("-": no single threshold).
inline constexpr std::array<const char*, 9> kStanceThresholdUnits{"-",   "1", "rad^2/s^2", "m^2/s^4", "m/s^2",
                                                                  "m/s", "-", "1",         "-"};
/// Threshold when stance.threshold is 0: near the median of PyShoe's per-trial optima on its
/// VICON trials (G_<d>_opt: SHOE 2.9e7, ARED 0.21, AMVD 0.038, MBGTD 0.42, VICON 0.094);
/// gaitmap's detector: its own default inactive_signal_threshold.
inline constexpr std::array<double, 9> kDefaultStanceThresholds{
    0.0, 3e7, 0.2, 0.04, 0.4, 0.1, 0.0, kGaitmapDefaultThreshold, 0.0};

/// A short text held by value, so settings stay constexpr-constructible.
struct ParameterText {
  std::array<char, 64> chars{};
  std::string_view view() const { return {chars.data(), std::char_traits<char>::length(chars.data())}; }
  bool assign(std::string_view s);  ///< false when longer than 63 characters
};

struct StanceSettings {
  StanceDetectorKind detector = StanceDetectorKind::kPaper;
  StanceDetectorSettings paper = kDefaultStanceDetector;  ///< eqs. (27)-(28)
  double window_s = 0.0;               ///< paper window [s] when > 0, replaces paper.window at the step dt
  int lrt_window = 5;                  ///< W of PyShoe's detectors [samples] (docs/methods/pyshoe.md s5)
  double threshold = 0.0;              ///< G in the detector's unit (kStanceThresholdUnits); 0 = default
  double shoe_sigma_a = 0.00098;       ///< SHOE accelerometer noise [m/s^2] (docs/methods/pyshoe.md s4.1)
  double shoe_sigma_w = 8.7266463e-5;  ///< SHOE gyro noise [rad/s]
  double shoe_gravity = 9.8029;        ///< SHOE gravity [m/s^2]
  ParameterText labels{};              ///< label variable of the recording (detector "labels")
  GaitmapZuptSettings gaitmap = kDefaultGaitmapZupt;  ///< detector "gaitmap"
  /// Adaptive detector (docs/methods/adaptive-detector.md): the threshold's offset above the
  /// stride minima [decades of the SHOE statistic] and their quantile [1]; the least rest/swing
  /// separation (Otsu's classes) that counts as a gait [decades]: below it the recording is one
  /// state, taken as stance (a foot that never swings).
  /// The threshold sits offset above the quantile of the per-stride minima of log10 SHOE.
  double adaptive_offset_dec = 0.5;
  double adaptive_quantile = 0.75;
  double adaptive_min_separation_dec = 1.5;
};
inline constexpr StanceSettings kDefaultStance{};

/// The tunable fields, for an algorithm's visit_parameters (engine/algorithm.hpp).
template <class F>
void visit_parameters(StanceSettings& s, F&& f) {
  std::vector<std::string> names(kStanceDetectorNames.begin(), kStanceDetectorNames.end());
  ParameterInfo det{"stance.detector", "", 1.0,
                    "stance detector: paper (eqs. 27-28), PyShoe's shoe, ared, amvd, mbgtd, vicon (needs the truth), "
                    "labels (stored with the recording), gaitmap (gaitmap's ShoeZuptDetector), or adaptive (SHOE split "
                    "from the recording itself, no threshold)"};
  det.type = ParameterType::kChoice;
  det.choices = names;
  f(det, s.detector);
  visit_parameters(s.paper, f);
  f(ParameterInfo{"stance.window_s", "s", 1.0, "paper detector window when > 0 (replaces stance.window)"}, s.window_s);
  f(ParameterInfo{"stance.lrt_window", "samples", 1.0, "window W of shoe, ared, amvd, mbgtd, vicon"}, s.lrt_window);
  ParameterInfo g{"stance.threshold", "detector unit", 1.0,
                  "G of shoe [1], ared [rad^2/s^2], amvd [m^2/s^4], mbgtd [m/s^2], vicon [m/s], gaitmap [1] (its "
                  "inactive_signal_threshold, default 2310129700); stance if below; 0 = default; or a recording value "
                  "(e.g. G_shoe_opt)"};
  g.from_recording = true;
  g.other_units = {"1", "rad^2/s^2", "m^2/s^4", "m/s^2", "m/s"};
  f(g, s.threshold);
  f(ParameterInfo{"stance.shoe_sigma_a", "m/s^2", 1.0, "SHOE accelerometer noise"}, s.shoe_sigma_a);
  f(ParameterInfo{"stance.shoe_sigma_w", "rad/s", 1.0, "SHOE gyro noise"}, s.shoe_sigma_w);
  f(ParameterInfo{"stance.shoe_gravity", "m/s^2", 1.0, "SHOE gravity"}, s.shoe_gravity);
  f(ParameterInfo{"stance.adaptive_offset", "decades", 1.0,
                  "adaptive detector: threshold above the per-stride minima of log10 SHOE"},
    s.adaptive_offset_dec);
  f(ParameterInfo{"stance.adaptive_quantile", "1", 1.0,
                  "adaptive detector: quantile of the per-stride minima the offset is added to"},
    s.adaptive_quantile);
  f(ParameterInfo{"stance.adaptive_min_separation", "decades", 1.0,
                  "adaptive detector: least rest/swing separation taken as a gait; below it all stance"},
    s.adaptive_min_separation_dec);
  ParameterInfo lab{"stance.labels", "", 1.0,
                    "label variable of the recording for detector labels (e.g. zv_vicon_opt)"};
  lab.type = ParameterType::kName;
  f(lab, s.labels);
  f(ParameterInfo{"stance.gaitmap_window", "s", 1.0, "gaitmap detector window length"}, s.gaitmap.window_s);
  f(ParameterInfo{"stance.gaitmap_overlap", "1", 1.0,
                  "gaitmap detector window overlap, a fraction of the window (rounded half to even)"},
    s.gaitmap.overlap);
  f(ParameterInfo{"stance.gaitmap_acc_variance", "m^2/s^4", 1.0, "gaitmap detector accelerometer noise variance"},
    s.gaitmap.acc_variance);
  f(ParameterInfo{"stance.gaitmap_gyr_variance", "deg^2/s^2", kRadPerDeg * kRadPerDeg,
                  "gaitmap detector gyro noise variance"},
    s.gaitmap.gyr_variance);
  f(ParameterInfo{"stance.gaitmap_gravity", "m/s^2", 1.0, "gaitmap detector gravity (gaitmap's GRAV)"},
    s.gaitmap.gravity);
}

/// Enumerated and text fields as the visitor sees them (engine/algorithm.hpp AlgorithmWith).
std::string parameter_text(StanceDetectorKind k);
bool parse_parameter_text(std::string_view text, StanceDetectorKind& k);
inline std::string parameter_text(const ParameterText& t) { return std::string(t.view()); }
inline bool parse_parameter_text(std::string_view text, ParameterText& t) { return t.assign(text); }

struct StanceOutcome {
  std::vector<std::uint8_t> stance;  ///< 1 = at rest, one per sample
  /// The test statistic T per sample, stance where T < threshold, in the detector's threshold
  /// unit (kStanceThresholdUnits): shoe, ared, amvd, mbgtd and vicon. Empty for paper (three
  /// thresholds and a window pass, eqs. 27-28) and labels (stored, not detected).
  std::vector<double> statistic;
  double threshold = 0.0;  ///< the G applied (stance.threshold, or its default)
  std::string failure;     ///< empty on success (missing labels or truth, bad window)
};

/// Runs the chosen detector on the input; `dt` converts the paper window in seconds.
StanceOutcome detect(const StanceSettings& s, const RunInput& in, double dt);

}  // namespace pdr::engine
