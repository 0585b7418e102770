# gpgstack_simulation: the closed loop of a scenario and its metrics.
add_library(gpgstack_simulation
  src/closed_loop.cpp src/metrics.cpp src/online_belief_learner.cpp src/svg_figures.cpp
  src/traffic_simulation.cpp src/shadow_belief_learner.cpp src/sample_summary.cpp
  src/progress.cpp)
add_library(gpgstack::simulation ALIAS gpgstack_simulation)
gpgstack_install_library(gpgstack_simulation)
target_include_directories(gpgstack_simulation PUBLIC include)
target_link_libraries(gpgstack_simulation PUBLIC gpgstack_car gpgstack_planning gpgstack_learning gpgstack_scenario
  PRIVATE gpgstack_plots gpgstack_warnings)

add_executable(gpgstack-experiment apps/experiment_main.cpp apps/experiment/experiment.cpp
  apps/experiment/experiment_options.cpp apps/experiment/experiment_tables.cpp
  apps/experiment/paper_reference.cpp)
target_link_libraries(gpgstack-experiment
  PRIVATE gpgstack_simulation gpgstack_config CLI11::CLI11 gpgstack_warnings)

gpgstack_install_program(gpgstack-experiment)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()

add_executable(gpgstack-run-table apps/run_table.cpp apps/experiment/paper_reference.cpp)
target_link_libraries(gpgstack-run-table PRIVATE gpgstack_simulation gpgstack_config CLI11::CLI11 gpgstack_warnings)
gpgstack_install_program(gpgstack-run-table)

# The speed goals in one table (deploy/bench-speed.sh runs it in full).
add_executable(gpgstack-speed-bench bench/speed_bench.cpp)
target_link_libraries(gpgstack-speed-bench PRIVATE gpgstack_simulation CLI11::CLI11 gpgstack_warnings)
target_compile_definitions(gpgstack-speed-bench PRIVATE GPGSTACK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
