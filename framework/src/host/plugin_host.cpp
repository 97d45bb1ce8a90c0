#include "agarre/host/plugin_host.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>

#include <cxxabi.h>
#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <regex>

namespace agarre {
namespace fs = std::filesystem;

namespace {

std::string demangle(const std::string& symbol) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> out(abi::__cxa_demangle(symbol.c_str(), nullptr, nullptr, &status), std::free);
  return status == 0 && out ? std::string(out.get()) : symbol;
}

std::string describe_stamp_mismatch(const AbiStamp& s) {
  const AbiStamp host = current_abi_stamp(AGARRE_VERSION_STRING);
  const std::string built = std::string(" (built against agarre ") + (s.framework_version ? s.framework_version : "?") + ")";
  if (s.magic != host.magic) return "its 'agarre_plugin_abi' stamp is corrupt (bad magic number)";
  if (s.abi_version != host.abi_version)
    return "it was built for plugin ABI " + std::to_string(s.abi_version) + built + ", this host uses plugin ABI " +
           std::to_string(host.abi_version) + " (agarre " + AGARRE_VERSION_STRING + "); rebuild the plugin";
  if (s.cxx_abi != host.cxx_abi)
    return "it was built with _GLIBCXX_USE_CXX11_ABI=" + std::to_string(s.cxx_abi) + ", this host with " +
           std::to_string(host.cxx_abi) + "; rebuild the plugin";
  if (s.compiler_major != host.compiler_major)
    return "it was built with compiler id " + std::to_string(s.compiler_major) + ", this host with " +
           std::to_string(host.compiler_major) + "; rebuild the plugin with the same compiler";
  return {};
}

}  // namespace

std::string explain_load_failure(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return "file not found";
  if (!fs::is_regular_file(file, ec)) return "not a regular file";
  dlerror();
  void* h = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (h != nullptr) {
    ::dlclose(h);
    return "the dynamic loader refused it at first and accepted it on a second try";
  }
  const char* raw = dlerror();
  std::string text = raw ? raw : "unknown dynamic loader error";
  // dlerror() starts with the file's own path, which the caller's message names already.
  if (const std::string own = file.string() + ": "; text.rfind(own, 0) == 0) text.erase(0, own.size());
  std::smatch m;
  // glibc names the missing dependency first: "libx.so: cannot open shared object file: ...".
  static const std::regex missing_dep(R"(^(?:.*?: )?([^:]+): cannot open shared object file)");
  static const std::regex undefined(R"(undefined symbol: (\S+))");
  if (std::regex_search(text, m, missing_dep) && m[1] != file.string())
    return "missing dependency '" + m[1].str() +
           "': it is not on the library search path (install it, or fix RPATH / LD_LIBRARY_PATH)";
  if (std::regex_search(text, m, undefined))
    return "undefined symbol '" + demangle(m[1].str()) + "' (a dependency is missing or of another version)";
  if (text.find("invalid ELF header") != std::string::npos || text.find("file too short") != std::string::npos)
    return "not a shared library (" + text + ")";
  return text;
}

PluginHost::~PluginHost() {
  // Types hold library references; drop them before the records (instances keep their own).
  types_.clear();
}

void PluginHost::add_search_path(const fs::path& dir) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(dir, ec);
  if (ec) p = dir;
  if (std::find(search_paths_.begin(), search_paths_.end(), p) == search_paths_.end()) search_paths_.push_back(p);
}

