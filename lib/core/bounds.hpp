// Physical plausibility bounds and work caps: the one table of how large (or small) a speed, a
// position, a time or a parameter may be before the library refuses it as input, and of how much
// work and output one command may ask for. SI units.
//
// The bounds are checked at the edge, where input becomes a value of the library: the scenario and
// world-state validation (predict/pursuit.hpp validateScenario, core/world_state.hpp
// validateWorldState), the parameter loader's per-key ranges (core/param_section.hpp), the
// opponent profile, the IMU CSV reader, the dribbler and heatmap settings, a simulator's packets
// (protocol/simulator_packets.hpp: refused items left out there, not thrown). Inside the bounds every
// model stays finite, so no input reaches an SSL_DEMAND; outside them the input is refused with an
// InputError naming the option or key, its value and the bound. They are generous (a ball is
// never kicked faster than 6.5 m/s; 20 m/s is allowed): they refuse nonsense, not unusual setups.
// The table in words, with the reasons and every parameter key's range: docs/bounds.md.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "ssltool/core/field.hpp"
#include "ssltool/core/vec2.hpp"

namespace ssl {

/// A closed interval [lo, hi]; NaN is in none.
struct Range {
  double lo;
  double hi;
  constexpr bool contains(double v) const { return v >= lo && v <= hi; }
};

// Quantities.
/// Any speed: a ball's or a robot's velocity (its norm), a speed limit [m/s].
inline constexpr double kMaxSpeed_mps = 20.0;
/// A speed limit (robot.v_max, an opponent's v_max) [m/s]: above 0.01, so that times stay finite.
inline constexpr Range kSpeedLimitRange_mps{0.01, kMaxSpeed_mps};
/// An acceleration limit or a deceleration's magnitude (robot.a_max, ball.acc_slide) [m/s²].
inline constexpr Range kAccelerationRange_mps2{0.01, 1000.0};
/// Positions of a world state lie within this multiple of the field's half extents (the field and
/// its boundary), on each axis. predict and heatmap keep to the field and its boundary itself.
inline constexpr double kFieldMultiple = 10.0;
/// Any length or distance a parameter gives (field dimensions, gates, noises in m) [m].
inline constexpr double kMaxLength_m = 100.0;
/// Any duration: simulated time, delays, timeouts, margins [s]: a day.
inline constexpr double kMaxDuration_s = 86400.0;
/// A time stamp (a world state's t, an IMU or vision sample's t) [s]: |t| within 10^10 s, which
/// holds Unix time up to the year 2286 and keeps differences of two stamps exact to 2 µs.
inline constexpr double kMaxTimestamp_s = 1e10;
/// The shortest time step [s]: t + dt > t for every t up to kMaxDuration_s.
inline constexpr double kMinTimeStep_s = 1e-9;
/// An angle (an orientation, a yaw reading, an offset) [rad]: |θ| within 10^6 rad (159,155 turns),
/// so that wrapping it keeps 1e-10 rad.
inline constexpr double kMaxAngle_rad = 1e6;
/// An angular speed [rad/s] (160 turns a second).
inline constexpr double kMaxAngularSpeed_radps = 1000.0;
/// An angular acceleration [rad/s²].
inline constexpr double kMaxAngularAcceleration_radps2 = 1e5;
/// A dribbler's spin speed [rad/s] (95,493 rpm: about twice the no-load speed of the fastest motors
/// in the league, so that no real team's command is refused).
inline constexpr double kMaxDribblerSpeed_radps = 1e4;
/// A kick's elevation [rad]: from flat (0) to straight up (π/2).
inline constexpr double kMaxKickAngle_rad = 1.5707963267948966;
/// A simulation speed factor (1 = real time, 0 pauses).
inline constexpr double kMaxSimulationSpeed = 1e4;
/// A sample or frame rate [Hz].
inline constexpr Range kRateRange_Hz{0.1, 1e6};
/// A mass [kg] (the ball is 0.046).
inline constexpr Range kMassRange_kg{1e-4, 100.0};
/// A stiffness [N/m].
inline constexpr Range kStiffnessRange_Npm{1e-2, 1e7};
/// A damping coefficient [N·s/m].
inline constexpr Range kDampingRange_Nspm{0.0, 1e5};
/// A force [N].
inline constexpr Range kForceRange_N{0.0, 1e3};

// The ranges that parameter keys (core/param_section.hpp) and validators share, from the above.
inline constexpr Range kSpeedRange_mps{0.0, kMaxSpeed_mps};                    ///< a speed's magnitude
inline constexpr Range kVelocityRange_mps{-kMaxSpeed_mps, kMaxSpeed_mps};      ///< a signed speed
inline constexpr Range kDecelerationRange_mps2{-kAccelerationRange_mps2.hi, -kAccelerationRange_mps2.lo};
inline constexpr Range kLengthRange_m{0.0, kMaxLength_m};                      ///< a length or distance
inline constexpr Range kPositionRange_m{-kMaxLength_m, kMaxLength_m};          ///< a coordinate without a field
inline constexpr Range kDurationRange_s{0.0, kMaxDuration_s};
inline constexpr Range kTimeStepRange_s{kMinTimeStep_s, kMaxDuration_s};
inline constexpr Range kAngleRange_rad{-kMaxAngle_rad, kMaxAngle_rad};
inline constexpr Range kAngleSizeRange_rad{0.0, kMaxAngle_rad};               ///< an angle's size, a noise
inline constexpr Range kAngularSpeedRange_radps{-kMaxAngularSpeed_radps, kMaxAngularSpeed_radps};
inline constexpr Range kAngularSpeedSizeRange_radps{0.0, kMaxAngularSpeed_radps};
inline constexpr Range kAngularAccelerationSizeRange_radps2{0.0, kMaxAngularAcceleration_radps2};
/// A dimensionless gain, ratio or count (a controller gain, updates before a track counts).
inline constexpr Range kGainRange{0.0, 1e6};
/// A seed: a whole number a double holds exactly (2^53).
inline constexpr Range kSeedRange{0.0, 9007199254740992.0};

// Caps on work and output.
/// Integration steps of one simulation run (t_end / dt, or steps taken by an adaptive run).
inline constexpr double kMaxSimulationSteps = 1e7;
/// Integration steps of every run of one command together (a sweep).
inline constexpr double kMaxTotalSimulationSteps = 1e8;
/// Runs of one command (a dribbler sweep's combinations).
inline constexpr double kMaxRuns = 1e6;
/// Steps of the pursuit search over the ball's longest path (its stop time at kMaxSpeed_mps) at
/// pursuit.dt: what one prediction may evaluate.
inline constexpr double kMaxScanSteps = 1e6;
/// Cells of one heatmap grid.
inline constexpr double kMaxGridCells = 1e8;
/// Samples of one robot trajectory (predict --trajectory).
inline constexpr double kMaxTrajectorySamples = 1e5;
/// Samples a command records to write or plot (dribbler-sim --csv and --plot, every run together).
inline constexpr double kMaxRecordedSamples = 1e6;
/// Nesting of arrays and objects in a JSON text.
inline constexpr int kMaxJsonDepth = 64;
/// Bytes of one whole-text input (a file or standard input): 256 MiB.
inline constexpr std::size_t kMaxTextInputBytes = std::size_t{256} << 20;
/// Bytes of one line of a JSON Lines input, its '\r' included and its '\n' not: 1 MiB (the input
/// itself streams, of any length: formats/json_lines.hpp).
inline constexpr std::size_t kMaxJsonLineBytes = std::size_t{1} << 20;

/// True when `v` is finite and no faster than kMaxSpeed_mps.
bool isPlausibleSpeed(const Vec2& v);

/// True when `p` is finite and within kFieldMultiple × the half extents of `field` and its boundary.
bool isPlausiblePosition(const FieldGeometry& field, const Vec2& p);

/// Refuses a velocity that is not finite or faster than kMaxSpeed_mps.
/// @throws InputError "{label}{name}: 30,0 m/s is faster than 20 m/s (docs/bounds.md)".
void checkSpeed(const Vec2& v, std::string_view label, std::string_view name);

/// Refuses a position that is not finite or not isPlausiblePosition.
/// @throws InputError "{label}{name}: 1e+308,0 m is outside 10 x the field and its boundary (|x| <= 66,
///         |y| <= 48 m; docs/bounds.md)".
void checkPosition(const FieldGeometry& field, const Vec2& p, std::string_view label, std::string_view name);

/// Refuses a number outside `range` (or not finite). `unit` ("m/s", "" for none) is printed after the bound.
/// @throws InputError "{label}{name}: expected at most 86400 s, got 1e+300" (or "at least").
void checkRange(double value, const Range& range, std::string_view unit, std::string_view label,
                std::string_view name);

/// The message of a number outside `range`: "expected at least 0.01 m/s, got 1e-300", "expected at
/// most 20 m/s, got 30", "expected a finite number, got inf".
std::string rangeMessage(double value, const Range& range, std::string_view unit);

/// A cap on work or output: refuses `count` above `cap` (and a count that is not a number).
/// @throws InputError "{label}{what}: 2e+08, more than the cap of 1e+07 (docs/bounds.md)", e.g. with
///         label "--dt: " and what "steps (t-end / dt)".
void checkCap(double count, double cap, std::string_view label, std::string_view what);

/// The main bounds in one paragraph, for the subcommands' --help: "Bounds (docs/bounds.md): ...".
std::string boundsHelpText();

}  // namespace ssl
