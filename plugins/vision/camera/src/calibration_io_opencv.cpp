#include "agarre/vision/calibration_io_opencv.hpp"

#include <memory>

#include "calibration_checks.hpp"
#include "filestorage_fields.hpp"
#include "number_format.hpp"

namespace agarre::vision {
namespace {

// A file's text (nothing when it could not be read) and where its diagnostics go.
struct Source {
  std::optional<std::string> text;
  DiagnosticSink sink;

  static Source load(const std::filesystem::path& file, std::vector<CalibrationDiagnostic>& out) {
    Source s{std::nullopt, DiagnosticSink(file.string(), out)};
    s.text = read_calibration_file(file, s.sink);
    return s;
  }
  static Source from_text(const std::string& text, const std::string& name, std::vector<CalibrationDiagnostic>& out) {
    Source s{text, DiagnosticSink(name, out)};
    if (!check_not_blank(text, s.sink)) s.text.reset();
    return s;
  }
};

std::optional<CameraIntrinsics> camera_from(Source& src, const CalibrationReadOptions& options) {
  if (!src.text) return std::nullopt;
  const auto fs = open_file_storage(*src.text, src.sink);
  if (!fs) return std::nullopt;
  std::optional<CameraIntrinsics> camera;
  try {
    const cv::FileNode root = fs->root();
    const auto k = read_matrix(root, "camera_matrix", 3, 3, src.sink);
    const auto width = read_positive_int(root, "image_width", src.sink);
    const auto height = read_positive_int(root, "image_height", src.sink);
    if (has_field(root, "distortion_coefficients")) {
      if (const auto d = read_coefficients(root, "distortion_coefficients", src.sink))
        warn_if_distorted(*d, "distortion_coefficients", src.sink);
    }
    if (k && width && height)
      camera = intrinsics_from_matrix(*k, *width, *height, options.pixel_pitch, "camera_matrix", src.sink);
  } catch (const std::exception& e) {
    report_unexpected_exception(e, src.sink);
  }
  if (src.sink.has_errors()) return std::nullopt;
  return camera;
}

std::optional<Eigen::Vector3d> read_translation(const cv::FileNode& root, DiagnosticSink& sink) {
  if (!has_field(root, "T")) {
    sink.error("T is missing");
    return std::nullopt;
  }
  // stereoCalibrate writes T as 3x1; 1x3 or a plain list are accepted as well.
  const auto values = read_coefficients(root, "T", sink);
  if (!values) return std::nullopt;
  if (values->size() != 3) {
    sink.error("T has " + std::to_string(values->size()) + " values, expected 3");
    return std::nullopt;
  }
  return Eigen::Vector3d((*values)[0], (*values)[1], (*values)[2]);
}

// `extr` may be the same source as `intr`.
std::optional<StereoHead> head_from(Source& intr, Source& extr, const CalibrationReadOptions& options) {
  const bool one_file = &intr == &extr;
  if (!intr.text || !extr.text) return std::nullopt;
  const auto intr_fs = open_file_storage(*intr.text, intr.sink);
  const auto extr_fs = one_file ? nullptr : open_file_storage(*extr.text, extr.sink);
  if (!intr_fs || (!one_file && !extr_fs)) return std::nullopt;
  auto failed = [&] { return intr.sink.has_errors() || extr.sink.has_errors(); };
  StereoHead head;
  try {
    const cv::FileNode iroot = intr_fs->root();
    const cv::FileNode eroot = one_file ? iroot : extr_fs->root();
    const auto m1 = read_matrix(iroot, "M1", 3, 3, intr.sink);
    const auto m2 = read_matrix(iroot, "M2", 3, 3, intr.sink);
    for (const char* key : {"D1", "D2"}) {
      if (!has_field(iroot, key)) continue;
      if (const auto d = read_coefficients(iroot, key, intr.sink)) warn_if_distorted(*d, key, intr.sink);
    }
    const auto width = read_positive_int(iroot, "image_width", intr.sink);
    const auto height = read_positive_int(iroot, "image_height", intr.sink);
    const auto r = read_matrix(eroot, "R", 3, 3, extr.sink);
    const auto t = read_translation(eroot, extr.sink);
    if (width && height && m1 && m2) {
      const auto left = intrinsics_from_matrix(*m1, *width, *height, options.pixel_pitch, "M1", intr.sink);
      const auto right = intrinsics_from_matrix(*m2, *width, *height, options.pixel_pitch, "M2", intr.sink);
      if (left) head.left = *left;
      if (right) head.right = *right;
    }
    if (r && t) {
      Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
      m.topLeftCorner<3, 3>() = *r;
      m.topRightCorner<3, 1>() = *t * options.length_unit_m;
      std::string why;
      if (const auto right_from_left = RigidTransform::from_matrix(m, &why)) {
        // The right camera's origin in the left frame, -R^t T, must be on the +X side (eq. 4.5).
        const Eigen::Vector3d origin = right_from_left->inverse().translation_m();
        if (!(origin.x() > 0.0)) {
          extr.sink.error("T = (" + format_number((*t)(0)) + ", " + format_number((*t)(1)) + ", " +
                          format_number((*t)(2)) +
                          ") puts the right camera on the left of the left one; stereoCalibrate gives T = (-b, 0, 0) "
                          "for a head whose second camera is on the right: are M1 and M2 swapped?");
        }
        head.right_from_left = *right_from_left;
        head.baseline_m = right_from_left->translation_m().norm();  // b_{l,r} = |T|
        if (head.baseline_m > kImplausibleBaselineM) {
          extr.sink.warning("baseline |T| = " + format_number(head.baseline_m) +
                            " m is implausible for a stereo head: if T is in millimetres, set length_unit_m "
                            "to 0.001");
        }
      } else {
        extr.sink.error("R is not a rotation matrix: " + why);
      }
    }
    if (!failed()) report_head(head, extr.sink);
  } catch (const std::exception& e) {
    report_unexpected_exception(e, intr.sink);
  }
  if (failed()) return std::nullopt;
  return head;
}

}  // namespace

CalibrationRead<CameraIntrinsics> read_opencv_camera(const std::filesystem::path& file,
                                                     const CalibrationReadOptions& options) {
  CalibrationRead<CameraIntrinsics> result;
  Source src = Source::load(file, result.diagnostics);
  result.model = camera_from(src, options);
  return result;
}

CalibrationRead<CameraIntrinsics> parse_opencv_camera(const std::string& text, const std::string& source_name,
                                                      const CalibrationReadOptions& options) {
  CalibrationRead<CameraIntrinsics> result;
  Source src = Source::from_text(text, source_name, result.diagnostics);
  result.model = camera_from(src, options);
  return result;
}

CalibrationRead<StereoHead> read_opencv_stereo_head(const std::filesystem::path& file,
                                                    const CalibrationReadOptions& options) {
  CalibrationRead<StereoHead> result;
  Source src = Source::load(file, result.diagnostics);
  result.model = head_from(src, src, options);
  return result;
}

CalibrationRead<StereoHead> read_opencv_stereo_head(const std::filesystem::path& intrinsics,
                                                    const std::filesystem::path& extrinsics,
                                                    const CalibrationReadOptions& options) {
  CalibrationRead<StereoHead> result;
  Source intr = Source::load(intrinsics, result.diagnostics);
  Source extr = Source::load(extrinsics, result.diagnostics);
  result.model = head_from(intr, extr, options);
  return result;
}

CalibrationRead<StereoHead> parse_opencv_stereo_head(const std::string& text, const std::string& source_name,
                                                     const CalibrationReadOptions& options) {
  CalibrationRead<StereoHead> result;
  Source src = Source::from_text(text, source_name, result.diagnostics);
  result.model = head_from(src, src, options);
  return result;
}

}  // namespace agarre::vision
