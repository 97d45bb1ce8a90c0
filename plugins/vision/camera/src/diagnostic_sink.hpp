// Collects the diagnostics of one file for a reader.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "agarre/vision/calibration_read.hpp"

namespace agarre::vision {

class DiagnosticSink {
 public:
  DiagnosticSink(std::string file, std::vector<CalibrationDiagnostic>& out) : file_(std::move(file)), out_(out) {}

  void error(std::string message, int line = 0) {
    out_.push_back({Severity::error, file_, line, std::move(message)});
    ++errors_;
  }
  void warning(std::string message, int line = 0) {
    out_.push_back({Severity::warning, file_, line, std::move(message)});
  }
  bool has_errors() const { return errors_ > 0; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<CalibrationDiagnostic>& out_;
  int errors_ = 0;
};

// Reads a whole calibration file; reports a missing, unreadable, oversized or empty (blank) file.
std::optional<std::string> read_calibration_file(const std::filesystem::path& path, DiagnosticSink& sink);
// Reports an empty (blank) text; true when there is something to parse.
bool check_not_blank(const std::string& text, DiagnosticSink& sink);

// Calibration files are small; anything larger is not one.
inline constexpr std::uintmax_t kMaxCalibrationFileBytes = 16u << 20;

}  // namespace agarre::vision
