#include "image_sequence.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace agarre::vision {
namespace {

namespace fs = std::filesystem;

bool is_image_file(const fs::path& p) {
  static constexpr std::array<std::string_view, 8> kExtensions = {".png", ".jpg", ".jpeg", ".bmp",
                                                                  ".tif", ".tiff", ".pgm", ".ppm"};
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end();
}

ImageSequenceRead failure(std::string error) { return {std::nullopt, std::move(error)}; }

ImageSequenceRead read_folder(const fs::path& folder) {
  ImageSequence seq{folder.string(), {}};
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file() && is_image_file(entry.path())) seq.frames.push_back({entry.path(), std::nullopt});
  if (ec) return failure("cannot list folder '" + folder.string() + "': " + ec.message());
  if (seq.frames.empty())
    return failure("folder '" + folder.string() + "' holds no image file (.png, .jpg, .jpeg, .bmp, .tif, .pgm, .ppm)");
  std::sort(seq.frames.begin(), seq.frames.end(),
            [](const SequenceFrame& a, const SequenceFrame& b) { return a.file.filename() < b.file.filename(); });
  return {std::move(seq), {}};
}

std::optional<double> parse_time(const std::string& text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

ImageSequenceRead read_list(const fs::path& list) {
  std::ifstream in(list);
  if (!in) return failure("cannot read list file '" + list.string() + "'");
  ImageSequence seq{list.string(), {}};
  const fs::path folder = list.parent_path();
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string where = "list file '" + list.string() + "' line " + std::to_string(number) + ": ";
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::string name, time_text, extra;
    if (!(fields >> name)) continue;  // blank or comment
    fields >> time_text;
    if (fields >> extra) return failure(where + "expected '<file name> [time_s]', got more fields ('" + extra + "')");
    SequenceFrame frame{folder / name, std::nullopt};
    if (!time_text.empty()) {
      frame.time_s = parse_time(time_text);
      if (!frame.time_s) return failure(where + "time '" + time_text + "' is not a number of seconds");
    }
    if (!seq.frames.empty() && seq.frames.front().time_s.has_value() != frame.time_s.has_value())
      return failure(where + "give a time on every line or on none");
    if (frame.time_s && !seq.frames.empty() && *frame.time_s <= *seq.frames.back().time_s)
      return failure(where + "time " + time_text + " s is not after the previous line's");
    std::error_code ec;
    if (!fs::is_regular_file(frame.file, ec))
      return failure(where + "names '" + name + "', but '" + frame.file.string() + "' does not exist");
    seq.frames.push_back(std::move(frame));
  }
  if (seq.frames.empty()) return failure("list file '" + list.string() + "' names no image");
  return {std::move(seq), {}};
}

}  // namespace

ImageSequenceRead read_image_sequence(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    const fs::path list = path / kSequenceListName;
    return fs::is_regular_file(list, ec) ? read_list(list) : read_folder(path);
  }
  if (fs::is_regular_file(path, ec)) return read_list(path);
  return failure("'" + path.string() + "' does not exist (expected a folder of images or a list file)");
}

}  // namespace agarre::vision
