# gpgstack-telemetry: latency, deadline outcomes, Prometheus metrics, records, reports.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# What the service measures and writes, without DDS (the tests drive it directly).
add_library(gpgstack_telemetry_core telemetry_config.cpp latency_series.cpp telemetry_core.cpp
  prometheus_text.cpp telemetry_report.cpp process_samples.cpp soak_report.cpp)
target_include_directories(gpgstack_telemetry_core PUBLIC .)
target_link_libraries(gpgstack_telemetry_core
  PUBLIC gpgstack_records gpgstack_config PRIVATE gpgstack_plots yaml-cpp gpgstack_warnings)

add_library(gpgstack_telemetry_node telemetry_node.cpp metrics_server.cpp)
target_link_libraries(gpgstack_telemetry_node
  PUBLIC gpgstack_telemetry_core gpgstack_service PRIVATE PkgConfig::CPP_HTTPLIB gpgstack_warnings)

add_executable(gpgstack-telemetry main.cpp)
target_link_libraries(gpgstack-telemetry PRIVATE gpgstack_telemetry_node gpgstack_scenario gpgstack_warnings)
gpgstack_install_program(gpgstack-telemetry)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()

add_executable(gpgstack-latency-table latency_table.cpp)
target_link_libraries(gpgstack-latency-table PRIVATE gpgstack_telemetry_core gpgstack_warnings)
gpgstack_install_program(gpgstack-latency-table)

add_executable(gpgstack-soak-report soak_report_main.cpp)
target_link_libraries(gpgstack-soak-report PRIVATE gpgstack_telemetry_core gpgstack_scenario CLI11::CLI11
  gpgstack_warnings)
gpgstack_install_program(gpgstack-soak-report)
