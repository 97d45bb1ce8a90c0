// Paths of the build tree the benchmarks need. They are compiled into one file,
// bench_paths.cpp (library agarre_bench_support), so that no other benchmark source carries an
// absolute path in its compile definitions (cmake/AgarrePathDefinitions.cmake: such a source
// misses the compiler cache in every other clone of the repository).
#pragma once

#include <string>

namespace agarre::bench {

// Folder holding the in-tree plugin libraries of this build (AGARRE_BUILD_PLUGIN_DIR).
std::string plugin_dir();

}  // namespace agarre::bench
