// Smoothing and prediction of the two grasp points along a sequence (thesis §7.3, future work:
// "a smoothing filter and a predictive filter such as a Kalman filter"). Off by default.
#pragma once

#include <array>
#include <deque>
#include <optional>
#include <string_view>
#include <utility>

#include <opencv2/core/types.hpp>

namespace agarre::tracking {

enum class PointFilterMode {
  none,
  exponential,     // p <- w z + (1 - w) p
  moving_average,  // mean of the last n measurements
  kalman,          // constant-velocity Kalman filter on each coordinate of each point
};

std::string_view to_string(PointFilterMode mode);

struct PointFilterParams {
  PointFilterMode mode = PointFilterMode::none;
  double exponential_weight = 0.5;  // w, weight of the new measurement, (0, 1]
  int average_length = 5;           // n, measurements averaged, >= 1
  double kalman_acceleration_px = 1.0;  // std of the unmodelled acceleration, px per step^2
  double kalman_measurement_px = 2.0;   // std of a measured grasp point, px
};

// Throws std::invalid_argument naming the parameter when a value is out of range.
void validate(const PointFilterParams& params);

class GraspPointFilter final {
 public:
  explicit GraspPointFilter(PointFilterParams params = {});
  // Forget the history (a new grasp is not the continuation of the last one).
  void reset();
  // The filtered points after this measurement (the measurement itself with mode none).
  std::pair<cv::Point2d, cv::Point2d> update(cv::Point2d p1, cv::Point2d p2);
  // Kalman only: where the points are expected at the next step; nullopt otherwise or before
  // the first measurement.
  std::optional<std::pair<cv::Point2d, cv::Point2d>> predicted() const;

 private:
  // x = (position, velocity) of one coordinate.
  struct ConstantVelocity {
    double position = 0.0, velocity = 0.0;
    double p00 = 0.0, p01 = 0.0, p11 = 0.0;  // covariance
    void start(double z, double measurement_var);
    double update(double z, double acceleration_var, double measurement_var);
  };

  PointFilterParams params_;
  bool started_ = false;
  cv::Point2d state1_, state2_;
  std::deque<std::pair<cv::Point2d, cv::Point2d>> history_;
  std::array<ConstantVelocity, 4> kalman_;
};

}  // namespace agarre::tracking
