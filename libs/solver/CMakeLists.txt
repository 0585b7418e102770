# gpgstack_solver: PANOC with L-BFGS over a box, inside an augmented Lagrangian
# outer loop with a second, quadratic-penalty constraint group.
add_library(gpgstack_solver
  src/alm_solver.cpp
  src/augmented_lagrangian.cpp
  src/box.cpp
  src/gradient_check.cpp
  src/lbfgs.cpp
  src/panoc_solver.cpp
  src/problem.cpp)
add_library(gpgstack::solver ALIAS gpgstack_solver)
gpgstack_install_library(gpgstack_solver)
target_include_directories(gpgstack_solver PUBLIC include)
target_link_libraries(gpgstack_solver PUBLIC Eigen3::Eigen gpgstack::names PRIVATE gpgstack_warnings)

# Problems with known solutions: for the tests, the benchmark and the demo.
add_library(gpgstack_solver_test_problems
  test_problems/src/catalogue.cpp
  test_problems/src/test_problems.cpp)
target_include_directories(gpgstack_solver_test_problems PUBLIC test_problems/include)
target_link_libraries(gpgstack_solver_test_problems
  PUBLIC gpgstack_solver PRIVATE gpgstack_warnings)

add_executable(gpgstack-solver-demo demo/solver_demo.cpp)
target_link_libraries(gpgstack-solver-demo
  PRIVATE gpgstack_solver_test_problems CLI11::CLI11 gpgstack_warnings)

gpgstack_install_program(gpgstack-solver-demo)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GPGSTACK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
