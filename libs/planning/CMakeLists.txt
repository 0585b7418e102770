# gpgstack_planning: a vehicle's GPG planner (solve, warm start, plan shifting).
add_library(gpgstack_planning src/gpg_planner.cpp src/plan_shifter.cpp src/safe_stop.cpp src/path_stop.cpp
  src/plan_checker.cpp src/side_guide.cpp)
add_library(gpgstack::planning ALIAS gpgstack_planning)
gpgstack_install_library(gpgstack_planning)
target_include_directories(gpgstack_planning PUBLIC include)
target_link_libraries(gpgstack_planning PUBLIC gpgstack_game gpgstack_names PRIVATE gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
