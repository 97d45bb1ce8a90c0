// The stereo-head calibration a control component or tool works with: the agarre stereo XML
// file it is given (docs/calibration.md), or, when none is given, the simulated head of
// plugins/vision/camera/data/sim_stereo_head.xml, compiled in (simulated_calibration_xml.hpp),
// which includes the cameras' configurations ^lT_e and ^rT_e.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agarre/control/simulated_calibration_xml.hpp"
#include "agarre/vision/calibration_io_xml.hpp"
#include "agarre/vision/stereo_calibration.hpp"

namespace agarre::control {

struct CalibrationChoice {
  std::optional<vision::StereoCalibration> calibration;
  std::string error;  // why not, naming the file; empty when `calibration` is set
};

inline std::string join_sentences(const std::vector<std::string>& sentences) {
  std::string out;
  for (const std::string& s : sentences) out += (out.empty() ? "" : "; ") + s;
  return out;
}

// `file` empty: the simulated head. `need_configuration`: refuse a calibration without the
// cameras' configurations (the control law maps the screws through them, §4.1.2).
inline CalibrationChoice choose_calibration(const std::string& file, bool need_configuration) {
  CalibrationChoice out;
  const std::string name = file.empty() ? std::string(kSimulatedCalibrationSource) : "'" + file + "'";
  const auto read = file.empty()
                        ? vision::parse_stereo_calibration_xml(kSimulatedCalibrationXml, kSimulatedCalibrationSource)
                        : vision::read_stereo_calibration_xml(file);
  if (!read.ok()) {
    out.error = join_sentences(read.errors());  // "file:line: message"
    return out;
  }
  if (const auto problems = read.model->head.problems(); !problems.empty()) {
    out.error = name + ": unusable stereo head: " + join_sentences(problems);
    return out;
  }
  if (need_configuration && !read.model->has_configuration()) {
    out.error = name +
                " has no camera configuration (the <configuration> of each camera, ^cT_e, thesis §4.1.2), "
                "which the control law needs to move the end effector";
    return out;
  }
  out.calibration = *read.model;
  return out;
}

}  // namespace agarre::control
