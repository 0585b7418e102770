# transport_latency_bench: ping-pong round trips through gpgstack's transport and
# through each vendor's raw API (same generated types, same QoS), for every vendor
# pair, ping and pong in separate processes. It starts DDS participants: run it
# only through tests/netns/run-in-private-netns.sh (it refuses to start elsewhere).
add_executable(transport_latency_bench
  transport_latency_bench.cpp
  bench_api.cpp
  bench_command_line.cpp
  bench_qos.cpp
  echo_waiter.cpp
  our_ping_pong.cpp
  raw_fastdds_core.cpp
  raw_cyclone_core.cpp
  raw_cyclone_endpoints.cpp
  child_process.cpp
  pong_process.cpp
  latency_case.cpp
  latency_stats.cpp
  latency_report.cpp
  ping_process.cpp)
# The transport's private headers: the raw cases build their participant, writer
# and reader QoS with the very functions the transport uses.
target_include_directories(transport_latency_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(transport_latency_bench PRIVATE
  gpgstack_transport gpgstack_netns_check gpgstack_message_samples gpgstack_idl_fastdds gpgstack_idl_cyclone
  CLI11::CLI11 spdlog::spdlog gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  # The security benchmark as a user runs it, briefly: every case matches and loses nothing.
  add_test(NAME v2v_security_bench_smoke
    COMMAND ${PROJECT_SOURCE_DIR}/deploy/bench-v2v-security.sh --build-dir ${PROJECT_BINARY_DIR}
            --count 20 --rounds 1)
  set_tests_properties(v2v_security_bench_smoke PROPERTIES LABELS security TIMEOUT 120)
  # A quick run that fails when any round trip of any case is lost or a case
  # cannot match in time; it keeps the benchmark working, it measures nothing.
  add_test(NAME transport_latency_bench_smoke
    COMMAND ${GPGSTACK_NETNS_RUNNER} $<TARGET_FILE:transport_latency_bench> --count 20 --rounds 1)
  set_tests_properties(transport_latency_bench_smoke PROPERTIES LABELS transport TIMEOUT 120)
endif()

# v2v_security_bench: the cost of DDS Security on the shared-parameters topics
# (round trips secure vs plain per vendor, and the time until two cars match);
# deploy/bench-v2v-security.sh makes its fleet and runs it in a private netns.
add_executable(v2v_security_bench v2v_security_bench.cpp child_process.cpp latency_stats.cpp)
target_link_libraries(v2v_security_bench PRIVATE
  gpgstack_transport gpgstack_netns_check gpgstack_message_samples CLI11::CLI11 spdlog::spdlog
  gpgstack_warnings)
