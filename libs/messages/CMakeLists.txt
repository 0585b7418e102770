# gpgstack_messages: the domain model of every DDS message (plain C++ structs) and
# their validation. Knows nothing of DDS: the transport converts at the edge.
add_library(gpgstack_messages src/validation.cpp src/describe.cpp)
add_library(gpgstack::messages ALIAS gpgstack_messages)
gpgstack_install_library(gpgstack_messages)
target_include_directories(gpgstack_messages PUBLIC include)
target_link_libraries(gpgstack_messages PUBLIC gpgstack_names PRIVATE gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Fully populated sample messages for the tests and benchmarks of this and the
# transport library.
add_library(gpgstack_message_samples INTERFACE)
target_include_directories(gpgstack_message_samples INTERFACE test_support/include)
target_link_libraries(gpgstack_message_samples INTERFACE gpgstack_messages)
