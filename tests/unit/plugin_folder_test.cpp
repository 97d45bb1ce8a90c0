// Plugins are loaded only from folders no other user may write into (issue 17): a world-writable
// folder, or one of another user, is skipped with a warning saying why and how to override it;
// a folder that does not exist is reported, not silently ignored.
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "agarre/host/plugin_host.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace agarre;

namespace {
// A folder holding a copy of the demo plugin, with `mode`.
std::string plugin_folder(const std::string& name, fs::perms mode) {
  const fs::path dir = test::scratch_dir(name);
  fs::copy_file(fs::path(test::plugin_dir()) / "agarre_demo.so", dir / "agarre_demo.so");
  fs::permissions(dir, mode);
  return dir.string();
}
bool loaded_from(const PluginHost& host, const std::string& dir) {
  for (const auto& r : host.libraries())
    if (r.loaded && r.path.parent_path() == fs::path(dir)) return true;
  return false;
}
}  // namespace

TEST_CASE("a plugin folder every user may write into is not loaded, with the reason and the override", "[plugins][safety]") {
  const std::string dir = plugin_folder("plugins_world_writable", fs::perms::all);
  {
    PluginHost host;
    host.add_search_path(dir);
    Diagnostics diags;
    host.discover(diags);
    CHECK_FALSE(loaded_from(host, dir));
    CHECK_THAT(diags.str(), Catch::Contains("plugin folder '" + dir + "' is writable by every user (mode 0777): its libraries are not loaded"));
    CHECK_THAT(diags.str(), Catch::Contains("AGARRE_ALLOW_UNSAFE_PLUGIN_DIRS=1"));
  }
  ::setenv("AGARRE_ALLOW_UNSAFE_PLUGIN_DIRS", "1", 1);
  {
    PluginHost host;
    host.add_search_path(dir);
    Diagnostics diags;
    host.discover(diags);
    CHECK(loaded_from(host, dir));
  }
  ::unsetenv("AGARRE_ALLOW_UNSAFE_PLUGIN_DIRS");
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  PluginHost host;
  host.add_search_path(dir);
  Diagnostics diags;
  host.discover(diags);
  CHECK(loaded_from(host, dir));  // 0755: fine
}

TEST_CASE("a plugin folder that does not exist is reported", "[plugins]") {
  PluginHost host;
  host.add_search_path("/no/such/plugin/folder");
  Diagnostics diags;
  host.discover(diags);
  CHECK(diags.str() == "/no/such/plugin/folder: warning: the plugin folder does not exist\n");
}

TEST_CASE("a symlink in a plugin folder to a file that is no library is told as such", "[plugins]") {
  const fs::path dir = test::scratch_dir("plugins_symlink");
  const std::string text = test::write_file(dir.string() + "/notes.txt", "not a library\n");
  fs::create_directories(dir / "plugins");
  fs::create_symlink(text, dir / "plugins" / "fake.so");
  PluginHost host;
  host.add_search_path(dir / "plugins");
  Diagnostics diags;
  host.discover(diags);
  CHECK_THAT(diags.str(), Catch::Contains("fake.so: warning: plugin library not loaded: cannot load"));
  CHECK_THAT(diags.str(), !Catch::Contains("not in a plugin search path"));
}
