# gpgstack_service: what every service process shares: the command line, the
# logger, clean shutdown on SIGINT/SIGTERM, the injected clocks.
add_library(gpgstack_service src/stop_flag.cpp src/clock.cpp src/service_options.cpp src/notifier.cpp src/summary_file.cpp
  src/realtime_setup.cpp src/telemetry_figures.cpp src/low_priority_worker.cpp
  src/shared_parameters_link.cpp src/endpoint_figures.cpp src/world_state_order.cpp
  src/parameter_bounds_file.cpp)
target_include_directories(gpgstack_service PUBLIC include)
target_link_libraries(gpgstack_service
  PUBLIC gpgstack_transport gpgstack_sharing spdlog::spdlog CLI11::CLI11 PRIVATE gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
