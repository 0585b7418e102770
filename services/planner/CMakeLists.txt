# gpgstack-planner: the GPG planner service of one autonomous car.
add_library(gpgstack_planner_node planner_config.cpp planner_core.cpp solve_worker.cpp
  estimate_inbox.cpp shared_beliefs.cpp world_state_intake.cpp planner_node.cpp)
target_include_directories(gpgstack_planner_node PUBLIC .)
target_link_libraries(gpgstack_planner_node
  PUBLIC gpgstack_service gpgstack_car gpgstack_conversions gpgstack_scenario gpgstack_config
    gpgstack_sharing
  PRIVATE gpgstack_warnings)

add_executable(gpgstack-planner main.cpp)
target_link_libraries(gpgstack-planner PRIVATE gpgstack_planner_node gpgstack_warnings)
gpgstack_install_program(gpgstack-planner)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
