// Catch2's main for the tracking tests (no framework dependency).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
