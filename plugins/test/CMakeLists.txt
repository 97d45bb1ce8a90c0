# The test package: fault injection by XML (issue 17, docs/reliability.md).
agarre_add_plugin(agarre_test SOURCES fault.cpp value_faults.cpp plugin.cpp LINK opencv_core)
