// The parameters of the prediction (predict/pursuit.hpp): the ball model, the robot limits, the
// pursuit search and the field, the sections the SSL_HD predict path reads. Trivially copyable, so
// that the CUDA heatmap kernel takes it by value. Params (params/params.hpp) extends it with the
// other sections, so a Params is passed wherever a PredictParams is asked for.
#pragma once

#include <type_traits>

#include "ssltool/core/field.hpp"
#include "ssltool/model/ball_params.hpp"
#include "ssltool/model/robot_params.hpp"
#include "ssltool/predict/pursuit_params.hpp"

namespace ssl {

struct PredictParams {
  BallParams ball;
  RobotParams robot;
  PursuitParams pursuit;
  FieldGeometry field;
};
static_assert(std::is_trivially_copyable_v<PredictParams>);

}  // namespace ssl
