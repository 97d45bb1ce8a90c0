// Writing a whole text file (scene, calibration and object files of a campaign).
#pragma once

#include <filesystem>
#include <string>

namespace agarre::campaign {

// Replaces `file` with `text`; false when it cannot be written.
bool write_text_file(const std::filesystem::path& file, const std::string& text);

}  // namespace agarre::campaign
