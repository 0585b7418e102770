foreach(name closed_loop_test svg_figures_test)
  gpgstack_add_gtest(${name} LABEL simulation LIBS gpgstack_simulation TIMEOUT 300)
endforeach()

# The merging tool checks its options before the first run (each exits at once).
set(_merging $<TARGET_FILE:gpgstack-merging> --scenario ${PROJECT_SOURCE_DIR}/config/scenarios/merging.yaml)
add_test(NAME merging_tool_refuses_unknown_behaviour COMMAND ${_merging} --human reckless)
set_tests_properties(merging_tool_refuses_unknown_behaviour PROPERTIES LABELS simulation
  PASS_REGULAR_EXPRESSION "--human reckless: scenario 'merging' has no human behaviour")
add_test(NAME merging_tool_figures_need_all_runs
  COMMAND ${_merging} --human stubborn --figures ${CMAKE_CURRENT_BINARY_DIR}/figures-unused)
set_tests_properties(merging_tool_figures_need_all_runs PROPERTIES LABELS simulation
  PASS_REGULAR_EXPRESSION "--figures needs all eight runs")
add_test(NAME merging_tool_refuses_unknown_paper_keys
  COMMAND ${_merging} --paper ${PROJECT_SOURCE_DIR}/config/scenarios/merging.yaml)
set_tests_properties(merging_tool_refuses_unknown_paper_keys PROPERTIES LABELS simulation
  PASS_REGULAR_EXPRESSION "merging.yaml:5: scenario: unknown key")
