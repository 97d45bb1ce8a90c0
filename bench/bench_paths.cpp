#include "bench_paths.hpp"

namespace agarre::bench {

std::string plugin_dir() { return AGARRE_BENCH_PLUGIN_DIR; }

}  // namespace agarre::bench
