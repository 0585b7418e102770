# Integration tests: whole executables run as a user would run them.

# The demo exits non-zero when any catalogue problem ends with a status other than
# the expected one (converged, or infeasible for the infeasible problem).
add_test(NAME solver_demo_solves_every_test_problem COMMAND gpgstack-solver-demo)
add_test(NAME solver_demo_rejects_an_unknown_problem COMMAND gpgstack-solver-demo -p nope)
set_tests_properties(solver_demo_rejects_an_unknown_problem PROPERTIES
  PASS_REGULAR_EXPRESSION "error: unknown problem 'nope'; known problems: rosenbrock-2")
set_tests_properties(solver_demo_solves_every_test_problem solver_demo_rejects_an_unknown_problem
  PROPERTIES LABELS integration TIMEOUT 120)

add_subdirectory(package)
