// The landmark file: the landmark segment in both images (thesis §6.4.1), written by the
// off-line procedure (algorithm 6.1) and read by a task's target generator.
//
//   <?xml version="1.0"?>
//   <landmark version="1" finger_border="bottom">
//     <camera name="left"  p1_u_px="380.2" p1_v_px="440.1" p2_u_px="520.7" p2_v_px="441.0"/>
//     <camera name="right" p1_u_px="180.4" p1_v_px="440.1" p2_u_px="320.9" p2_v_px="441.0"/>
//   </landmark>
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "agarre/control/landmark_segment.hpp"

namespace agarre::control {

struct LandmarkRead {
  std::optional<LandmarkImage> landmark;  // set if and only if errors is empty
  std::vector<std::string> errors;        // "file:line: message"
  bool ok() const { return landmark.has_value(); }
};

LandmarkRead read_landmark_file(const std::filesystem::path& file);
// The same from text; `source_name` stands for the file in messages.
LandmarkRead parse_landmark(const std::string& text, const std::string& source_name);

// The document; numbers in the shortest form that reads back exactly.
std::string format_landmark(const LandmarkImage& landmark);
// false, with `error` set, when the file cannot be written.
bool write_landmark_file(const LandmarkImage& landmark, const std::filesystem::path& file, std::string* error = nullptr);

}  // namespace agarre::control
