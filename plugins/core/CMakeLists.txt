# Framework-level components: recording and replay of connections.
agarre_add_plugin(agarre_core SOURCES recorder.cpp replay.cpp plugin.cpp)
