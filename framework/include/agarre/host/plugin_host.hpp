// Finds, loads and unloads plugin libraries (Boost.DLL) from the search path only, reads
// their manifests and creates component instances that keep their library mapped.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "agarre/host/diagnostics.hpp"
#include "agarre/plugin.hpp"

namespace agarre {

// Deletes a plugin-made component, then drops its reference to the library, so a library
// is never unmapped while an object it made is alive.
struct ComponentDeleter {
  std::shared_ptr<void> library;
  void operator()(Component* c) const { delete c; }
};
using ComponentHandle = std::unique_ptr<Component, ComponentDeleter>;

// A component that is not from a plugin (tests, built-ins).
template <class C, class... Args>
ComponentHandle make_local_component(Args&&... args) {
  return ComponentHandle(new C(std::forward<Args>(args)...), ComponentDeleter{});
}

struct ComponentType {
  std::string type_name;
  std::string summary;
  InterfaceInfo manifest;  // as declared by a default-constructed prototype
  std::string package;
  std::string library_version;
  std::filesystem::path library;
  ComponentMaker make = nullptr;
  std::shared_ptr<void> library_handle;
};

struct LibraryRecord {
  std::filesystem::path path;
  bool loaded = false;
  std::string error;  // why it was refused, when !loaded
  std::string package;
  std::string library_version;
  std::vector<std::string> types;
  // A library of the same file name earlier on the search path is used instead (an overlay
  // folder in AGARRE_PLUGIN_PATH over the built-in plugins): not loaded, and not a failure.
  std::filesystem::path shadowed_by;
};

// A rebuilt library loaded beside the one in use, not registered yet (PluginHost::stage_library).
struct StagedLibrary {
  std::filesystem::path file;  // the library's path on the search path
  LibraryRecord record;
  std::vector<ComponentType> types;
  const ComponentType* find(std::string_view type_name) const;
};

// An instance of a type (from the host or a staged library); null with `error` on failure.
ComponentHandle make_instance(const ComponentType& type, std::string& error);

class PluginHost {
 public:
  PluginHost() = default;
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;
  ~PluginHost();

  // Directories searched for plugin libraries (*.so), in the order added. Like PATH, the first
  // library of a file name wins: the same name in a later folder is shadowed, quietly.
  void add_search_path(const std::filesystem::path& dir);
  // AGARRE_PLUGIN_PATH (colon-separated).
  void add_environment_paths();
  // The plugin folder of the program in `program_dir` (its ../lib/agarre/plugins, which is
  // there in a build tree and in an install prefix alike); the install prefix's plugin folder
  // only when the program has none, so a build tree never loads another build's installed
  // plugins (a sanitizer build beside an installed release build, say).
  void add_program_paths(const std::filesystem::path& program_dir);
  const std::vector<std::filesystem::path>& search_paths() const { return search_paths_; }
  bool on_search_path(const std::filesystem::path& file) const;

  // Loads every library on the search path not loaded yet. A library that cannot be
  // loaded becomes a warning (and is remembered for hints); it never stops the others.
  void discover(Diagnostics& diags);
  // Loads one library; returns why it was refused. Only files on the search path are
  // accepted unless `anywhere` is set (tests of broken fixtures).
  std::optional<std::string> load_library(const std::filesystem::path& file, bool anywhere = false);
  // Loads the file's current contents (a rebuilt plugin) beside the build in use, without
  // registering it; an error names the file and why (not on the search path, not loadable,
  // a type of the old build missing). Instances of the old build stay valid.
  std::variant<StagedLibrary, std::string> stage_library(const std::filesystem::path& file) const;
  // Registers a staged library in place of the file's old build; the old build is unmapped
  // once its last instance is destroyed.
  void commit_library(StagedLibrary staged);
  // Forgets a library's types; it is unmapped once the last instance it made is gone.
  bool unload_library(const std::filesystem::path& file);

  const ComponentType* find(std::string_view type_name) const;
  std::vector<std::string> type_names() const;
  std::vector<const ComponentType*> types() const;
  const std::vector<LibraryRecord>& libraries() const { return libraries_; }
  // File names of libraries that failed to load or loaded partly (hints for unknown types).
  std::vector<std::string> failed_libraries() const;

  // Creates an instance of `type_name`; on failure returns null and sets `error`.
  ComponentHandle create(std::string_view type_name, std::string& error) const;

 private:
  std::string search_path_text() const;
  // dlopen `disk_file`, check and read its manifest, recorded under the name `file`.
  std::optional<std::string> open_library(const std::filesystem::path& disk_file, const std::filesystem::path& file,
                                          LibraryRecord& record, std::vector<ComponentType>& types) const;
  std::vector<std::filesystem::path> search_paths_;
  std::vector<LibraryRecord> libraries_;
  std::map<std::string, ComponentType, std::less<>> types_;
};

// Explains a dlopen failure of `file` in words: missing dependency, undefined symbol,
// not a shared library (Boost.DLL discards dlerror(), so this re-probes).
std::string explain_load_failure(const std::filesystem::path& file);

}  // namespace agarre
