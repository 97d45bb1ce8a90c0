// The one source of the host targets agarre_pch_{pic,pie} and agarre_pch_tests_{pic,pie}
// (cmake/AgarrePrecompiledHeaders.cmake): the build needs their precompiled headers, which
// every other target reuses, not this object.
