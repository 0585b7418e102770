gpgstack_add_gtest(transport_roundtrip_test LABEL transport NETNS TIMEOUT 120
  LIBS gpgstack_transport gpgstack_message_samples gpgstack_netns_check)
gpgstack_add_gtest(transport_loopback_test LABEL transport NETNS TIMEOUT 120
  LIBS gpgstack_transport gpgstack_message_samples gpgstack_netns_check)
gpgstack_add_gtest(transport_config_test LABEL transport LIBS gpgstack_transport)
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
