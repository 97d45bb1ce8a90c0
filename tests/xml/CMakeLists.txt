# The malformed-XML corpus (cases/, format in README.md) and loader entry errors.
add_executable(agarre_xml_tests
  case_file.cpp
  malformed_corpus_test.cpp
  loader_entry_test.cpp
)
target_link_libraries(agarre_xml_tests PRIVATE agarre_test_support)
# The corpus folder (an absolute path): only on the file that reads it
# (cmake/AgarrePathDefinitions.cmake).
agarre_path_definitions(agarre_xml_tests SOURCES malformed_corpus_test.cpp
  DEFINITIONS AGARRE_XML_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cases")
agarre_set_warnings(agarre_xml_tests)
add_dependencies(agarre_xml_tests agarre_demo agarre_core)

# Tests are registered per case file at start-up and discovered after linking: a new or
# renamed case re-runs the glob, rebuilds the corpus test and so re-runs the discovery.
file(GLOB agarre_xml_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.xml)
set_source_files_properties(malformed_corpus_test.cpp PROPERTIES OBJECT_DEPENDS "${agarre_xml_cases}")
catch_discover_tests(agarre_xml_tests TEST_PREFIX "xml: ")
