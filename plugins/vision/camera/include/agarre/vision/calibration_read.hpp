// What the calibration readers return: the model, or the errors that prevented it, plus warnings
// about what the model ignores. Every message names the file and, where the format allows, the
// line ("calib.yaml: camera_matrix has 8 values, expected 9").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agarre/vision/intrinsics.hpp"

namespace agarre::vision {

enum class Severity { warning, error };

struct CalibrationDiagnostic {
  Severity severity = Severity::error;
  std::string file;  // the path or name the reader was given
  int line = 0;      // 1-based; 0 when the format gives no line (fields of YAML files)
  std::string message;

  // "file:line: message" for errors, "file:line: warning: message" for warnings (no ":line"
  // when line is 0), as compilers print them.
  std::string str() const;
};

// Joins the messages of the given severity with str(), in file order.
std::vector<std::string> messages_of(const std::vector<CalibrationDiagnostic>& diagnostics, Severity severity);

template <class Model>
struct CalibrationRead {
  std::optional<Model> model;  // set if and only if there is no error
  std::vector<CalibrationDiagnostic> diagnostics;

  bool ok() const { return model.has_value(); }
  std::vector<std::string> errors() const { return messages_of(diagnostics, Severity::error); }
  std::vector<std::string> warnings() const { return messages_of(diagnostics, Severity::warning); }
};

// Where to read intrinsics from in a ROS camera_info file.
enum class RosIntrinsicsSource {
  camera_matrix,      // K: the camera as calibrated, for unrectified images
  projection_matrix,  // the left 3x3 block of P: the rectified camera, for images from image_rect
};

struct CalibrationReadOptions {
  // Pixel pitch (d_u, d_v) used to split fx, fy of a camera matrix into Tsai's f and k_u
  // (intrinsics.hpp); it changes no projection. Give the sensor's value when it is known.
  PixelPitch pixel_pitch = PixelPitch::nominal();
  // Metres per unit of OpenCV's stereo translation T, which is in the unit of the calibration
  // target's square size: 0.001 when the squares were given in millimetres.
  double length_unit_m = 1.0;
  RosIntrinsicsSource ros_intrinsics = RosIntrinsicsSource::camera_matrix;
};

// A baseline longer than this is reported as a probable unit mistake.
inline constexpr double kImplausibleBaselineM = 2.0;

}  // namespace agarre::vision
