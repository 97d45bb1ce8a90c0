// Catch2's main for the target-generator tests (no framework dependency, unlike tests/support).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
