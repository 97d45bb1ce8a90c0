#include "calibration_checks.hpp"

#include <algorithm>

#include "number_format.hpp"

namespace agarre::vision {

void warn_if_distorted(const std::vector<double>& coefficients, const std::string& key, DiagnosticSink& sink) {
  if (std::any_of(coefficients.begin(), coefficients.end(), [](double c) { return c != 0.0; })) {
    sink.warning("non-zero distortion coefficients in " + key + " are ignored: the model assumes narrow-angle lenses");
  }
}

void warn_if_principal_point_off_image(const CameraIntrinsics& c, const std::string& what, DiagnosticSink& sink,
                                       int line) {
  if (!c.contains({c.u0_px, c.v0_px})) {
    sink.warning(what + " principal point (" + format_number(c.u0_px) + ", " + format_number(c.v0_px) +
                     ") px lies outside the " + std::to_string(c.width_px) + "x" + std::to_string(c.height_px) +
                     " image",
                 line);
  }
}

std::optional<CameraIntrinsics> intrinsics_from_matrix(const Eigen::Matrix3d& k, int width_px, int height_px,
                                                       const PixelPitch& pitch, const std::string& key,
                                                       DiagnosticSink& sink, int line) {
  auto converted = from_camera_matrix(k, width_px, height_px, pitch, key);
  for (auto& e : converted.errors) sink.error(std::move(e), line);
  for (auto& w : converted.warnings) sink.warning(std::move(w), line);
  if (converted.intrinsics) warn_if_principal_point_off_image(*converted.intrinsics, key, sink, line);
  return converted.intrinsics;
}

void report_head(const StereoHead& head, DiagnosticSink& sink, int line) {
  for (auto& p : head.problems()) sink.error(std::move(p), line);
  for (auto& w : head.warnings()) sink.warning(std::move(w), line);
}

}  // namespace agarre::vision
