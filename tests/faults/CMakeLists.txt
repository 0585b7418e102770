# Fault tests: services killed and restarted under launch.sh's supervisor, checked
# for recovery with the record's timeline (each prints its measured figures). Every
# test here runs the four services in realtime and holds them to realtime figures
# (plans solved, first plans solved after a restart, deadlines), so each runs alone
# (RUN_SERIAL), as the soaks do: two such stacks at once put six solvers on two
# cores, and the figures would be of that, not of the fault (measured: the restarted
# planner's first plan came as a safe stop once, its cold-started exact solve ending
# infeasible while the network test's stack ran beside it).
foreach(vendors mixed cyclonedds)
  add_test(NAME faults_kill_and_restart_${vendors}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/process-faults.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/kill-and-restart-${vendors} ${vendors})
  set_tests_properties(faults_kill_and_restart_${vendors} PROPERTIES LABELS faults TIMEOUT 180
    RUN_SERIAL TRUE)
endforeach()

# A car restarted after changing its parameters is accepted again at once (its
# versions carry its start time).
add_test(NAME faults_restart_after_parameter_change
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart-shared-parameters.sh ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/restart-shared-parameters)
set_tests_properties(faults_restart_after_parameter_change PROPERTIES LABELS faults TIMEOUT 120
  RUN_SERIAL TRUE)
add_test(NAME faults_restart_after_parameter_change_secure
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/restart-shared-parameters.sh ${PROJECT_SOURCE_DIR}
          ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/restart-shared-parameters-secure secure)
set_tests_properties(faults_restart_after_parameter_change_secure PROPERTIES LABELS faults
  TIMEOUT 120 RUN_SERIAL TRUE)

# Loss and delay between two hosts (network namespaces made by the test), through
# gpgstack-netem-wire: netem's drop and delay between two TUN devices, for kernels
# without the netem qdisc.
add_executable(gpgstack-netem-wire netem_wire.cpp)
target_link_libraries(gpgstack-netem-wire PRIVATE CLI11::CLI11 gpgstack_warnings)
add_test(NAME faults_network_loss_and_delay
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/network-impairment.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/network-impairment 10)
set_tests_properties(faults_network_loss_and_delay PROPERTIES LABELS faults TIMEOUT 400
  RUN_SERIAL TRUE)

# A CPU hog on every core for 10 s, the planner at normal scheduling, then at SCHED_FIFO.
add_test(NAME faults_cpu_starvation
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cpu-starvation.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cpu-starvation)
set_tests_properties(faults_cpu_starvation PROPERTIES LABELS faults TIMEOUT 200 RUN_SERIAL TRUE)

# Bad input against the running stack: gpgstack-hostile-peer joins its domain and
# writes malformed samples (the vendor's own API, past our validation) and
# well-formed ones that are not the scene's; every service must refuse each with
# a counter, keep its deadline and its memory, and not crash. RUN_SERIAL as the
# soaks: it also holds the realtime planner to solving all but 2 cycles, a figure of
# the stack's own load that another test's builds on the same two cores would decide
# instead (in the full suite beside the fuzz and package builds it solved 34 of 49).
add_executable(gpgstack-hostile-peer hostile_peer.cpp)
target_link_libraries(gpgstack-hostile-peer PRIVATE gpgstack_transport gpgstack_idl_fastdds
  gpgstack_message_samples gpgstack_scenario gpgstack_sharing gpgstack_conversions CLI11::CLI11
  gpgstack_warnings)
target_include_directories(gpgstack-hostile-peer PRIVATE ${PROJECT_SOURCE_DIR}/libs/transport/src
  ${PROJECT_SOURCE_DIR}/libs/transport/tests)
add_test(NAME faults_hostile_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hostile-input.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/hostile-input)
set_tests_properties(faults_hostile_input PROPERTIES LABELS faults TIMEOUT 180 RUN_SERIAL TRUE)
