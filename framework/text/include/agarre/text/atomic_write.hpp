// Replacing a file whole: readers (and a process killed mid-write) see the old file or the new
// one, never a part.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace agarre::text {

struct FileWrite {
  bool ok = false;
  std::string error;  // why not, when !ok: a sentence naming the file
};

// Writes `content` to `<file>.partial` in the same folder, then renames it to `file` (a rename
// within one file system replaces the target in one step). On failure the partial file is
// removed and `file` is left as it was.
[[nodiscard]] FileWrite write_file_atomically(const std::filesystem::path& file, std::string_view content);

// The temporary name write_file_atomically writes first.
std::filesystem::path partial_path(const std::filesystem::path& file);

}  // namespace agarre::text
