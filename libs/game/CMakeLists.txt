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
