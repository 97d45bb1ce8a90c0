// The frames of an image sequence on disk: a folder of image files played in name order, or a
// list file of "<file name> [time_s]" lines (the times.txt that vision.frame_writer writes).
// Framework-free; used by vision.stereo_sequence.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace agarre::vision {

struct SequenceFrame {
  std::filesystem::path file;
  std::optional<double> time_s;  // from the list file; none for folders and lists without times
};

struct ImageSequence {
  std::string source;  // the folder or list file it was read from, for messages
  std::vector<SequenceFrame> frames;
  bool has_times() const { return !frames.empty() && frames.front().time_s.has_value(); }
};

struct ImageSequenceRead {
  std::optional<ImageSequence> sequence;
  std::string error;  // a sentence naming the folder or the list file and line
};

// The list file's name inside a folder that has one.
inline constexpr const char* kSequenceListName = "times.txt";

// `path` is a folder (its times.txt if it has one, else its .png .jpg .jpeg .bmp .tif .tiff .pgm
// .ppm files sorted by name) or a list file. In a list file, '#' starts a comment, names are
// relative to the list file's folder, and times are given on every line or on none, increasing.
// An empty sequence is an error.
ImageSequenceRead read_image_sequence(const std::filesystem::path& path);

}  // namespace agarre::vision
