# gpgstack_plots: SVG pictures of numbers: line charts (axes with round ticks, one
# polyline per series, a legend), alone or side by side, and the SVG text helpers
# the scene figures share. Used by the merging figures and the telemetry report.
add_library(gpgstack_plots src/svg_text.cpp src/line_chart.cpp)
add_library(gpgstack::plots ALIAS gpgstack_plots)
gpgstack_install_library(gpgstack_plots)
target_include_directories(gpgstack_plots PUBLIC include)
target_link_libraries(gpgstack_plots PRIVATE gpgstack_warnings)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# For tests that read pictures back (the charts', the telemetry report's).
add_library(gpgstack_plots_test_support INTERFACE)
target_include_directories(gpgstack_plots_test_support INTERFACE test_support/include)
