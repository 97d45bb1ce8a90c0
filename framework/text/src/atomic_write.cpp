#include "agarre/text/atomic_write.hpp"

#include <fstream>
#include <system_error>

namespace agarre::text {

std::filesystem::path partial_path(const std::filesystem::path& file) {
  std::filesystem::path partial = file;
  partial += ".partial";
  return partial;
}

FileWrite write_file_atomically(const std::filesystem::path& file, std::string_view content) {
  const std::filesystem::path partial = partial_path(file);
  std::error_code ec;
  {
    std::ofstream out(partial, std::ios::binary);
    if (!out || !out.write(content.data(), static_cast<std::streamsize>(content.size())) || !out.flush()) {
      out.close();
      std::filesystem::remove(partial, ec);
      return {false, "cannot write '" + file.string() + "' (through '" + partial.string() +
                         "': the disk is full, or the folder is not writable)"};
    }
  }
  std::filesystem::rename(partial, file, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    return {false, "cannot write '" + file.string() + "': " + ec.message()};
  }
  return {true, {}};
}

}  // namespace agarre::text