void PluginHost::add_environment_paths() {
  const char* env = std::getenv("AGARRE_PLUGIN_PATH");
  if (env == nullptr) return;
  const std::string s = env;
  std::size_t start = 0;
  while (start <= s.size()) {
    const auto end = s.find(':', start);
    const auto item = s.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!item.empty()) add_search_path(item);
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

void PluginHost::add_program_paths(const fs::path& program_dir) {
  // The build tree's folder is lib/, an install prefix's the GNU library folder (lib/<triplet>
  // under /usr on Debian).
  bool found = false;
  for (const fs::path& beside : {program_dir / AGARRE_PLUGIN_DIR_FROM_BIN, program_dir / "../lib/agarre/plugins"}) {
    std::error_code ec;
    if (!fs::is_directory(beside, ec)) continue;
    add_search_path(beside);
    found = true;
  }
  if (found) return;
#ifdef AGARRE_INSTALL_PLUGIN_DIR_ABS
  add_search_path(AGARRE_INSTALL_PLUGIN_DIR_ABS);
#endif
}

bool PluginHost::on_search_path(const fs::path& file) const {
  // The folder the file is listed in, not where a symlink points: a link in a plugin folder to
  // something that is not a library must be told as such when it is loaded, not as "not on the
  // search path".
  std::error_code ec;
  const fs::path parent = fs::weakly_canonical(fs::absolute(file, ec).parent_path(), ec);
  return std::find(search_paths_.begin(), search_paths_.end(), parent) != search_paths_.end();
}

namespace {

// Why libraries in `dir` must not be loaded: a folder others may write into lets them replace a
// plugin that then runs inside the robot's process. Empty when it is safe, or when the user
// allows it for development (AGARRE_ALLOW_UNSAFE_PLUGIN_DIRS=1).
std::string unsafe_folder(const fs::path& dir) {
  if (const char* allow = std::getenv("AGARRE_ALLOW_UNSAFE_PLUGIN_DIRS"); allow && std::string(allow) == "1") return {};
  struct stat st{};
  if (::stat(dir.c_str(), &st) != 0) return {};
  char mode[8];
  std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
  if (st.st_mode & S_IWOTH)
    return "plugin folder '" + dir.string() + "' is writable by every user (mode " + mode +
           "): its libraries are not loaded, since anyone could replace one; run chmod o-w on it, or set "
           "AGARRE_ALLOW_UNSAFE_PLUGIN_DIRS=1 for development";
  if (st.st_uid != ::geteuid() && st.st_uid != 0)
    return "plugin folder '" + dir.string() + "' belongs to another user (uid " + std::to_string(st.st_uid) +
           "): its libraries are not loaded; use a folder of your own or root's, or set AGARRE_ALLOW_UNSAFE_PLUGIN_DIRS=1 for development";
  return {};
}

}  // namespace

void PluginHost::discover(Diagnostics& diags) {
  for (const auto& dir : search_paths_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      diags.warning({dir.string(), 0}, fs::exists(dir, ec) ? "the plugin search path names a file, not a folder"
                                                           : "the plugin folder does not exist");
      continue;
    }
    if (const std::string why = unsafe_folder(dir); !why.empty()) {
      diags.warning({dir.string(), 0}, why);
      continue;
    }
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".so" && e.is_regular_file(ec)) files.push_back(e.path());
    std::sort(files.begin(), files.end());  // deterministic load order
    for (const auto& f : files) {
      const bool known = std::any_of(libraries_.begin(), libraries_.end(), [&](const LibraryRecord& r) { return r.path == f; });
      if (known) continue;
      const auto earlier = std::find_if(libraries_.begin(), libraries_.end(), [&](const LibraryRecord& r) {
        return r.loaded && r.path.filename() == f.filename();
      });
      if (earlier != libraries_.end()) {
        LibraryRecord shadowed{f, false, {}, {}, {}, {}, earlier->path};
        libraries_.push_back(std::move(shadowed));
        continue;
      }
      // A partly loaded library is loaded: its good types are usable.
      if (auto why = load_library(f))
        diags.warning({f.string(), 0}, why->rfind("partly loaded: ", 0) == 0 ? "plugin library " + *why
                                                                              : "plugin library not loaded: " + *why);
    }
  }
}

std::string PluginHost::search_path_text() const {
  std::vector<std::string> v;
  for (const auto& p : search_paths_) v.push_back(p.string());
  return join(v);
}

