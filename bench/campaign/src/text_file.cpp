#include "agarre/campaign/text_file.hpp"

#include <fstream>

namespace agarre::campaign {

bool write_text_file(const std::filesystem::path& file, const std::string& text) {
  std::ofstream stream(file);
  stream << text;
  return static_cast<bool>(stream.flush());
}

}  // namespace agarre::campaign
