// The contract checks, one function per test case. Each loads the library into a plugin
// host of its own, so that test cases are independent and the library is unmapped between
// them; failures are reported with Catch2 assertions in words a plugin author can act on.
#pragma once

#include <string>

#include "agarre/contract/kit.hpp"

namespace agarre::contract {

// Library-level checks.
void check_library_loads(const Options& o);
void check_load_unload_loop(const Options& o);

// Per component type.
void check_manifest(const Options& o, const std::string& type);
void check_defaults(const Options& o, const std::string& type);
void check_bad_values_refused(const Options& o, const std::string& type);
void check_configure(const Options& o, const std::string& type);
void check_absent_inputs(const Options& o, const std::string& type);
void check_determinism(const Options& o, const std::string& type);
void check_throwing_neighbour(const Options& o, const std::string& type);

// How many out-of-range or wrong-typed values the parameter check tries for this manifest
// (the check is registered only when there is at least one).
std::size_t count_bad_values(const InterfaceInfo& manifest);

}  // namespace agarre::contract
