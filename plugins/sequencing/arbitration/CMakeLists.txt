# Combining concurrent behaviors' commands: priority, inhibition, weighted sum. No framework
# dependency.
agarre_add_algorithm_library(agarre_sequencing_arbitration ALIAS sequencing_arbitration
  SOURCES src/arbitration.cpp)
