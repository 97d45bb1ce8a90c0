// A YAML document's syntax checked by libyaml, a parser fuzzed for years, before OpenCV 4.6's
// FileStorage parses it: OpenCV's YAML parser never returns on some malformed documents (found
// by tests/fuzz/calibration_fuzz.cpp), and a reader must not hang on a corrupt file.
#pragma once

#include <optional>
#include <string>

namespace agarre::vision {

struct YamlProblem {
  int line = 0;  // 1-based
  std::string what;
};

// The first syntax error of `text` (OpenCV's "%YAML:1.0" first line left out), or a line of
// three dashes and more (which libyaml accepts and OpenCV loops on), or nothing. Linear in the
// text's size.
std::optional<YamlProblem> yaml_syntax_problem(const std::string& text);

}  // namespace agarre::vision
