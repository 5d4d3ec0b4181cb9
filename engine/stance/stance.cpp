#include <limits>
#include "engine/stance/stance.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include "engine/ins/time_step.hpp"
#include "engine/stance/zv_detectors.hpp"

namespace pdr::engine {

bool ParameterText::assign(std::string_view s) {
  if (s.size() >= chars.size()) return false;
  chars.fill('\0');
  std::copy(s.begin(), s.end(), chars.begin());
  return true;
}

std::string parameter_text(StanceDetectorKind k) { return kStanceDetectorNames[static_cast<std::size_t>(k)]; }

bool parse_parameter_text(std::string_view text, StanceDetectorKind& k) {
  for (std::size_t i = 0; i < kStanceDetectorNames.size(); ++i)
    if (text == kStanceDetectorNames[i]) {
      k = static_cast<StanceDetectorKind>(i);
      return true;
    }
  return false;
}

StanceOutcome detect(const StanceSettings& s, const RunInput& in, double dt) {
  StanceOutcome out;
  const auto kind = static_cast<std::size_t>(s.detector);
  const double G = s.threshold > 0.0 ? s.threshold : kDefaultStanceThresholds[kind];
  const int W = s.lrt_window;
  double threshold = G;  // the adaptive detector sets its own from the recording
  if (s.detector == StanceDetectorKind::kAdaptive && s.threshold > 0.0) {
    out.failure =
        "stance.threshold does not apply to stance.detector=adaptive (it sets its own; stance.adaptive_offset shifts "
        "it)";
    return out;
  }
  if (s.detector != StanceDetectorKind::kPaper && s.detector != StanceDetectorKind::kLabels && W < 1) {
    out.failure = "stance.lrt_window must be at least 1 sample";
    return out;
  }
  switch (s.detector) {
    case StanceDetectorKind::kPaper: {
      StanceDetectorSettings p = s.paper;
      if (s.window_s > 0.0) p.window = samples_in(s.window_s, dt);
      out.stance = detect_stance(in.imu, p);
      break;
    }
    case StanceDetectorKind::kShoe:
      out.statistic =
          shoe_statistic(in.imu, W, s.shoe_sigma_a * s.shoe_sigma_a, s.shoe_sigma_w * s.shoe_sigma_w, s.shoe_gravity);
      break;
    case StanceDetectorKind::kAred:
      out.statistic = ared_statistic(in.imu, W);
      break;
    case StanceDetectorKind::kAmvd:
      out.statistic = amvd_statistic(in.imu, W);
      break;
    case StanceDetectorKind::kMbgtd:
      if (W < 2) {
        out.failure = "MBGTD needs stance.lrt_window of at least 2 samples";
        return out;
      }
      out.statistic = mbgtd_statistic(in.imu, W);
      break;
    case StanceDetectorKind::kVicon:
      if (!in.truth_pos || in.truth_pos->size() != in.imu.size()) {
        out.failure = "the VICON detector needs a truth position per IMU sample, which this recording does not have";
        return out;
      }
      if (W % 2 == 0) {
        out.failure = "the VICON detector needs an odd stance.lrt_window, got " + std::to_string(W);
        return out;
      }
      if (in.imu.size() < static_cast<std::size_t>(W) + 2) {
        out.failure = "too few samples for the VICON detector's moving average";
        return out;
      }
      out.statistic = vicon_statistic(*in.truth_pos, in.imu, W);
      break;
    case StanceDetectorKind::kGaitmap: {
      auto z = detect_gaitmap_zupts(in.imu, s.gaitmap, G, dt);
      if (!z.failure.empty()) {
        out.failure = z.failure;
        return out;
      }
      out.stance = std::move(z.zupt);
      break;
    }
    case StanceDetectorKind::kAdaptive: {
      out.statistic =
          shoe_statistic(in.imu, W, s.shoe_sigma_a * s.shoe_sigma_a, s.shoe_sigma_w * s.shoe_sigma_w, s.shoe_gravity);
      const auto split = adaptive_split(out.statistic, 0.0);
      // One state only (no gait in the statistic): a foot that never swings is at rest.
      if (!split.two_classes || split.separation_dec < s.adaptive_min_separation_dec) {
        out.threshold = std::numeric_limits<double>::infinity();
        out.stance.assign(out.statistic.size(), 1);
        return out;
      }
      threshold = stride_threshold(out.statistic, dt, s.adaptive_quantile, s.adaptive_offset_dec).threshold;
      break;
    }
    case StanceDetectorKind::kLabels: {
      const std::string name(s.labels.view());
      std::string known;
      if (in.labels)
        for (const auto& [n, v] : *in.labels) known += (known.empty() ? "" : ", ") + n;
      const auto it = in.labels ? in.labels->find(name) : StanceLabelSet::const_iterator{};
      if (name.empty() || !in.labels || it == in.labels->end()) {
        out.failure = name.empty() ? "stance.detector=labels needs stance.labels=<label variable>"
                                   : "the recording has no stance labels '" + name +
                                         "' (it has: " + (known.empty() ? "none" : known) + ")";
        return out;
      }
      if (it->second.size() != in.imu.size()) {
        out.failure = "stance labels '" + name + "' have " + std::to_string(it->second.size()) + " values for " +
                      std::to_string(in.imu.size()) + " samples";
        return out;
      }
      out.stance = it->second;
      break;
    }
  }
  // One threshold test for every detector with a statistic (zv[n] = T[n] < G).
  if (!out.statistic.empty()) {
    out.threshold = threshold;
    out.stance = labels_below(out.statistic, threshold);
  }
  return out;
}

}  // namespace pdr::engine
