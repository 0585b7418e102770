# gpgstack_config: the one strict YAML reader of the project. Every config file
# (scenarios, DDS configs, service parameters, reference data) is read through it,
# so all refuse unknown and duplicate keys, truncated integers, non-finite numbers
# and oversized files the same way, with "file:line: key: reason" errors.
add_library(gpgstack_config src/node.cpp src/document.cpp)
add_library(gpgstack::config ALIAS gpgstack_config)
gpgstack_install_library(gpgstack_config)
target_include_directories(gpgstack_config PUBLIC include)
target_link_libraries(gpgstack_config PUBLIC gpgstack_names yaml-cpp PRIVATE gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
