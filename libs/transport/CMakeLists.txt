# gpgstack_transport_config: the DDS-free settings of participants and endpoints
# (vendor, network, security, QoS profiles, the participant's settings) and the DDS
# config files that fill them in. No DDS vendor is needed, so it is built without
# DDS too, for whatever reads DDS config files without making a participant (the
# fuzz targets of tests/fuzz). It is installed only with the transport: its headers
# are in the transport's include/ folder, which a DDS-less install does not have.
add_library(gpgstack_transport_config
  src/vendor.cpp
  src/network_config.cpp
  src/security_config.cpp
  src/qos.cpp
  src/participant_config.cpp
  src/config_file.cpp)
add_library(gpgstack::transport_config ALIAS gpgstack_transport_config)
target_include_directories(gpgstack_transport_config PUBLIC include)
target_link_libraries(gpgstack_transport_config
  PUBLIC gpgstack_names gpgstack_config
  PRIVATE gpgstack_warnings)

# gpgstack_transport: one typed C++ interface to DDS over Fast DDS and Cyclone DDS,
# the vendor chosen at run time. Domain messages (gpgstack_messages) are converted
# to each vendor's generated types at the edge; nothing outside src/ sees a DDS type.
# Needs the DDS vendors and idl/: skipped when GPGSTACK_WITH_DDS is OFF.
if(NOT GPGSTACK_WITH_DDS)
  # Built only when something asks for it.
  set_target_properties(gpgstack_transport_config PROPERTIES EXCLUDE_FROM_ALL ON)
  return()
endif()
gpgstack_install_library(gpgstack_transport_config)
add_library(gpgstack_transport
  src/events.cpp
  src/participant_events.cpp
  src/qos_policy_names.cpp
  src/command_line.cpp
  src/endpoint_state.cpp
  src/writer_guid.cpp
  src/writer_pin.cpp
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
  PUBLIC gpgstack_transport_config gpgstack_messages gpgstack_names gpgstack_config CLI11::CLI11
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
