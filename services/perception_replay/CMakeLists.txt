# gpgstack-perception-replay: the world state of a simulated or recorded run.
add_library(gpgstack_perception_node perception_config.cpp plan_follower.cpp perception_node.cpp)
target_include_directories(gpgstack_perception_node PUBLIC .)
target_link_libraries(gpgstack_perception_node
  PUBLIC gpgstack_service gpgstack_simulation gpgstack_car gpgstack_conversions gpgstack_records gpgstack_config
  PRIVATE gpgstack_warnings)

add_executable(gpgstack-perception-replay main.cpp)
target_link_libraries(gpgstack-perception-replay PRIVATE gpgstack_perception_node gpgstack_warnings)
gpgstack_install_program(gpgstack-perception-replay)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
