#include "ssltool/pipeline/capture_steps.hpp"

#include "ssltool/core/error.hpp"

namespace ssl {

bool CaptureSteps::add(int camera_id, double t) {
  SSL_DEMAND(camera_id >= 0 && camera_id <= kMaxCameraId);
  if (!started_ || t != time_) {
    // Case: a frame of a new capture time: the step before it tells how many cameras a step has.
    if (started_) expected_ = cameras_.count();
    cameras_.reset();
    time_ = t;
    started_ = true;
    open_ = true;
  }
  cameras_.set(static_cast<std::size_t>(camera_id));
  return open_ && expected_ > 0 && cameras_.count() >= expected_;
}

}  // namespace ssl
