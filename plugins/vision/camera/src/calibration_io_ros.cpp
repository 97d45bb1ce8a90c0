#include "agarre/vision/calibration_io_ros.hpp"

#include "calibration_checks.hpp"
#include "filestorage_fields.hpp"
#include "number_format.hpp"

namespace agarre::vision {
namespace {

std::optional<RosCameraInfo> camera_info_from(const std::optional<std::string>& text, DiagnosticSink& sink,
                                              const CalibrationReadOptions& options) {
  if (!text) return std::nullopt;
  const auto fs = open_file_storage(*text, sink);
  if (!fs) return std::nullopt;
  RosCameraInfo info;
  try {
    const cv::FileNode root = fs->root();
    const auto width = read_positive_int(root, "image_width", sink);
    const auto height = read_positive_int(root, "image_height", sink);
    if (has_field(root, "camera_name")) {
      if (auto name = read_text(root, "camera_name", sink)) info.camera_name = std::move(*name);
    }
    const auto k = read_matrix(root, "camera_matrix", 3, 3, sink);
    if (has_field(root, "distortion_model")) {
      if (auto model = read_text(root, "distortion_model", sink)) info.distortion_model = std::move(*model);
    }
    if (has_field(root, "distortion_coefficients")) {
      if (const auto d = read_coefficients(root, "distortion_coefficients", sink))
        warn_if_distorted(*d, "distortion_coefficients", sink);
    }
    if (has_field(root, "rectification_matrix")) {
      if (const auto r = read_matrix(root, "rectification_matrix", 3, 3, sink)) info.rectification = *r;
    }
    if (has_field(root, "projection_matrix")) {
      if (const auto p = read_matrix(root, "projection_matrix", 3, 4, sink)) info.projection = *p;
    }
    const bool from_projection = options.ros_intrinsics == RosIntrinsicsSource::projection_matrix;
    if (from_projection && !has_field(root, "projection_matrix")) {
      sink.error("projection_matrix is missing; it is needed to read the rectified camera (ros_intrinsics)");
    }
    if (width && height && k && (!from_projection || info.projection)) {
      const Eigen::Matrix3d source =
          from_projection ? Eigen::Matrix3d(info.projection->leftCols<3>()) : Eigen::Matrix3d(*k);
      const char* key = from_projection ? "projection_matrix" : "camera_matrix";
      if (const auto c = intrinsics_from_matrix(source, *width, *height, options.pixel_pitch, key, sink))
        info.intrinsics = *c;
    }
    if (!from_projection && info.rectification && !info.rectification->isApprox(Eigen::Matrix3d::Identity(), 1e-9)) {
      sink.warning(
          "rectification_matrix is not the identity: the model assumes parallel optical axes; for a stereo pair, "
          "use rectified images and read the intrinsics from projection_matrix");
    }
  } catch (const std::exception& e) {
    report_unexpected_exception(e, sink);
  }
  if (sink.has_errors()) return std::nullopt;
  return info;
}

}  // namespace

CalibrationRead<RosCameraInfo> read_ros_camera_info(const std::filesystem::path& file,
                                                    const CalibrationReadOptions& options) {
  CalibrationRead<RosCameraInfo> result;
  DiagnosticSink sink(file.string(), result.diagnostics);
  result.model = camera_info_from(read_calibration_file(file, sink), sink, options);
  return result;
}

CalibrationRead<RosCameraInfo> parse_ros_camera_info(const std::string& text, const std::string& source_name,
                                                     const CalibrationReadOptions& options) {
  CalibrationRead<RosCameraInfo> result;
  DiagnosticSink sink(source_name, result.diagnostics);
  result.model = camera_info_from(check_not_blank(text, sink) ? std::optional(text) : std::nullopt, sink, options);
  return result;
}

namespace {

std::optional<StereoHead> head_from(const std::optional<RosCameraInfo>& left, DiagnosticSink& left_sink,
                                    const std::optional<RosCameraInfo>& right, DiagnosticSink& right_sink) {
  if (!left || !right) return std::nullopt;
  StereoHead head;
  head.left = left->intrinsics;
  head.right = right->intrinsics;
  if (left->projection && (*left->projection)(0, 3) != 0.0) {
    left_sink.warning("projection_matrix P[0][3] is " + format_number((*left->projection)(0, 3)) +
                      ", expected 0 for the left camera of a stereo pair: are left and right swapped?");
  }
  if (!right->projection) {
    right_sink.error(
        "projection_matrix is missing: the baseline of a ROS stereo pair is -P[0][3] / P[0][0] of the right camera");
    return std::nullopt;
  }
  const auto& p = *right->projection;
  if (!(p(0, 0) > 0.0)) {
    right_sink.error("projection_matrix P[0][0] must be positive, got " + format_number(p(0, 0)));
    return std::nullopt;
  }
  head.baseline_m = p(0, 3) == 0.0 ? 0.0 : -p(0, 3) / p(0, 0);
  if (!(head.baseline_m > 0.0)) {
    right_sink.error("projection_matrix gives a baseline -P[0][3] / P[0][0] of " + format_number(head.baseline_m) +
                     " m, expected a positive length: is this the right camera's file?");
    return std::nullopt;
  }
  if (head.baseline_m > kImplausibleBaselineM) {
    right_sink.warning("baseline -P[0][3] / P[0][0] = " + format_number(head.baseline_m) +
                       " m is implausible for a stereo head");
  }
  report_head(head, right_sink);
  if (right_sink.has_errors()) return std::nullopt;
  return head;
}

}  // namespace

CalibrationRead<StereoHead> read_ros_stereo_head(const std::filesystem::path& left_file,
                                                 const std::filesystem::path& right_file,
                                                 const CalibrationReadOptions& options) {
  CalibrationRead<StereoHead> result;
  DiagnosticSink left_sink(left_file.string(), result.diagnostics);
  DiagnosticSink right_sink(right_file.string(), result.diagnostics);
  const auto left = camera_info_from(read_calibration_file(left_file, left_sink), left_sink, options);
  const auto right = camera_info_from(read_calibration_file(right_file, right_sink), right_sink, options);
  result.model = head_from(left, left_sink, right, right_sink);
  return result;
}

CalibrationRead<StereoHead> parse_ros_stereo_head(const std::string& left_text, const std::string& left_name,
                                                  const std::string& right_text, const std::string& right_name,
                                                  const CalibrationReadOptions& options) {
  CalibrationRead<StereoHead> result;
  DiagnosticSink left_sink(left_name, result.diagnostics);
  DiagnosticSink right_sink(right_name, result.diagnostics);
  const auto left = camera_info_from(check_not_blank(left_text, left_sink) ? std::optional(left_text) : std::nullopt,
                                     left_sink, options);
  const auto right = camera_info_from(
      check_not_blank(right_text, right_sink) ? std::optional(right_text) : std::nullopt, right_sink, options);
  result.model = head_from(left, left_sink, right, right_sink);
  return result;
}

}  // namespace agarre::vision
