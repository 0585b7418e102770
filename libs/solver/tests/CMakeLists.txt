foreach(name alm_solver_test box_test gradient_check_test lbfgs_test panoc_solver_test
             penalty_rule_test)
  gpgstack_add_gtest(${name} LABEL solver LIBS gpgstack_solver_test_problems)
endforeach()

# Counts heap allocations by interposing malloc: its own binary, so the
# replacement affects no other test.
gpgstack_add_gtest(solver_allocation_test LABEL solver LIBS gpgstack_solver_test_problems)
