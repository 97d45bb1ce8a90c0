// Paths of the sample calibration files and a scratch folder for files the tests write. The
// paths are compiled into test_files.cpp alone (tests/vision_camera/CMakeLists.txt,
// cmake/AgarrePathDefinitions.cmake).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace agarre::vision::test {

// The sample file `name` of tests/vision_camera/data.
std::string data_file(const std::string& name);

// The simulated stereo head's calibration (plugins/vision/camera/data/sim_stereo_head.xml).
std::string sim_calibration_file();

// Writes `text` to a file of that name in the scratch folder; returns its path.
std::string scratch_file(const std::string& name, const std::string& text);

}  // namespace agarre::vision::test
