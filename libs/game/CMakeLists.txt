# gpgstack_game: player dynamics, vehicle geometry, collision and road constraints,
# cost terms, the GPG optimal control problem (single shooting, adjoint gradients)
# and scenario files.
add_library(gpgstack_game
  src/dynamics.cpp
  src/game_definition.cpp
  src/game_layout.cpp
  src/gpg_problem.cpp
  src/scenario.cpp)
add_library(gpgstack::game ALIAS gpgstack_game)
target_include_directories(gpgstack_game PUBLIC include)
target_link_libraries(gpgstack_game
  PUBLIC gpgstack_solver Eigen3::Eigen
  PRIVATE yaml-cpp gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()

if(GPGSTACK_BUILD_BENCHMARKS)
  add_executable(gpg_evaluation_benchmark bench/gpg_evaluation_benchmark.cpp)
  target_link_libraries(gpg_evaluation_benchmark
    PRIVATE gpgstack_game benchmark::benchmark gpgstack_warnings)
  target_compile_definitions(gpg_evaluation_benchmark
    PRIVATE GPGSTACK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  if(GPGSTACK_BUILD_TESTS)
    add_test(NAME gpg_evaluation_benchmark_smoke
      COMMAND gpg_evaluation_benchmark --benchmark_min_time=0.001)
    set_tests_properties(gpg_evaluation_benchmark_smoke PROPERTIES
      FAIL_REGULAR_EXPRESSION "ERROR OCCURRED" TIMEOUT 300 LABELS game)
  endif()
endif()
