# Integration tests: whole executables run as a user would run them.

# The demo exits non-zero when any catalogue problem ends with a status other than
# the expected one (converged, or infeasible for the infeasible problem).
add_test(NAME solver_demo_solves_every_test_problem COMMAND gpgstack-solver-demo)
add_test(NAME solver_demo_rejects_an_unknown_problem COMMAND gpgstack-solver-demo -p nope)
set_tests_properties(solver_demo_rejects_an_unknown_problem PROPERTIES
  PASS_REGULAR_EXPRESSION "error: unknown problem 'nope'; known problems: rosenbrock-2")
set_tests_properties(solver_demo_solves_every_test_problem solver_demo_rejects_an_unknown_problem
  PROPERTIES LABELS integration TIMEOUT 120)

# Bad input ends with a message naming what is wrong and exit code 2, never an abort
# (tests/cli/expect-error.sh checks the code and the message).
set(expect_error ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect-error.sh)
set(cli_data ${CMAKE_CURRENT_SOURCE_DIR}/cli/data)
add_test(NAME experiment_tool_names_a_misspelt_scenario_key
  COMMAND ${expect_error} 2 "misspelt-key.yaml:2: sampling_time: missing \\('sampling_tme'"
          $<TARGET_FILE:gpgstack-experiment> --scenario ${cli_data}/misspelt-key.yaml)
add_test(NAME experiment_tool_refuses_an_endless_scenario_file
  COMMAND ${expect_error} 2 "/dev/zero:0: \\(file\\): longer than the limit"
          $<TARGET_FILE:gpgstack-experiment> --scenario /dev/zero)
set(cli_tests experiment_tool_names_a_misspelt_scenario_key experiment_tool_refuses_an_endless_scenario_file)
if(GPGSTACK_BUILD_BENCHMARKS)
  add_test(NAME benchmark_with_an_unknown_flag_exits_cleanly
    COMMAND ${expect_error} 1 "unrecognized command-line flag"
            $<TARGET_FILE:solver_benchmark> --no-such-flag)
  list(APPEND cli_tests benchmark_with_an_unknown_flag_exits_cleanly)
