#include <algorithm>
#include <map>
#include <system_error>

#include "agarre/sim/object_file.hpp"

namespace agarre::sim {

std::vector<std::filesystem::path> list_object_library(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_regular_file(ec) && entry.path().extension() == ".xml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

ObjectLibrary load_object_library(const std::filesystem::path& dir) {
  ObjectLibrary library;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    library.errors.push_back(dir.string() + ": not a folder of object files");
    return library;
  }
  std::map<std::string, std::filesystem::path> names;
  for (const std::filesystem::path& file : list_object_library(dir)) {
    ObjectLoad load = load_object_file(file);
    library.errors.insert(library.errors.end(), load.errors.begin(), load.errors.end());
    if (!load.model) continue;
    const auto [it, fresh] = names.emplace(load.model->name, file);
    if (!fresh) {
      library.errors.push_back(file.string() + ": the name \"" + load.model->name + "\" is already used by " + it->second.string());
      continue;
    }
    library.objects.push_back(std::move(*load.model));
  }
  return library;
}

}  // namespace agarre::sim
