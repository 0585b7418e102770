# gpgstack_add_benchmark(<name> SOURCE <file> LIBS <targets...> LABEL <label>)
# A Google Benchmark executable, with config/'s path compiled in, and (with tests on)
# a short smoke run that fails when any benchmark reports an error
# (state.SkipWithError): it keeps benchmarks from rotting, it measures nothing.
# Every benchmark gets tests/support/benchmark_main.cpp as its main(): exceptions end
# with a message and exit code 2, not std::terminate.
function(gpgstack_add_benchmark name)
  cmake_parse_arguments(ARG "" "SOURCE;LABEL" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCE} ${PROJECT_SOURCE_DIR}/tests/support/benchmark_main.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark gpgstack_warnings)
  target_compile_definitions(${name} PRIVATE GPGSTACK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  if(GPGSTACK_BUILD_TESTS)
    add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.001)
    set_tests_properties(${name}_smoke PROPERTIES
      FAIL_REGULAR_EXPRESSION "ERROR OCCURRED" TIMEOUT 300 LABELS ${ARG_LABEL})
  endif()
endfunction()
