foreach(name alm_solver_test box_test gradient_check_test lbfgs_test panoc_solver_test
             penalty_rule_test)
  gpgstack_add_gtest(${name} LABEL solver LIBS gpgstack_solver_test_problems)
endforeach()

# Counts heap allocations by interposing malloc; linked only into the allocation
# tests, so the replacement affects no other test.
add_library(gpgstack_malloc_counter STATIC ../test_support/malloc_counter.cpp)
target_include_directories(gpgstack_malloc_counter PUBLIC ../test_support)
target_link_libraries(gpgstack_malloc_counter PRIVATE gpgstack_warnings)
gpgstack_add_gtest(solver_allocation_test LABEL solver
  LIBS gpgstack_solver_test_problems gpgstack_malloc_counter)
