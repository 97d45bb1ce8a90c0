# The fault campaign (issue 17): the default mission with a test.fault spliced into each
# connection that matters, judged from what each run left. The plan and the judging are a
# library tested in tests/faults.
agarre_add_algorithm_library(agarre_fault_campaign_core ALIAS fault_campaign_core
  SOURCES src/fault_plan.cpp src/fault_verdict.cpp
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE agarre::mission_report tinyxml2::tinyxml2)

add_executable(agarre-fault-campaign main.cpp)
target_link_libraries(agarre-fault-campaign PRIVATE agarre::fault_campaign_core agarre::campaign_core agarre::text CLI11::CLI11)
add_dependencies(agarre-fault-campaign agarre agarre_test)
agarre_set_warnings(agarre-fault-campaign)
