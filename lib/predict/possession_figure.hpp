// Figures of ball possession (predict/possession.hpp): one frame like the paper's Fig. 7, and a
// timeline strip of a log. PNG or SVG by the file extension (plot/figure.hpp), written atomically.
//
// The frame: the field of the parameters (params.field), both teams' robots coloured by team
// (goalies labelled GK), the ball and its path to where it stops or leaves the field, each team's
// best robot ringed with its planned path to its catch point (predict/pursuit.hpp robotTrajectory;
// an opponent's first coasts through its reaction delay), the verdict in the title and both best
// times under it.
// The timeline: one strip coloured by verdict over the log's time, the share of each verdict in its
// legend, and both best times below it.
#pragma once

#include <span>
#include <string>

#include "ssltool/plot/figure.hpp"
#include "ssltool/plot/palette.hpp"
#include "ssltool/predict/possession_timeline.hpp"
#include "ssltool/predict/possession.hpp"

namespace ssl {

/// The strip colour of a verdict (the same whichever team is ours).
unsigned verdictColor(PossessionVerdict verdict);

/// The frame figure of `result` (computed from `state`, `params` and `opponent`).
/// @pre state validated (validatePossessionState) and result = predictPossession(params, opponent, state).
FieldFigure possessionFrameFigure(const PredictParams& params, const OpponentProfile& opponent, const WorldState& state,
                                  const PossessionResult& result);

/// possessionFrameFigure written to `path`. @throws as writeFieldFigure.
void writePossessionFrameFigure(const PredictParams& params, const OpponentProfile& opponent, const WorldState& state,
                                const PossessionResult& result, const std::string& path);

/// The timeline figure of `samples` (each holds until the next, as summarizeTimeline counts them).
/// @throws InputError as summarizeTimeline.
TimelineStripFigure possessionTimelineFigure(std::span<const TimelineSample> samples);

/// possessionTimelineFigure written to `path`. @throws as writeTimelineStripFigure.
void writePossessionTimelineFigure(std::span<const TimelineSample> samples, const std::string& path);

}  // namespace ssl
