foreach(name closed_loop_test exact_collision_test progress_test svg_figures_test traffic_simulation_test)
  gpgstack_add_gtest(${name} LABEL simulation LIBS gpgstack_simulation gpgstack_scenario_test_support TIMEOUT 300)
endforeach()

# The merging tool checks its options before the first run: each of these exits at
# once with code 2 and the message (tests/cli/expect-error.sh checks both).
set(_expect_error ${PROJECT_SOURCE_DIR}/tests/cli/expect-error.sh)
set(_merging $<TARGET_FILE:gpgstack-experiment> --scenario ${PROJECT_SOURCE_DIR}/config/scenarios/merging.yaml)
add_test(NAME experiment_tool_refuses_unknown_behaviour
  COMMAND ${_expect_error} 2 "--human reckless: scenario 'merging' has no human behaviour"
          ${_merging} --human reckless)
add_test(NAME experiment_tool_refuses_an_unwritable_figures_folder
  COMMAND ${_expect_error} 2 "--figures /proc/gpgstack-figures: cannot create the directory"
          ${_merging} --figures /proc/gpgstack-figures)
add_test(NAME experiment_tool_refuses_learning_runs_without_a_learning_section
  COMMAND ${_expect_error} 2 "--runs learning: scenario 'lone-car' has no learning section"
          $<TARGET_FILE:gpgstack-experiment> --scenario ${CMAKE_CURRENT_SOURCE_DIR}/data/lone-car.yaml
          --runs learning)
add_test(NAME experiment_tool_refuses_a_paper_file_that_is_not_one
  COMMAND ${_expect_error} 2 "merging.yaml:5: source: missing"
          ${_merging} --paper ${PROJECT_SOURCE_DIR}/config/scenarios/merging.yaml)
set_tests_properties(experiment_tool_refuses_unknown_behaviour
  experiment_tool_refuses_an_unwritable_figures_folder
  experiment_tool_refuses_learning_runs_without_a_learning_section
  experiment_tool_refuses_a_paper_file_that_is_not_one PROPERTIES LABELS simulation TIMEOUT 60)

# The tool on a scene of three humans and two autonomous cars whose behaviours are
# named relaxed and pushy: both cars plan and learn, every player is timed, and
# the trajectory file has a row per vehicle per step (2 runs × 30 steps × 5).
add_test(NAME experiment_tool_runs_two_cars_among_three_humans
  COMMAND bash -c "\"$0\" -q --scenario \"$1\" --human pushy --belief relaxed --trajectory-csv \"$2\" && test $(wc -l < \"$2\") -eq 301 && grep -c ',green,autonomous,' \"$2\""
          $<TARGET_FILE:gpgstack-experiment> ${PROJECT_SOURCE_DIR}/config/scenarios/two-cars.yaml
          ${CMAKE_CURRENT_BINARY_DIR}/two-cars-trajectory.csv)
set_tests_properties(experiment_tool_runs_two_cars_among_three_humans PROPERTIES LABELS simulation
  TIMEOUT 300 PASS_REGULAR_EXPRESSION "pushy +relaxed +learning +\\| green +autonomous learning .*\n60\n")

# The speed benchmark measures nothing here: two steps of every run, the queue
# scenes up to 4 players (the exact model's 8-player queue alone takes a minute) and
# one horizon, so that its sections keep running (a row per run and
# solver, and the learner's rows in the learning runs).
add_test(NAME speed_bench_smoke
  COMMAND $<TARGET_FILE:gpgstack-speed-bench> --steps 2 --horizons 10 --scale-acceptance checked
          --max-players 4)
set_tests_properties(speed_bench_smoke PROPERTIES LABELS simulation TIMEOUT 300
  PASS_REGULAR_EXPRESSION "merging +merging +s/c learning +learn +15  2 \\|.*exact +merg.exact +s/c learning +learn +15  2 \\|.*scale +queue-4 +s/c fixed +gpg +15  4 \\|.*sc-exact +queue-4 +s/c fixed +gpg +15  4 \\|.*horizon +merging +c/s learning +learn +10  2 \\|")
add_test(NAME speed_bench_refuses_an_unknown_section
  COMMAND ${_expect_error} 2 "--sections: speed not in {merging,exact,scale,scale-exact,horizon}"
          $<TARGET_FILE:gpgstack-speed-bench> --sections speed)
set_tests_properties(speed_bench_refuses_an_unknown_section PROPERTIES LABELS simulation TIMEOUT 60)
