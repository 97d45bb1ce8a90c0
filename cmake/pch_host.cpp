// The one source of the targets agarre_pch and agarre_pch_tests
// (cmake/AgarrePrecompiledHeaders.cmake): the build needs their precompiled headers, which
// every other target reuses, not this object.
