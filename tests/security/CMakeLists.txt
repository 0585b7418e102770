# DDS Security on the shared-parameters topics, both vendors (the fleets are made
# by deploy/make-fleet-pki.sh with openssl). The senders run in their own
# processes (v2v_sender).
add_executable(v2v_sender v2v_sender.cpp)
target_compile_definitions(v2v_sender PRIVATE GPGSTACK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
target_link_libraries(v2v_sender PRIVATE gpgstack_transport gpgstack_sharing gpgstack_scenario gpgstack_conversions
  spdlog::spdlog CLI11::CLI11 gpgstack_warnings)

gpgstack_add_gtest(v2v_security_test LABEL security TIMEOUT 240 NETNS
  LIBS gpgstack_service gpgstack_sharing gpgstack_scenario gpgstack_netns_check)
target_compile_definitions(v2v_security_test PRIVATE GPGSTACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  V2V_SENDER="$<TARGET_FILE:v2v_sender>")
add_dependencies(v2v_security_test v2v_sender)
