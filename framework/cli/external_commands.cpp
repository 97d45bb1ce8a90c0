#include "external_commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "commands.hpp"

namespace agarre::cli {
namespace fs = std::filesystem;

std::vector<std::pair<std::string, fs::path>> external_commands(const fs::path& self_dir) {
  std::vector<std::pair<std::string, fs::path>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(self_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("agarre-", 0) != 0 || name.size() == 7) continue;
    if (!entry.is_regular_file(ec) || ::access(entry.path().c_str(), X_OK) != 0) continue;
    found.emplace_back(name.substr(7), entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

int run_external_command(const fs::path& self_dir, int argc, char** argv) {
  const std::string tool = std::string("agarre-") + argv[1];
  std::vector<char*> args{const_cast<char*>(tool.c_str())};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  const fs::path beside = self_dir / tool;
  if (::access(beside.c_str(), X_OK) == 0) {
    args[0] = const_cast<char*>(beside.c_str());
    ::execv(beside.c_str(), args.data());
    std::fprintf(stderr, "agarre %s: cannot run '%s': %s\n", argv[1], beside.c_str(), std::strerror(errno));
    return exit_usage;
  }
  ::execvp(tool.c_str(), args.data());
  std::fprintf(stderr,
               "agarre: '%s' is not a command, and no '%s' is beside agarre (%s) or on PATH (agarre --help lists the commands)\n",
               argv[1], tool.c_str(), self_dir.c_str());
  return exit_usage;
}

}  // namespace agarre::cli
