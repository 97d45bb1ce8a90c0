// Reading OpenCV cv::FileStorage calibration files (YAML, XML or JSON) into the model of §4.1.
//
// One camera, as written by OpenCV's camera calibration sample:
//   camera_matrix            3x3 K (!!opencv-matrix)                       required
//   image_width, image_height                                              required
//   distortion_coefficients  any length; non-zero values are ignored       optional
// A stereo head, as written after cv::stereoCalibrate (one file, or intrinsics and extrinsics in
// two files as OpenCV's stereo calibration sample writes them):
//   M1, M2                   3x3 K of the left (1) and right (2) camera    required
//   D1, D2                   distortion, ignored                           optional
//   image_width, image_height                                              required
//   R, T                     ^rT_l: P2 = R P1 + T                          required
// The baseline is |T| (times CalibrationReadOptions::length_unit_m); ^rT_l is kept in
// StereoHead::right_from_left. The pixel pitch of the options splits fx, fy into Tsai's
// parameters (intrinsics.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "agarre/vision/calibration_read.hpp"
#include "agarre/vision/intrinsics.hpp"
#include "agarre/vision/stereo_head.hpp"

namespace agarre::vision {

CalibrationRead<CameraIntrinsics> read_opencv_camera(const std::filesystem::path& file,
                                                     const CalibrationReadOptions& options = {});
// The same from text; `source_name` stands for the file in messages.
CalibrationRead<CameraIntrinsics> parse_opencv_camera(const std::string& text, const std::string& source_name,
                                                      const CalibrationReadOptions& options = {});

CalibrationRead<StereoHead> read_opencv_stereo_head(const std::filesystem::path& file,
                                                    const CalibrationReadOptions& options = {});
// M1, D1, M2, D2 and the image size from `intrinsics`; R and T from `extrinsics`.
CalibrationRead<StereoHead> read_opencv_stereo_head(const std::filesystem::path& intrinsics,
                                                    const std::filesystem::path& extrinsics,
                                                    const CalibrationReadOptions& options = {});
CalibrationRead<StereoHead> parse_opencv_stereo_head(const std::string& text, const std::string& source_name,
                                                     const CalibrationReadOptions& options = {});

}  // namespace agarre::vision
