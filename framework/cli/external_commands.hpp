// `agarre NAME ...` for a NAME agarre does not know runs `agarre-NAME ...` (as git does): from
// beside this executable first, then from PATH. Packages add commands this way (the control
// package's agarre-landmark, the mission package's agarre-report) without the framework
// knowing their names.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace agarre::cli {

// The agarre-* executables beside `self_dir`, as (name without the prefix, path), sorted.
std::vector<std::pair<std::string, std::filesystem::path>> external_commands(const std::filesystem::path& self_dir);

// Replaces this process with agarre-NAME and the arguments after NAME; returns only when no such
// command runs, with exit_usage after a message naming where it looked.
int run_external_command(const std::filesystem::path& self_dir, int argc, char** argv);

}  // namespace agarre::cli
