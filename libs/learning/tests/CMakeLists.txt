add_executable(kkt_learning_test kkt_learning_test.cpp)
target_link_libraries(kkt_learning_test
  PRIVATE gpgstack_learning gpgstack_planning GTest::gtest_main gpgstack_warnings)
target_compile_definitions(kkt_learning_test PRIVATE GPGSTACK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
gtest_discover_tests(kkt_learning_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS learning)