std::optional<std::string> PluginHost::open_library(const fs::path& disk_file, const fs::path& file,
                                                    LibraryRecord& record, std::vector<ComponentType>& found) const {
  std::shared_ptr<boost::dll::shared_library> lib;
  try {
    lib = std::make_shared<boost::dll::shared_library>(
        disk_file.string(), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception&) {
    return "cannot load: " + explain_load_failure(disk_file);
  }
  if (!lib->has("agarre_plugin_abi"))
    return std::string("not an agarre plugin: it exports no 'agarre_plugin_abi' symbol (add AGARRE_PLUGIN(...) to one of its source files)");
  const auto& stamp = lib->get<const AbiStamp>("agarre_plugin_abi");
  if (auto why = describe_stamp_mismatch(stamp); !why.empty()) return "refused: " + why;
  if (!lib->has("agarre_plugin_entry")) return std::string("not an agarre plugin: it exports no 'agarre_plugin_entry' function");

  const PluginInfo* info = nullptr;
  try {
    info = lib->get<const PluginInfo*()>("agarre_plugin_entry")();
  } catch (const std::exception& e) {
    return std::string("its plugin entry threw: ") + e.what();
  }
  if (info == nullptr) return std::string("its plugin entry returned no plugin description");

  record = LibraryRecord{file, true, {}, info->package, info->library_version, {}, {}};
  std::vector<std::string> problems;
  for (const auto& f : info->components) {
    // A type of the library being reloaded is no conflict: the new build replaces it.
    if (auto it = types_.find(f.type_name); it != types_.end() && it->second.library != file) {
      problems.push_back("component type '" + f.type_name + "' is already provided by " + it->second.library.string());
      continue;
    }
    try {
      std::unique_ptr<Component> prototype = f.make();
      found.push_back(ComponentType{f.type_name, f.summary, prototype->interface_info(), info->package,
                                    info->library_version, file, f.make, lib});
    } catch (const std::exception& e) {
      problems.push_back("the constructor of '" + f.type_name + "' threw: " + e.what());
    } catch (...) {
      problems.push_back("the constructor of '" + f.type_name + "' threw a non-standard exception");
    }
  }
  if (found.empty() && !problems.empty()) return join(problems, "; ");
  // The good components of a partly broken library stay usable; the rest is reported.
  if (!problems.empty()) record.error = join(problems, "; ");
  for (const auto& t : found) record.types.push_back(t.type_name);
  return std::nullopt;
}

std::optional<std::string> PluginHost::load_library(const fs::path& file_in, bool anywhere) {
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(file_in, ec);
  const auto refuse = [&](std::string why) -> std::optional<std::string> {
    auto it = std::find_if(libraries_.begin(), libraries_.end(), [&](const LibraryRecord& r) { return r.path == file; });
    if (it == libraries_.end()) it = libraries_.insert(libraries_.end(), LibraryRecord{file, false, {}, {}, {}, {}, {}});
    it->loaded = false;
    it->error = why;
    return why;
  };
  if (!anywhere && !on_search_path(file_in))
    return refuse("it is not in a plugin search path directory (search path: " + search_path_text() + ")");

  LibraryRecord record;
  std::vector<ComponentType> found;
  if (auto why = open_library(file, file, record, found)) return refuse(*why);
  for (auto& t : found) types_.emplace(t.type_name, std::move(t));
  auto it = std::find_if(libraries_.begin(), libraries_.end(), [&](const LibraryRecord& r) { return r.path == file; });
  const std::string partial = record.error;
  if (it == libraries_.end()) libraries_.push_back(std::move(record));
  else *it = std::move(record);
  if (!partial.empty()) return "partly loaded: " + partial;
  return std::nullopt;
}

std::variant<StagedLibrary, std::string> PluginHost::stage_library(const fs::path& file_in) const {
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(file_in, ec);
  if (!on_search_path(file_in))
    return "'" + file.string() + "' is not in a plugin search path directory (search path: " + search_path_text() +
           "): only libraries on the search path are loaded";
  if (!fs::is_regular_file(file, ec)) return "'" + file.string() + "' does not exist or is not a file";
  // The loader identifies a library by its path: loading the rebuilt file under its own name
  // would return the old mapping while instances of the old code live. A copy with a unique
  // name beside it (same $ORIGIN for its run path) is loaded instead, then removed; the old
  // mapping goes once its last instance does.
  static std::atomic<unsigned> counter{0};
  const std::string unique = "." + file.filename().string() + ".reload-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter.fetch_add(1));
  fs::path staged = file.parent_path() / unique;
  fs::copy_file(file, staged, fs::copy_options::overwrite_existing, ec);
  if (ec) {  // a plugin folder we may not write: the temporary folder (absolute run paths only)
    staged = fs::temp_directory_path() / unique;
    ec.clear();
    fs::copy_file(file, staged, fs::copy_options::overwrite_existing, ec);
    if (ec) return "cannot stage a copy of '" + file.string() + "' for loading: " + ec.message();
  }
  StagedLibrary out;
  out.file = file;
  const auto why = open_library(staged, file, out.record, out.types);
  fs::remove(staged, ec);
  if (why) return "'" + file.string() + "' was not loaded: " + *why;
  // Components made from the old build must find their type in the new one.
  for (const auto& [name, t] : types_) {
    if (t.library != file) continue;
    if (!out.find(name))
      return "'" + file.string() + "' no longer provides component type '" + name + "'" +
             (out.record.error.empty() ? "" : " (" + out.record.error + ")");
  }
  return out;
}

void PluginHost::commit_library(StagedLibrary staged) {
  for (auto it = types_.begin(); it != types_.end();) it = it->second.library == staged.file ? types_.erase(it) : std::next(it);
  for (auto& t : staged.types) types_.insert_or_assign(t.type_name, std::move(t));
  auto it = std::find_if(libraries_.begin(), libraries_.end(), [&](const LibraryRecord& r) { return r.path == staged.file; });
  if (it == libraries_.end()) libraries_.push_back(std::move(staged.record));
  else *it = std::move(staged.record);
}

const ComponentType* StagedLibrary::find(std::string_view type_name) const {
  auto it = std::find_if(types.begin(), types.end(), [&](const ComponentType& t) { return t.type_name == type_name; });
  return it == types.end() ? nullptr : &*it;
}

ComponentHandle make_instance(const ComponentType& t, std::string& error) {
  try {
    return ComponentHandle(t.make().release(), ComponentDeleter{t.library_handle});
  } catch (const std::exception& e) {
    error = "the constructor of '" + t.type_name + "' threw: " + e.what();
  } catch (...) {
    error = "the constructor of '" + t.type_name + "' threw a non-standard exception";
  }
  return nullptr;
}

bool PluginHost::unload_library(const fs::path& file_in) {
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(file_in, ec);
  auto it = std::find_if(libraries_.begin(), libraries_.end(), [&](const LibraryRecord& r) { return r.path == file; });
  if (it == libraries_.end()) return false;
  for (const auto& t : it->types) types_.erase(t);
  libraries_.erase(it);
  return true;
}

const ComponentType* PluginHost::find(std::string_view type_name) const {
  auto it = types_.find(type_name);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> PluginHost::type_names() const {
  std::vector<std::string> out;
  for (const auto& [name, t] : types_) out.push_back(name);
  return out;
}

std::vector<const ComponentType*> PluginHost::types() const {
  std::vector<const ComponentType*> out;
  for (const auto& [name, t] : types_) out.push_back(&t);
  return out;
}

std::vector<std::string> PluginHost::failed_libraries() const {
  std::vector<std::string> out;
  for (const auto& r : libraries_)
    if (!r.error.empty()) out.push_back(r.path.filename().string());
  return out;
}

ComponentHandle PluginHost::create(std::string_view type_name, std::string& error) const {
  const ComponentType* t = find(type_name);
  if (!t) {
    error = "unknown component type '" + std::string(type_name) + "'";
    return nullptr;
  }
  return make_instance(*t, error);
}

}  // namespace agarre
