// The plugin contract test kit: registers, with Catch2, conformance test cases for every
// component type of one plugin library (load/unload, manifest, parameters, lifecycle,
// absent inputs, determinism, failure containment). `agarre-contract` is its runner; a
// plugin author's own Catch2 main may call register_contract_tests() as well.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "agarre/contract/harness.hpp"

namespace agarre::contract {

struct Options {
  std::string library;            // the plugin .so under test
  std::vector<Setting> settings;  // parameters some types need (a file name, ...)
  unsigned load_cycles = 20;      // load/unload repetitions
  unsigned step_cycles = 25;      // cycles per run in the step and determinism checks
};

// Registers the test cases. Returns why the options are unusable (a --set naming a type or
// parameter the library does not have); test cases for a library that does not load are
// still registered, and fail with the host's message.
std::optional<std::string> register_contract_tests(const Options& options);

}  // namespace agarre::contract
