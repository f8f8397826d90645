// The league's fixed-loss chip model: a chipped ball flies ballistically and loses a fixed fraction of
// its speed at each touchdown (ssl-facts.md §2: TIGERs' ChipBallTrajectory, the geometry packet's
// BallModelChipFixedLoss). Units: m, s, m/s; z is the height of the ball's lowest point above the
// ground (0 when it rests), vz upwards.
//
// At a touchdown the vertical speed turns upwards and is scaled by `z`, the horizontal velocity by
// `xy_first_hop` (the first touchdown) or `xy_other_hops` (every later one). The flight ends when the
// next hop's apex would be lower than a minimum height; its owner (the simulator) decides that
// height. Not modelled: spin, air drag, the hop's dependence on the ground.
#pragma once

#include "ssltool/core/vec2.hpp"

namespace ssl {

/// Gravity of the ballistic flight [m/s²].
inline constexpr double kGravity_mps2 = 9.81;

/// The chip model's damping factors per touchdown [−], each in [0, 1].
struct ChipBallDamping {
  double xy_first_hop = 0;   ///< horizontal velocity kept at the first touchdown
  double xy_other_hops = 0;  ///< horizontal velocity kept at every later touchdown
  double z = 0;              ///< vertical speed kept (and turned upwards) at every touchdown
};

/// The ball's velocity right after a touchdown.
struct ChipBounce {
  Vec2 v_F = Vec2::Zero();  ///< horizontal velocity [m/s, field frame]
  double vz = 0;            ///< vertical speed, ≥ 0 [m/s]
};

/// The touchdown of a ball arriving with horizontal velocity `v_F` and vertical speed `vz` (≤ 0);
/// `first` for the first touchdown after the kick.
inline ChipBounce chipTouchdown(const ChipBallDamping& damping, const Vec2& v_F, double vz, bool first) {
  const double xy = first ? damping.xy_first_hop : damping.xy_other_hops;
  return ChipBounce{xy * v_F, damping.z * (vz < 0 ? -vz : vz)};
}

/// The apex of a hop that leaves the ground at vertical speed `vz` ≥ 0: vz²/(2g) [m].
inline double chipApexHeight(double vz) { return vz * vz / (2 * kGravity_mps2); }

}  // namespace ssl
