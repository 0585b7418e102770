set(game_tests
  collision_test
  cost_terms_test
  dynamics_test
  gpg_problem_test
  scenario_test)
foreach(name IN LISTS game_tests)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE gpgstack_game GTest::gtest_main gpgstack_warnings)
  # Tests read the repository's scenario files.
  target_compile_definitions(${name} PRIVATE GPGSTACK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS game)
endforeach()
