# Small text helpers the framework, the plugins and the tools share, so that each is written once:
# markup escaping, fixed-point numbers, and replacing a file whole. No dependency at all (not even
# on the framework), so that the framework-free algorithm libraries may link it too. Static and
# hidden (agarre_add_algorithm_library): every library that links it keeps its own copy and
# exports none of it.
agarre_add_algorithm_library(agarre_text ALIAS text
  SOURCES src/markup_escape.cpp src/fixed.cpp src/atomic_write.cpp)
