add_executable(solver_benchmark solver_benchmark.cpp)
target_link_libraries(solver_benchmark
  PRIVATE gpgstack_solver_test_problems benchmark::benchmark gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  # Keeps the benchmark from rotting: a short run that fails if any solve ends with
  # an unexpected status. It measures nothing; speed figures come from a full run.
  add_test(NAME solver_benchmark_smoke
    COMMAND solver_benchmark --benchmark_min_time=0.001)
  set_tests_properties(solver_benchmark_smoke PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR OCCURRED" TIMEOUT 300 LABELS solver)
endif()
