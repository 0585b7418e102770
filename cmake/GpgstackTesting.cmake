# gpgstack_add_gtest(<name> LABEL <label> LIBS <targets...> [TIMEOUT <s>] [NETNS])
# One GoogleTest executable from <name>.cpp, linked to <targets>, with the path of
# the repository's config/ compiled in (GPGSTACK_CONFIG_DIR), registered per test.
# NETNS: the test starts DDS participants, so discovery and every test run inside a
# private network namespace with only loopback (tests/netns/run-in-private-netns.sh).
set(GPGSTACK_NETNS_RUNNER ${PROJECT_SOURCE_DIR}/tests/netns/run-in-private-netns.sh)
function(gpgstack_add_gtest name)
  cmake_parse_arguments(ARG "NETNS" "LABEL;TIMEOUT" "LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main gpgstack_warnings)
  target_compile_definitions(${name} PRIVATE GPGSTACK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  if(ARG_NETNS)
    set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR ${GPGSTACK_NETNS_RUNNER})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS ${ARG_LABEL})
endfunction()
