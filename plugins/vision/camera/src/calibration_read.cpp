#include "agarre/vision/calibration_read.hpp"

namespace agarre::vision {

std::string CalibrationDiagnostic::str() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line);
  out += severity == Severity::warning ? ": warning: " : ": ";
  out += message;
  return out;
}

std::vector<std::string> messages_of(const std::vector<CalibrationDiagnostic>& diagnostics, Severity severity) {
  std::vector<std::string> out;
  for (const auto& d : diagnostics)
    if (d.severity == severity) out.push_back(d.str());
  return out;
}

}  // namespace agarre::vision
