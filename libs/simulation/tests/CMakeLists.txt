foreach(name closed_loop_test exact_collision_test svg_figures_test traffic_simulation_test)
  gpgstack_add_gtest(${name} LABEL simulation LIBS gpgstack_simulation gpgstack_scenario_test_support TIMEOUT 300)
endforeach()

# The merging tool checks its options before the first run: each of these exits at
# once with code 2 and the message (tests/cli/expect-error.sh checks both).
set(_expect_error ${PROJECT_SOURCE_DIR}/tests/cli/expect-error.sh)
set(_merging $<TARGET_FILE:gpgstack-merging> --scenario ${PROJECT_SOURCE_DIR}/config/scenarios/merging.yaml)
add_test(NAME merging_tool_refuses_unknown_behaviour
  COMMAND ${_expect_error} 2 "--human reckless: scenario 'merging' has no human behaviour"
          ${_merging} --human reckless)
add_test(NAME merging_tool_figures_need_all_runs
  COMMAND ${_expect_error} 2 "--figures needs all eight runs"
          ${_merging} --human stubborn --figures ${CMAKE_CURRENT_BINARY_DIR}/figures-unused)
add_test(NAME merging_tool_refuses_a_paper_file_that_is_not_one
  COMMAND ${_expect_error} 2 "merging.yaml:5: source: missing"
          ${_merging} --paper ${PROJECT_SOURCE_DIR}/config/scenarios/merging.yaml)
set_tests_properties(merging_tool_refuses_unknown_behaviour merging_tool_figures_need_all_runs
  merging_tool_refuses_a_paper_file_that_is_not_one PROPERTIES LABELS simulation TIMEOUT 60)
