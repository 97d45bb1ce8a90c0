// Recordings (.agrec) written by the tests for core.replay to play: the simplest way to feed a
// sim component a constant vector or a scripted string from the in-tree plugins alone.
#pragma once

#include <string>
#include <vector>

namespace agarre::sim::test {

// One value per cycle (period 0.04 s); core.replay with pace="cycle" plays value k in cycle k.
void write_vector_recording(const std::string& path, const std::vector<std::vector<double>>& values);
void write_string_recording(const std::string& path, const std::vector<std::string>& values);

}  // namespace agarre::sim::test
