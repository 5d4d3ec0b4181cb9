#pragma once
// Injected faults, for measuring what the CI gate catches (the sensitivity table of
// experiments/scripts/sensitivity.sh, docs/results/gate-sensitivity.md), never for tuning: each
// is off at its default and states
// its fault relative to whatever the recording's format and the user configured, so one
// setting means the same fault on 100, 200 and 400 Hz datasets alike.
#include "engine/parameter_info.hpp"

namespace pdr::engine {

struct FaultSettings {
  double velocity_bias = 0.0;        ///< added to the navigation-x velocity integrated into position [m/s]
  double step_error = 0.0;           ///< relative error of every integration step: dt (1 + e) [1]
  double alignment_shortfall = 0.0;  ///< the alignment window this much shorter than configured [s]
};
inline constexpr FaultSettings kNoFaults{};

template <class F>
void visit_parameters(FaultSettings& s, F&& f) {
  f(ParameterInfo{"fault.velocity_bias", "m/s", 1.0,
                  "FAULT INJECTION (gate testing; 0 = off): constant error on the navigation-x velocity integrated "
                  "into position"},
    s.velocity_bias);
  f(ParameterInfo{"fault.step_error", "1", 1.0,
                  "FAULT INJECTION (gate testing; 0 = off): every integration step dt (1 + e), timestamps included"},
    s.step_error);
  f(ParameterInfo{"fault.alignment_shortfall", "s", 1.0,
                  "FAULT INJECTION (gate testing; 0 = off): the alignment window this much shorter than configured"},
    s.alignment_shortfall);
}

}  // namespace pdr::engine
