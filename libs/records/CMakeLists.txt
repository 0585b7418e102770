# gpgstack_records: record files of timestamped messages (world states, plans,
# estimates, vehicle parameters, telemetry), Protobuf frames written
# length-delimited with a CRC-32 each, and the gpgstack-record tool.
find_package(Protobuf REQUIRED)
find_package(ZLIB REQUIRED)

add_library(gpgstack_records_proto OBJECT proto/gpgstack_record.proto)
target_link_libraries(gpgstack_records_proto PUBLIC protobuf::libprotobuf)
protobuf_generate(TARGET gpgstack_records_proto LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/proto PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(gpgstack_records_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/proto)
set_target_properties(gpgstack_records_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(gpgstack_records src/record_file.cpp src/record_text.cpp src/proto_conversions.cpp
  src/plan_agreement.cpp
  $<TARGET_OBJECTS:gpgstack_records_proto>)
add_library(gpgstack::records ALIAS gpgstack_records)
# The generated header before the sources that include it.
add_dependencies(gpgstack_records gpgstack_records_proto)
gpgstack_install_library(gpgstack_records)
target_include_directories(gpgstack_records PUBLIC include PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/proto)
target_link_libraries(gpgstack_records
  PUBLIC gpgstack_messages
  PRIVATE protobuf::libprotobuf ZLIB::ZLIB gpgstack_warnings)

add_executable(gpgstack-record apps/record_tool.cpp)
target_link_libraries(gpgstack-record PRIVATE gpgstack_records CLI11::CLI11 gpgstack_warnings)
gpgstack_install_program(gpgstack-record)

if(GPGSTACK_BUILD_TESTS)
  add_subdirectory(tests)
endif()
