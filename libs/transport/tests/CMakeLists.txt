gpgstack_add_gtest(transport_roundtrip_test LABEL transport NETNS TIMEOUT 120
  LIBS gpgstack_transport gpgstack_message_samples gpgstack_netns_check)
gpgstack_add_gtest(transport_loopback_test LABEL transport NETNS TIMEOUT 120
  LIBS gpgstack_transport gpgstack_message_samples gpgstack_netns_check)
gpgstack_add_gtest(transport_config_test LABEL transport LIBS gpgstack_transport)
gpgstack_add_gtest(log_rate_test LABEL transport LIBS gpgstack_transport)
gpgstack_add_gtest(transport_qos_test LABEL transport NETNS TIMEOUT 120
  LIBS gpgstack_transport gpgstack_message_samples gpgstack_netns_check)
# Also writes with the vendors' own APIs (raw writers that bypass our validation):
# the generated types, and src/ for the loopback DomainParticipantQos.
gpgstack_add_gtest(transport_edge_test LABEL transport NETNS TIMEOUT 120
  LIBS gpgstack_transport gpgstack_message_samples gpgstack_netns_check gpgstack_idl_cyclone gpgstack_idl_fastdds
       spdlog::spdlog)
target_include_directories(transport_edge_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
gpgstack_add_gtest(transport_liveliness_test LABEL transport NETNS TIMEOUT 120
  LIBS gpgstack_transport gpgstack_message_samples gpgstack_netns_check)
# The IDL's bounds, the Fast DDS bounds walk, the largest valid messages on the wire.
gpgstack_add_gtest(transport_bounds_test LABEL transport NETNS TIMEOUT 120
  LIBS gpgstack_transport gpgstack_message_samples gpgstack_netns_check gpgstack_idl_fastdds)
target_include_directories(transport_bounds_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_compile_definitions(transport_bounds_test PRIVATE GPGSTACK_IDL_DIR="${PROJECT_SOURCE_DIR}/idl")
# transport_oversize_probe: a reader's peak memory for one sample whose length field
# claims millions of entries (run by hand, see its header).
add_executable(transport_oversize_probe oversize_probe.cpp)
target_link_libraries(transport_oversize_probe PRIVATE gpgstack_transport gpgstack_message_samples
  gpgstack_netns_check gpgstack_idl_cyclone gpgstack_idl_fastdds)
target_include_directories(transport_oversize_probe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
# A raw Cyclone DDS writer of hand-built CDR streams in its own process (started by
# transport_edge_test: in one process Cyclone delivers locally, without deserializing).
add_executable(transport_raw_cyclone_writer raw_cyclone_writer.cpp)
target_link_libraries(transport_raw_cyclone_writer PRIVATE gpgstack_transport gpgstack_message_samples)
target_include_directories(transport_raw_cyclone_writer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
add_dependencies(transport_edge_test transport_raw_cyclone_writer)
target_compile_definitions(transport_edge_test PRIVATE
  GPGSTACK_RAW_CYCLONE_WRITER="$<TARGET_FILE:transport_raw_cyclone_writer>")
gpgstack_add_gtest(writer_pin_test LABEL transport LIBS gpgstack_transport)
gpgstack_add_gtest(transport_writer_trust_test LABEL transport NETNS TIMEOUT 120
  LIBS gpgstack_transport gpgstack_message_samples gpgstack_netns_check)
