#include "diagnostic_sink.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <system_error>

namespace agarre::vision {

bool check_not_blank(const std::string& text, DiagnosticSink& sink) {
  const bool blank = std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c) != 0; });
  if (blank) sink.error("file is empty");
  return !blank;
}

std::optional<std::string> read_calibration_file(const std::filesystem::path& path, DiagnosticSink& sink) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    sink.error("cannot open file: it does not exist");
    return std::nullopt;
  }
  if (!std::filesystem::is_regular_file(status)) {
    sink.error("cannot read file: not a regular file");
    return std::nullopt;
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxCalibrationFileBytes) {
    sink.error("file is " + std::to_string(size) + " bytes, too large for a calibration file");
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    sink.error("cannot open file: permission denied or unreadable");
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  if (!check_not_blank(s, sink)) return std::nullopt;
  return s;
}

}  // namespace agarre::vision
