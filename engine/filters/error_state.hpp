#pragma once
// Error-state layouts with named indices. Attitude, position and velocity errors are
// estimate minus truth (the reference subtracts them); bias errors are truth minus estimate
// (so the ZARU residual w - b_w equals +db_w and biases are corrected by +=), as eq. (19)
// needs for its "+dt C" blocks (docs/methods/iez-filters.md s6).
#include "engine/filters/ekf.hpp"
#include "engine/types.hpp"

namespace pdr::engine {

/// 9IEZ: dx = [dphi, dp, dv] (docs/methods/iez-filters.md s5).
struct ErrorState9 {
  static constexpr int kSize = 9;
  static constexpr int kAtt = 0;
  static constexpr int kPos = 3;
  static constexpr int kVel = 6;
  static constexpr bool kHasBiases = false;
};

/// 15IEZ: dx = [dphi, db_w, dp, dv, db_a], the order of eq. (19) (Jimenez et al. 2010).
struct ErrorState15 {
  static constexpr int kSize = 15;
  static constexpr int kAtt = 0;
  static constexpr int kGyroBias = 3;
  static constexpr int kPos = 6;
  static constexpr int kVel = 9;
  static constexpr int kAccelBias = 12;
  static constexpr bool kHasBiases = true;
};

/// Eqs. (11)-(12) for 9 states, eq. (19) for 15, as F = I + 3x3 blocks: S = skew(f^n) with
/// gravity still in f^n (as the reference), C = C_nb of this step. Forced inline into the
/// filter's step: returned out of line, its blocks were copied through memory
/// (docs/results/speed.md, "Inlining in the IEZ step").
template <class L>
[[gnu::always_inline]] inline BlockTransition<L::kSize, L::kHasBiases ? 4 : 2> transition_blocks(const Vec3& n_f,
                                                                                                 const Mat3& C_nb,
                                                                                                 double dt) {
  BlockTransition<L::kSize, L::kHasBiases ? 4 : 2> F;
  F.blocks[0] = {L::kPos, L::kVel, dt * Mat3::Identity(), true};
  F.blocks[1] = {L::kVel, L::kAtt, -dt * skew(n_f), false};
  if constexpr (L::kHasBiases) {
    F.blocks[2] = {L::kAtt, L::kGyroBias, dt * C_nb, false};
    F.blocks[3] = {L::kVel, L::kAccelBias, dt * C_nb, false};
  }
  return F;
}

/// The same F as a dense matrix.
template <class L>
MatN<L::kSize> transition_matrix(const Vec3& n_f, const Mat3& C_nb, double dt) {
  return transition_blocks<L>(n_f, C_nb, dt).dense();
}

}  // namespace pdr::engine
