// agarre's own calibration file: one XML document with the model of the stereo head and the
// model of camera configuration of each camera (thesis §4.1). The format is documented, with an
// example, in docs/calibration.md; plugins/vision/camera/data/sim_stereo_head.xml is one.
//
//   <stereo_head version="1" name="..." baseline_m="0.06">
//     <camera name="left">
//       <intrinsics u0_px=".." v0_px=".." f_m=".." ku="1" kv="1" du_m=".." dv_m=".."/>
//       <image width_px="640" height_px="480"/>
//       <configuration tx_m=".." ty_m=".." tz_m=".." alpha_rad=".." beta_rad="0" gamma_rad="0"/>
//     </camera>
//     <camera name="right"> ... </camera>
//     <right_from_left tx_m="-0.06" ty_m="0" tz_m="0" alpha_rad="0" beta_rad="0" gamma_rad="0"/>
//   </stereo_head>
#pragma once

#include <filesystem>
#include <string>

#include "agarre/vision/calibration_read.hpp"
#include "agarre/vision/stereo_calibration.hpp"

namespace agarre::vision {

CalibrationRead<StereoCalibration> read_stereo_calibration_xml(const std::filesystem::path& file);
// The same from text; `source_name` stands for the file in messages.
CalibrationRead<StereoCalibration> parse_stereo_calibration_xml(const std::string& text,
                                                                const std::string& source_name);

// The document for `calibration`; reading it back gives the same values (numbers are written in
// the shortest form that reads back exactly).
std::string format_stereo_calibration_xml(const StereoCalibration& calibration);
// Writes format_stereo_calibration_xml() to `file`; false, with `error` set, when it cannot.
bool write_stereo_calibration_xml(const StereoCalibration& calibration, const std::filesystem::path& file,
                                  std::string* error = nullptr);

}  // namespace agarre::vision
