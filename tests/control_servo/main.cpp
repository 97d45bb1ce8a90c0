// Catch2's main for the control-law tests (no framework dependency, unlike tests/support).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
