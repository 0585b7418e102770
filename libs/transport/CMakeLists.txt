# gpgstack_transport: one typed C++ interface to DDS over Fast DDS and Cyclone DDS,
# the vendor chosen at run time. Domain messages (gpgstack_messages) are converted
# to each vendor's generated types at the edge; nothing outside src/ sees a DDS type.
# Needs the DDS vendors and idl/: skipped when GPGSTACK_WITH_DDS is OFF.
if(NOT GPGSTACK_WITH_DDS)
  return()
endif()
add_library(gpgstack_transport
  src/vendor.cpp
  src/events.cpp
  src/participant_events.cpp
  src/security_config.cpp
  src/qos.cpp
  src/qos_policy_names.cpp
  src/network_config.cpp
  src/config_file.cpp
  src/command_line.cpp
  src/endpoint_state.cpp
  src/participant.cpp
  src/loopback_bind_guard.cpp
  src/idl_bounds_check.cpp
  src/fastdds/fastdds_conversions.cpp
  src/fastdds/fastdds_bounded_type.cpp
  src/fastdds/fastdds_qos.cpp
  src/fastdds/fastdds_core.cpp
  src/fastdds/fastdds_participant.cpp
  src/cyclonedds/cyclone_conversions.cpp
  src/cyclonedds/cyclone_qos.cpp
  src/cyclonedds/cyclone_core.cpp
  src/cyclonedds/cyclone_deserialization_watch.cpp
  src/cyclonedds/cyclone_security_watch.cpp
  src/cyclonedds/cyclone_participant.cpp)
add_library(gpgstack::transport ALIAS gpgstack_transport)
gpgstack_install_library(gpgstack_transport)
target_include_directories(gpgstack_transport PUBLIC include PRIVATE src)
target_link_libraries(gpgstack_transport
  PUBLIC gpgstack_messages gpgstack_names gpgstack_config CLI11::CLI11
  PRIVATE gpgstack_idl_fastdds gpgstack_idl_cyclone spdlog::spdlog gpgstack_warnings)

# gpgstack-dds-echo: prints what arrives on a gpgstack topic (for people debugging).
add_executable(gpgstack-dds-echo apps/dds_echo.cpp)
target_link_libraries(gpgstack-dds-echo PRIVATE gpgstack_transport spdlog::spdlog gpgstack_warnings)

gpgstack_install_program(gpgstack-dds-echo)

# For the DDS tests and benchmarks: the check that they run in a private network
# namespace.
add_library(gpgstack_netns_check test_support/src/private_network_namespace.cpp)
target_include_directories(gpgstack_netns_check PUBLIC test_support/include)
target_link_libraries(gpgstack_netns_check PRIVATE gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GPGSTACK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
