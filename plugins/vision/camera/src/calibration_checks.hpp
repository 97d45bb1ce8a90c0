// Checks shared by the calibration readers, reported into a DiagnosticSink.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "agarre/vision/intrinsics.hpp"
#include "agarre/vision/stereo_head.hpp"
#include "diagnostic_sink.hpp"

namespace agarre::vision {

// Warns when any coefficient is non-zero: Tsai's kappa and the like are dropped (§4.1.1).
void warn_if_distorted(const std::vector<double>& coefficients, const std::string& key, DiagnosticSink& sink);

// K -> intrinsics (intrinsics.hpp), with the conversion's errors and warnings, and a warning when
// the principal point is off the image.
std::optional<CameraIntrinsics> intrinsics_from_matrix(const Eigen::Matrix3d& k, int width_px, int height_px,
                                                       const PixelPitch& pitch, const std::string& key,
                                                       DiagnosticSink& sink, int line = 0);

void warn_if_principal_point_off_image(const CameraIntrinsics& c, const std::string& what, DiagnosticSink& sink,
                                       int line = 0);

// StereoHead::problems() as errors, warnings() as warnings.
void report_head(const StereoHead& head, DiagnosticSink& sink, int line = 0);

}  // namespace agarre::vision
