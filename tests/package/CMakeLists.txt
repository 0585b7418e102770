# The CMake package: a downstream project (consumer/) configured, built and run
# against an installed gpgstack (run-consumer-test.sh says how).
#   package_consumer_installed_build  installs this build tree (with its
#                                     GPGSTACK_WITH_DDS); needs it built
#   package_consumer_numerical_only   builds and installs a second gpgstack with
#                                     GPGSTACK_WITH_DDS=OFF, the DDS packages hidden
# Measured on the 2-core CI machine (shared with other builds): installed_build
# 11 s; numerical_only 260 s without ccache, 16 s with a warm ccache.
# PROCESSORS 2: each builds with -j2, so ctest -j2 runs nothing else meanwhile (the
# DDS tests' deadlines would suffer).
set(runner ${CMAKE_CURRENT_SOURCE_DIR}/run-consumer-test.sh)
set(common --source ${PROJECT_SOURCE_DIR} --build ${PROJECT_BINARY_DIR}
  --cmake ${CMAKE_COMMAND} --generator ${CMAKE_GENERATOR} --build-type ${CMAKE_BUILD_TYPE}
  --cxx ${CMAKE_CXX_COMPILER} --cc ${CMAKE_C_COMPILER} --werror ${GPGSTACK_WERROR})
if(CMAKE_MAKE_PROGRAM)
  list(APPEND common --make-program ${CMAKE_MAKE_PROGRAM})
endif()
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND common --launcher ${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
if(GPGSTACK_WITH_DDS)
  set(with_dds ON)
else()
  set(with_dds OFF)
endif()

add_test(NAME package_consumer_installed_build COMMAND ${runner} --mode installed-build
  --expect-dds ${with_dds} --time-limit 240 ${common})
set_tests_properties(package_consumer_installed_build PROPERTIES
  LABELS package TIMEOUT 300 PROCESSORS 2)

# Without DDS, the test above already covers a numerical-only install.
if(GPGSTACK_WITH_DDS)
  add_test(NAME package_consumer_numerical_only COMMAND ${runner} --mode numerical-only
    --expect-dds OFF --time-limit 840 ${common})
  set_tests_properties(package_consumer_numerical_only PROPERTIES
    LABELS package TIMEOUT 900 PROCESSORS 2)
endif()
