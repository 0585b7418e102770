# gpgstack_sharing: vehicle-to-vehicle sharing of autonomous cars' own parameters
# (the paper's Assumption 2) without DDS: what a car shares about itself, the
# checks a received value must pass, the table of the last good values and where
# each player's parameters come from. The planner and learner services wire it to
# the shared-parameters topics.
add_library(gpgstack_sharing
  src/parameter_bounds.cpp
  src/own_parameters.cpp
  src/parameter_composer.cpp
  src/shared_parameter_table.cpp
  src/parameter_version.cpp)
add_library(gpgstack::sharing ALIAS gpgstack_sharing)
gpgstack_install_library(gpgstack_sharing)
target_include_directories(gpgstack_sharing PUBLIC include)
target_link_libraries(gpgstack_sharing
  PUBLIC gpgstack_game gpgstack_messages gpgstack_names PRIVATE gpgstack_conversions gpgstack_config gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
