gpgstack_add_gtest(record_file_test LABEL records LIBS gpgstack_records gpgstack_message_samples
  gpgstack_malloc_counter protobuf::libprotobuf ZLIB::ZLIB)
# Also writes records no RecordWriter would (raw frames of the generated types, src/'s
# conversions): the generated header must exist before it compiles. The malloc
# counter: the largest allocation of a reader given a lying length.
target_include_directories(record_file_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src
  $<TARGET_PROPERTY:gpgstack_records_proto,INTERFACE_INCLUDE_DIRECTORIES>)
add_dependencies(record_file_test gpgstack_records_proto)

# The tool on a good, a cut and a corrupted file, written by record_fixture.
add_executable(record_fixture record_fixture.cpp)
target_link_libraries(record_fixture PRIVATE gpgstack_records gpgstack_message_samples gpgstack_warnings)
set(_fixtures ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
set(_expect_error ${PROJECT_SOURCE_DIR}/tests/cli/expect-error.sh)
add_test(NAME record_fixtures_written COMMAND record_fixture ${_fixtures})
set_tests_properties(record_fixtures_written PROPERTIES FIXTURES_SETUP record_files)
# Exit code 0 and the line (expect-error.sh checks both; a bare
# PASS_REGULAR_EXPRESSION would ignore the exit code).
add_test(NAME record_tool_info_summarizes_a_file
  COMMAND ${_expect_error} 0 "^gpgstack/world_state +world_state +10 +1.800$"
          $<TARGET_FILE:gpgstack-record> info ${_fixtures}/good.gpgrec)
add_test(NAME record_tool_dumps_world_states_as_csv
  COMMAND ${_expect_error} 0 "^9,1800000000,31,obstacle,11.25,1.5,"
          $<TARGET_FILE:gpgstack-record> dump ${_fixtures}/good.gpgrec --topic world_state --format csv)
add_test(NAME record_tool_names_the_offset_of_a_cut_record
  COMMAND ${_expect_error} 1 "cut.gpgrec: byte [0-9]+: record 6: truncated: .*\\(the 6 records before it are intact\\)"
          $<TARGET_FILE:gpgstack-record> info ${_fixtures}/cut.gpgrec)
add_test(NAME record_tool_names_the_offset_of_a_corrupted_record
  COMMAND ${_expect_error} 1 "flipped.gpgrec: byte [0-9]+: record 3: corrupted: checksum mismatch"
          $<TARGET_FILE:gpgstack-record> dump ${_fixtures}/flipped.gpgrec --format json)
add_test(NAME record_tool_refuses_a_file_that_is_no_record
  COMMAND ${_expect_error} 2 "not a gpgstack record file, or its header is corrupted"
          $<TARGET_FILE:gpgstack-record> info ${PROJECT_SOURCE_DIR}/config/scenarios/merging.yaml)
set_tests_properties(record_tool_info_summarizes_a_file record_tool_dumps_world_states_as_csv
  record_tool_names_the_offset_of_a_cut_record record_tool_names_the_offset_of_a_corrupted_record
  record_tool_refuses_a_file_that_is_no_record PROPERTIES FIXTURES_REQUIRED record_files)
set_tests_properties(record_fixtures_written record_tool_info_summarizes_a_file
  record_tool_dumps_world_states_as_csv record_tool_names_the_offset_of_a_cut_record
  record_tool_names_the_offset_of_a_corrupted_record record_tool_refuses_a_file_that_is_no_record
  PROPERTIES LABELS records TIMEOUT 60)
