# gpgstack_car: an autonomous car's planning (planner, plan check, contingency),
# shared by the simulated car of the closed loop and the planner service.
add_library(gpgstack_car src/braking_plans.cpp src/contingency.cpp src/car.cpp)
add_library(gpgstack::car ALIAS gpgstack_car)
gpgstack_install_library(gpgstack_car)
target_include_directories(gpgstack_car PUBLIC include)
target_link_libraries(gpgstack_car
  PUBLIC gpgstack_planning gpgstack_messages gpgstack_names PRIVATE gpgstack_conversions gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
