# Multi-process tests: the services as separate processes, started by the launch
# script inside a private network namespace.
gpgstack_add_gtest(services_same_result_test LABEL multiprocess TIMEOUT 300 NETNS
  LIBS gpgstack_simulation gpgstack_records gpgstack_config gpgstack_scenario_test_support)
target_compile_definitions(services_same_result_test PRIVATE
  GPGSTACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GPGSTACK_BUILD_DIR="${PROJECT_BINARY_DIR}"
  GPGSTACK_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}")
# The programs it starts.
add_dependencies(services_same_result_test gpgstack-perception-replay gpgstack-planner
  gpgstack-learner gpgstack-telemetry gpgstack-run-table gpgstack-hostile-peer)

add_test(NAME services_deadline_fallback
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deadline-fallback.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/deadline-fallback)
set_tests_properties(services_deadline_fallback PROPERTIES LABELS multiprocess TIMEOUT 180)

add_test(NAME telemetry_prometheus
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/telemetry-prometheus.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/telemetry-prometheus)
set_tests_properties(telemetry_prometheus PROPERTIES LABELS "multiprocess;telemetry" TIMEOUT 120)

add_test(NAME services_planner_stopped
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/planner-stopped.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/planner-stopped)
set_tests_properties(services_planner_stopped PROPERTIES LABELS multiprocess TIMEOUT 120)

gpgstack_add_gtest(services_bad_input_test LABEL multiprocess TIMEOUT 120 NETNS
  LIBS gpgstack_planner_node gpgstack_perception_node gpgstack_learner_node gpgstack_records
       gpgstack_scenario_test_support
       GTest::gmock)

gpgstack_add_gtest(planner_allocation_test LABEL multiprocess TIMEOUT 120 NETNS
  LIBS gpgstack_planner_node gpgstack_malloc_counter gpgstack_scenario_test_support)

# Two autonomous cars: sharing makes both planners solve one game; a parameter
# change reaches the other planner within one cycle; without sharing they disagree.
add_test(NAME services_two_cars_sharing
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two-cars-sharing.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/two-cars-sharing)
set_tests_properties(services_two_cars_sharing PROPERTIES LABELS multiprocess TIMEOUT 300)
