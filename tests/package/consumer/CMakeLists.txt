# A downstream project, as a user would write it: built against an installed
# gpgstack by tests/package/run-consumer-test.sh, never as part of gpgstack's build.
cmake_minimum_required(VERSION 3.22)
project(gpgstack_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(gpgstack 0.1 REQUIRED)

# What the test expects of the installed package (-DEXPECT_WITH_DDS=ON|OFF).
if(DEFINED EXPECT_WITH_DDS AND NOT gpgstack_WITH_DDS STREQUAL EXPECT_WITH_DDS)
  message(FATAL_ERROR "gpgstack_WITH_DDS is '${gpgstack_WITH_DDS}', expected '${EXPECT_WITH_DDS}'")
endif()
set(libraries names config solver game planning learning scenario simulation messages conversions
  records)
foreach(lib IN LISTS libraries)
  if(NOT TARGET gpgstack::${lib})
    message(FATAL_ERROR "find_package(gpgstack) gave no target gpgstack::${lib}")
  endif()
endforeach()
foreach(lib transport transport_config)
  if(gpgstack_WITH_DDS AND NOT TARGET gpgstack::${lib})
    message(FATAL_ERROR "gpgstack_WITH_DDS is ON but there is no target gpgstack::${lib}")
  elseif(NOT gpgstack_WITH_DDS AND TARGET gpgstack::${lib})
    message(FATAL_ERROR "gpgstack_WITH_DDS is OFF but gpgstack::${lib} exists")
  endif()
endforeach()
# Every dependency in the link interfaces must be a target the package found: a
# name that is no target (a missing find_dependency) would silently become -l<name>.
foreach(lib IN LISTS gpgstack_LIBRARIES)
  get_target_property(deps gpgstack::${lib} INTERFACE_LINK_LIBRARIES)
  if(NOT deps)
    continue()
  endif()
  foreach(dep IN LISTS deps)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
    if(NOT TARGET ${dep})
      message(FATAL_ERROR "gpgstack::${lib} links '${dep}', which is no target: "
        "gpgstackConfig.cmake lacks a find_dependency for it")
    endif()
  endforeach()
endforeach()
if(TARGET gpgstack::warnings OR TARGET gpgstack_warnings)
  message(FATAL_ERROR "gpgstack's warning flags target leaked into the package")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gpgstack::solver gpgstack::game gpgstack::names
  gpgstack::scenario gpgstack::simulation gpgstack::messages gpgstack::conversions)
# The installed config/ (gpgstack_CONFIG_DIR): the consumer loads its scenario.
target_compile_definitions(consumer PRIVATE
  CONSUMER_SCENARIO="${gpgstack_CONFIG_DIR}/scenarios/merging.yaml")
if(gpgstack_WITH_DDS)
  target_link_libraries(consumer PRIVATE gpgstack::transport)
  target_compile_definitions(consumer PRIVATE CONSUMER_WITH_DDS=1)
endif()
