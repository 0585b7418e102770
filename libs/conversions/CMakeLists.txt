# gpgstack_conversions: game types <-> DDS domain messages, for every service.
add_library(gpgstack_conversions src/game_messages.cpp src/plan_messages.cpp)
add_library(gpgstack::conversions ALIAS gpgstack_conversions)
gpgstack_install_library(gpgstack_conversions)
target_include_directories(gpgstack_conversions PUBLIC include)
target_link_libraries(gpgstack_conversions
  PUBLIC gpgstack_game gpgstack_messages PRIVATE gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
