// The colours every figure gives the league's things, so that a team looks the same in a
// possession frame, a simulator's paths and any figure to come: its robots' fill, its paths' line
// (a darker yellow than the fill, to stand out on the green), and the ball's path. 0xRRGGBB.
#pragma once

#include "ssltool/core/world_state.hpp"

namespace ssl {

inline constexpr unsigned kBlueTeamColour = 0x1f5fbf;
inline constexpr unsigned kYellowTeamFill = 0xf2c500;
inline constexpr unsigned kYellowTeamLine = 0xc79a00;
inline constexpr unsigned kBallPathColour = 0xff7f0e;

/// A team's robots.
inline unsigned teamFill(TeamColor team) { return team == TeamColor::kBlue ? kBlueTeamColour : kYellowTeamFill; }
/// A team's paths.
inline unsigned teamLine(TeamColor team) { return team == TeamColor::kBlue ? kBlueTeamColour : kYellowTeamLine; }

}  // namespace ssl
