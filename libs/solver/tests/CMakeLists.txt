set(solver_tests
  alm_solver_test
  box_test
  gradient_check_test
  lbfgs_test
  panoc_solver_test
  penalty_rule_test)
foreach(name IN LISTS solver_tests)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name}
    PRIVATE gpgstack_solver_test_problems GTest::gtest_main gpgstack_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS solver)
endforeach()

# Counts heap allocations through a replaced global operator new: its own binary,
# so the replacement affects no other test.
add_executable(solver_allocation_test solver_allocation_test.cpp)
target_link_libraries(solver_allocation_test
  PRIVATE gpgstack_solver_test_problems GTest::gtest_main gpgstack_warnings)
gtest_discover_tests(solver_allocation_test DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120 LABELS solver)
