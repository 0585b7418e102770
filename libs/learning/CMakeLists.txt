# gpgstack_learning: inverse optimal control of the human players' parameters on
# the KKT conditions of the penalized GPG, online.
add_library(gpgstack_learning src/kkt_learning_problem.cpp src/online_learner.cpp)
add_library(gpgstack::learning ALIAS gpgstack_learning)
gpgstack_install_library(gpgstack_learning)
target_include_directories(gpgstack_learning PUBLIC include)
target_link_libraries(gpgstack_learning PUBLIC gpgstack_game PRIVATE gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
