# gpgstack_game: player dynamics, vehicle geometry, collision and road constraints,
# cost terms and the GPG optimal control problem (single shooting, adjoint gradients).
add_library(gpgstack_game
  src/between_samples.cpp
  src/reach_bounds.cpp
  src/dynamics.cpp
  src/game_definition.cpp
  src/game_layout.cpp
  src/gpg_problem.cpp
  src/separation.cpp)
add_library(gpgstack::game ALIAS gpgstack_game)
gpgstack_install_library(gpgstack_game)
target_include_directories(gpgstack_game PUBLIC include)
target_link_libraries(gpgstack_game
  PUBLIC gpgstack_solver gpgstack_names Eigen3::Eigen
  PRIVATE gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()

if(GPGSTACK_BUILD_BENCHMARKS)
  gpgstack_add_benchmark(gpg_evaluation_benchmark SOURCE bench/gpg_evaluation_benchmark.cpp
    LIBS gpgstack_game gpgstack_scenario LABEL game)
  # The exact model on the queue family with every pair listed: cost per evaluation
  # against the interacting pairs.
  gpgstack_add_benchmark(exact_queue_evaluation_benchmark
    SOURCE bench/exact_queue_evaluation_benchmark.cpp LIBS gpgstack_game gpgstack_scenario LABEL game)
endif()
