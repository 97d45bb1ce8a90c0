# The sequencing package (thesis §7.3, issue 8): the grasp-mission state machine (mission/,
# Boost.MSM), the arbitration of concurrent behaviors' commands (arbitration/), and the thin
# components that expose them (plugin agarre_sequencing: sequencing.grasp_mission, a sequencer,
# and sequencing.arbiter).
add_subdirectory(mission)
add_subdirectory(arbitration)

agarre_add_plugin(agarre_sequencing SOURCES
  components/grasp_mission.cpp
  components/arbiter.cpp
  components/plugin.cpp
  LINK agarre::sequencing_mission agarre::sequencing_arbitration)