endif()
if(GPGSTACK_WITH_DDS)
  add_test(NAME dds_echo_names_an_unknown_dds_config_key
    COMMAND ${GPGSTACK_NETNS_RUNNER} ${expect_error} 2
            "dds-unknown-key.yaml:3: dds.domian_id: unknown key \\(expected vendor, domain_id, name\\)"
            $<TARGET_FILE:gpgstack-dds-echo> --dds-config ${cli_data}/dds-unknown-key.yaml)
  list(APPEND cli_tests dds_echo_names_an_unknown_dds_config_key)
  # Service configs: file:line: key: reason, exit 2, before any DDS participant.
  add_test(NAME planner_names_an_unknown_config_key
    COMMAND ${expect_error} 2 "planner-bad-key.yaml:3: publish_margin: unknown key"
            $<TARGET_FILE:gpgstack-planner> --config ${cli_data}/planner-bad-key.yaml)
  add_test(NAME planner_refuses_an_out_of_range_deadline
    COMMAND ${expect_error} 2 "planner-bad-deadline.yaml:1: deadline_ms: 5 is out of range"
            $<TARGET_FILE:gpgstack-planner> --config ${cli_data}/planner-bad-deadline.yaml)
  add_test(NAME planner_names_the_autonomous_vehicles_for_a_wrong_one
    COMMAND ${GPGSTACK_NETNS_RUNNER} ${expect_error} 2 "vehicle 'yellow' is not an autonomous player.*'red' \\(0\\)"
            $<TARGET_FILE:gpgstack-planner> --config ${PROJECT_SOURCE_DIR}/config/services/planner.yaml --vehicle yellow)
  add_test(NAME perception_refuses_an_unknown_human_behaviour
    COMMAND ${expect_error} 2 "defines no human behaviour 'reckless'"
            $<TARGET_FILE:gpgstack-perception-replay> --config ${PROJECT_SOURCE_DIR}/config/services/perception_replay.yaml --human reckless)
  add_test(NAME latency_table_refuses_a_file_that_is_no_record
    COMMAND ${expect_error} 2 "telemetry.yaml: not a gpgstack record file"
            $<TARGET_FILE:gpgstack-latency-table> x=${PROJECT_SOURCE_DIR}/config/services/telemetry.yaml)
  add_test(NAME telemetry_refuses_a_bind_address_that_is_no_ipv4_address
    COMMAND ${expect_error} 2 "http_bind 'localhost' is not an IPv4 address"
            $<TARGET_FILE:gpgstack-telemetry> --http-bind localhost)
  add_test(NAME planner_refuses_an_out_of_range_deadline_option
    COMMAND ${expect_error} 2 "--deadline-ms 5: 5 is out of range \\[10, 10000\\]"
            $<TARGET_FILE:gpgstack-planner> --deadline-ms 5)
  add_test(NAME learner_refuses_a_boolean_option_that_is_not_true_or_false
    COMMAND ${expect_error} 2 "--sharing yes: expected true or false"
            $<TARGET_FILE:gpgstack-learner> --sharing yes)
  list(APPEND cli_tests latency_table_refuses_a_file_that_is_no_record
    telemetry_refuses_a_bind_address_that_is_no_ipv4_address
    planner_refuses_an_out_of_range_deadline_option
    learner_refuses_a_boolean_option_that_is_not_true_or_false)
  # Each service's config file, README table and --help agree with its
  # parameter declarations (config::ParameterTable), and the planner's counters
  # table with its counter declarations.
  add_test(NAME service_parameters_agree_with_their_declarations
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/config/parameters-agree.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(service_parameters_agree_with_their_declarations PROPERTIES
    LABELS integration TIMEOUT 60)
  list(APPEND cli_tests planner_names_an_unknown_config_key planner_refuses_an_out_of_range_deadline
    planner_names_the_autonomous_vehicles_for_a_wrong_one perception_refuses_an_unknown_human_behaviour)
endif()
set_tests_properties(${cli_tests} PROPERTIES LABELS integration TIMEOUT 60)

# DDS Security's development fleet PKI (deploy/make-fleet-pki.sh), checked with openssl.
add_test(NAME fleet_pki_script_makes_a_valid_fleet COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/security/fleet-pki-test.sh)
set_tests_properties(fleet_pki_script_makes_a_valid_fleet PROPERTIES LABELS security TIMEOUT 60)

# The dependency picture: every include runs to a lower layer (docs/architecture.md);
# the picture drawn has a box per folder and an arrow per include between folders.
add_test(NAME includes_run_down_the_layers
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check-layers.sh
          --svg ${CMAKE_CURRENT_BINARY_DIR}/dependencies.svg)
set_tests_properties(includes_run_down_the_layers PROPERTIES LABELS format TIMEOUT 60)

# Every C++ file is formatted by .clang-format (Debian's clang-format 14).
add_test(NAME sources_are_formatted COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format/check-format.sh)
set_tests_properties(sources_are_formatted PROPERTIES LABELS format TIMEOUT 120)

add_subdirectory(package)

# The private-namespace check of the runner and the launcher does not trust a
# variable (it makes its own namespace, with a veth pair in it).
add_test(NAME netns_variable_is_not_trusted
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns/variable-is-not-trusted.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(netns_variable_is_not_trusted PROPERTIES LABELS integration TIMEOUT 60
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The fuzz targets, run for a bounded time each in a clang tree of their own
# (tests/fuzz/CMakeLists.txt). A tree with GPGSTACK_BUILD_FUZZERS is that tree: it
# adds tests/fuzz for its targets instead (CMakeLists.txt at the top).
if(NOT GPGSTACK_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(GPGSTACK_WITH_DDS)
  add_subdirectory(multiprocess)
  add_subdirectory(security)
  add_subdirectory(soak)
  add_subdirectory(faults)
endif()
