# A fuzz tree (GPGSTACK_BUILD_FUZZERS, clang only): included by the top-level
# CMakeLists.txt before libs/, so that every target added after it, the libraries
# included, is compiled with
#   -fsanitize=fuzzer-no-link  libFuzzer's coverage instrumentation: without it on
#                              the libraries, the fuzzer sees only the edges of its
#                              own source file and mutates blind;
#   -fsanitize=address,undefined, UB fatal (-fno-sanitize-recover): a finding must
#                              end the run with a crashing input, not a log line.
# The compiled third-party libraries (yaml-cpp, Protobuf, zlib) are the system's,
# uninstrumented; header-only Eigen is compiled into ours, instrumented.
#
#   gpgstack_add_fuzzer(<name> SOURCE <file> LIBS <targets...>)
#     A libFuzzer executable (LLVMFuzzerTestOneInput in <file>, libFuzzer's main),
#     with config/'s path compiled in (GPGSTACK_CONFIG_DIR), added to the custom
#     target gpgstack_fuzzers: building that target builds the fuzzers and only the
#     libraries they link.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GPGSTACK_BUILD_FUZZERS needs clang (libFuzzer), not "
    "${CMAKE_CXX_COMPILER_ID}: configure with -DCMAKE_CXX_COMPILER=clang++ "
    "-DCMAKE_C_COMPILER=clang (tests/fuzz/build-fuzz-tree.sh does)")
endif()

set(GPGSTACK_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer)
add_compile_options(-fsanitize=fuzzer-no-link ${GPGSTACK_SANITIZERS})
add_link_options(${GPGSTACK_SANITIZERS})

add_custom_target(gpgstack_fuzzers)

function(gpgstack_add_fuzzer name)
  cmake_parse_arguments(ARG "" "SOURCE" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCE})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} gpgstack_warnings)
  target_compile_definitions(${name} PRIVATE GPGSTACK_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  add_dependencies(gpgstack_fuzzers ${name})
endfunction()
