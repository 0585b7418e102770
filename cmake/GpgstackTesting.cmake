# gpgstack_add_gtest(<name> LABEL <label> LIBS <targets...> [TIMEOUT <s>])
# One GoogleTest executable from <name>.cpp, linked to <targets>, with the path of
# the repository's config/ compiled in (GPGSTACK_CONFIG_DIR), registered per test.
function(gpgstack_add_gtest name)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main gpgstack_warnings)
  target_compile_definitions(${name} PRIVATE GPGSTACK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS ${ARG_LABEL})
endfunction()
