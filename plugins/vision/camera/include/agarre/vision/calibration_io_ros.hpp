// Reading ROS camera_info YAML files (camera_calibration, camera_info_manager) into the model
// of §4.1.
//
//   image_width, image_height                                      required
//   camera_name                                                    optional
//   camera_matrix            {rows: 3, cols: 3, data: [9]}  K      required
//   distortion_model, distortion_coefficients {rows, cols, data}   optional; ignored (warning if non-zero)
//   rectification_matrix     {rows: 3, cols: 3, data: [9]}  R      optional
//   projection_matrix        {rows: 3, cols: 4, data: [12]} P      optional; required for the right
//                                                                  camera of a stereo pair
// A stereo pair is two such files. Its baseline comes from the right camera's projection matrix,
// P = [fx' 0 cx' Tx; 0 fy' cy' 0; 0 0 1 0] with Tx = -fx' b:  b_{l,r} = -P[0][3] / P[0][0].
// Intrinsics come from K by default; CalibrationReadOptions::ros_intrinsics selects P's left 3x3
// block instead, the camera of the rectified images (image_rect), which is the model's ideal head.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>

#include "agarre/vision/calibration_read.hpp"
#include "agarre/vision/intrinsics.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::vision {

struct RosCameraInfo {
  std::string camera_name;
  std::string distortion_model;
  CameraIntrinsics intrinsics;  // from K or P, see CalibrationReadOptions::ros_intrinsics
  std::optional<Eigen::Matrix3d> rectification;
  std::optional<Eigen::Matrix<double, 3, 4>> projection;
};

CalibrationRead<RosCameraInfo> read_ros_camera_info(const std::filesystem::path& file,
                                                    const CalibrationReadOptions& options = {});
// The same from text; `source_name` stands for the file in messages.
CalibrationRead<RosCameraInfo> parse_ros_camera_info(const std::string& text, const std::string& source_name,
                                                     const CalibrationReadOptions& options = {});

CalibrationRead<StereoHead> read_ros_stereo_head(const std::filesystem::path& left_file,
                                                 const std::filesystem::path& right_file,
                                                 const CalibrationReadOptions& options = {});
CalibrationRead<StereoHead> parse_ros_stereo_head(const std::string& left_text, const std::string& left_name,
                                                  const std::string& right_text, const std::string& right_name,
                                                  const CalibrationReadOptions& options = {});

}  // namespace agarre::vision
