#include "agarre/tracking/point_filter.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace agarre::tracking {

std::string_view to_string(PointFilterMode mode) {
  switch (mode) {
    case PointFilterMode::none: return "none";
    case PointFilterMode::exponential: return "exponential";
    case PointFilterMode::moving_average: return "moving_average";
    case PointFilterMode::kalman: return "kalman";
  }
  return "unknown";
}

void validate(const PointFilterParams& p) {
  if (!(p.exponential_weight > 0.0 && p.exponential_weight <= 1.0))
    throw std::invalid_argument("exponential_weight must be in (0, 1], got " + std::to_string(p.exponential_weight));
  if (p.average_length < 1)
    throw std::invalid_argument("average_length must be at least 1, got " + std::to_string(p.average_length));
  if (!(p.kalman_acceleration_px > 0.0) || !(p.kalman_measurement_px > 0.0))
    throw std::invalid_argument("kalman_acceleration_px and kalman_measurement_px must be positive");
}

void GraspPointFilter::ConstantVelocity::start(double z, double measurement_var) {
  position = z;
  velocity = 0.0;
  p00 = measurement_var;
  p01 = 0.0;
  p11 = 1e4;  // the velocity is unknown at first
}

double GraspPointFilter::ConstantVelocity::update(double z, double q, double r) {
  // Predict one step: x = F x, P = F P F' + Q, F = [1 1; 0 1], Q of a white acceleration.
  position += velocity;
  p00 += 2.0 * p01 + p11 + 0.25 * q;
  p01 += p11 + 0.5 * q;
  p11 += q;
  // Correct with the measured position.
  const double s = p00 + r;
  const double k0 = p00 / s, k1 = p01 / s;
  const double innovation = z - position;
  position += k0 * innovation;
  velocity += k1 * innovation;
  const double n00 = (1.0 - k0) * p00, n01 = (1.0 - k0) * p01, n11 = p11 - k1 * p01;
  p00 = n00;
  p01 = n01;
  p11 = n11;
  return position;
}

GraspPointFilter::GraspPointFilter(PointFilterParams params) : params_(params) { validate(params_); }

void GraspPointFilter::reset() {
  started_ = false;
  history_.clear();
}

std::pair<cv::Point2d, cv::Point2d> GraspPointFilter::update(cv::Point2d p1, cv::Point2d p2) {
  const double q = params_.kalman_acceleration_px * params_.kalman_acceleration_px;
  const double r = params_.kalman_measurement_px * params_.kalman_measurement_px;
  const std::array<double, 4> z{p1.x, p1.y, p2.x, p2.y};
  const bool first = !started_;
  started_ = true;
  switch (params_.mode) {
    case PointFilterMode::none:
      state1_ = p1, state2_ = p2;
      break;
    case PointFilterMode::exponential: {
      const double w = first ? 1.0 : params_.exponential_weight;
      state1_ = w * p1 + (1.0 - w) * state1_;
      state2_ = w * p2 + (1.0 - w) * state2_;
      break;
    }
    case PointFilterMode::moving_average: {
      history_.emplace_back(p1, p2);
      while (static_cast<int>(history_.size()) > params_.average_length) history_.pop_front();
      cv::Point2d s1, s2;
      for (const auto& [a, b] : history_) s1 += a, s2 += b;
      state1_ = s1 / static_cast<double>(history_.size());
      state2_ = s2 / static_cast<double>(history_.size());
      break;
    }
    case PointFilterMode::kalman: {
      std::array<double, 4> x{};
      for (std::size_t i = 0; i < 4; ++i) {
        if (first) {
          kalman_[i].start(z[i], r);
          x[i] = z[i];
        } else {
          x[i] = kalman_[i].update(z[i], q, r);
        }
      }
      state1_ = {x[0], x[1]};
      state2_ = {x[2], x[3]};
      break;
    }
  }
  return {state1_, state2_};
}

std::optional<std::pair<cv::Point2d, cv::Point2d>> GraspPointFilter::predicted() const {
  if (params_.mode != PointFilterMode::kalman || !started_) return std::nullopt;
  const auto ahead = [&](std::size_t i) { return kalman_[i].position + kalman_[i].velocity; };
  return std::pair{cv::Point2d(ahead(0), ahead(1)), cv::Point2d(ahead(2), ahead(3))};
}

}  // namespace agarre::tracking
