# gpgstack_scenario: scenario files (the game, initial states, behaviours, solver
# and learner options) read strictly through gpgstack_config.
add_library(gpgstack_scenario src/exact_variant.cpp src/scenario.cpp src/scenario_reader.cpp)
add_library(gpgstack::scenario ALIAS gpgstack_scenario)
gpgstack_install_library(gpgstack_scenario)
target_include_directories(gpgstack_scenario PUBLIC include)
target_link_libraries(gpgstack_scenario
  PUBLIC gpgstack_game gpgstack_learning
  PRIVATE gpgstack_config gpgstack_warnings)

# For the tests of this and other libraries: the repository's merging scenario.
add_library(gpgstack_scenario_test_support INTERFACE)
target_include_directories(gpgstack_scenario_test_support INTERFACE test_support/include)
target_link_libraries(gpgstack_scenario_test_support INTERFACE gpgstack_scenario)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
