# libFuzzer targets of the readers of untrusted bytes and of message validation,
# one source file each, with a committed seed corpus each in corpus/<target>/
# (corpus/README.md says what the seeds are):
#   fuzz_scenario       scenario files (gpgstack_scenario's parse_scenario)
#   fuzz_dds_config     DDS config files (gpgstack_transport_config's
#                       parse_participant_config)
#   fuzz_record_reader  record files (gpgstack_records' RecordReader, from memory)
#   fuzz_messages       messages::validate and the conversions of the messages to the
#                       merging game's states, plans and parameters
#
# This file serves two trees:
# - a fuzz tree (GPGSTACK_BUILD_FUZZERS, clang): the targets, in gpgstack_fuzzers;
# - the normal tree: the `fuzz` tests, which make such a tree in
#   <build>/fuzz-tree (fuzz_tree_builds, the fixture's setup) and run each target
#   for a bounded time on a scratch copy of its corpus (run-fuzzer.sh).

if(GPGSTACK_BUILD_FUZZERS)
  gpgstack_add_fuzzer(fuzz_scenario SOURCE fuzz_scenario.cpp LIBS gpgstack_scenario gpgstack_config)
  gpgstack_add_fuzzer(fuzz_dds_config SOURCE fuzz_dds_config.cpp LIBS gpgstack_transport_config)
  gpgstack_add_fuzzer(fuzz_record_reader SOURCE fuzz_record_reader.cpp LIBS gpgstack_records)
  gpgstack_add_fuzzer(fuzz_messages SOURCE fuzz_messages.cpp
    LIBS gpgstack_messages gpgstack_message_samples gpgstack_conversions gpgstack_car gpgstack_scenario)
  return()
endif()

# The fuzz tree: clang, no DDS, no tests, no benchmarks; only gpgstack_fuzzers is
# built (-j2). Skipped (exit 77) when clang is not installed. Measured on the 2-core
# machine (shared with other builds): 84 to 104 s from scratch, seconds when a
# library changed; of that, libs/planning and libs/conversions (only fuzz_messages
# needs them) about 12 s. Each target then runs about 12 s (10 s of fuzzing).
set(fuzz_tree ${CMAKE_BINARY_DIR}/fuzz-tree)
set(build_args --source ${PROJECT_SOURCE_DIR} --build ${fuzz_tree} --cmake ${CMAKE_COMMAND}
  --generator ${CMAKE_GENERATOR} --werror ${GPGSTACK_WERROR})
if(CMAKE_MAKE_PROGRAM)
  list(APPEND build_args --make-program ${CMAKE_MAKE_PROGRAM})
endif()
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND build_args --launcher ${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
add_test(NAME fuzz_tree_builds COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build-fuzz-tree.sh ${build_args})
# PROCESSORS 2: it builds with -j2, so ctest -j2 runs nothing else meanwhile.
set_tests_properties(fuzz_tree_builds PROPERTIES
  FIXTURES_SETUP fuzz_tree LABELS fuzz TIMEOUT 1200 PROCESSORS 2 SKIP_RETURN_CODE 77)

# gpgstack_fuzz_test(<target> MAX_LEN <bytes> [MALLOC_LIMIT_MB <mb>])
# <target> for 10 s on a scratch copy of corpus/<target> in this build folder; a
# finding fails the test and leaves the input in <build>/tests/fuzz/<target>/artifacts.
# MAX_LEN: the longest input tried (at least the longest seed); MALLOC_LIMIT_MB: the
# largest single allocation allowed (default: the RSS limit, 1024 MB).
function(gpgstack_fuzz_test target)
  cmake_parse_arguments(ARG "" "MAX_LEN;MALLOC_LIMIT_MB" "" ${ARGN})
  set(limits --max-len ${ARG_MAX_LEN})
  if(ARG_MALLOC_LIMIT_MB)
    list(APPEND limits --malloc-limit-mb ${ARG_MALLOC_LIMIT_MB})
  endif()
  add_test(NAME fuzz_${target}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-fuzzer.sh
      --fuzzer ${fuzz_tree}/tests/fuzz/fuzz_${target}
      --corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
      --work ${CMAKE_CURRENT_BINARY_DIR}/${target}
      --time 10 --timeout 10 --rss-limit-mb 1024 ${limits})
  set_tests_properties(fuzz_${target} PROPERTIES
    FIXTURES_REQUIRED fuzz_tree LABELS fuzz TIMEOUT 120 SKIP_RETURN_CODE 77)
endfunction()

# The longest seeds: 8.9 kB (a scenario), 1.1 kB (a DDS config), 7 kB (a record file).
gpgstack_fuzz_test(scenario MAX_LEN 16384)
gpgstack_fuzz_test(dds_config MAX_LEN 4096)
# A record file's reader allocates no frame larger than the input holds: anything
# near 16 MB for an input of 16 kB is a lying length believed.
gpgstack_fuzz_test(record_reader MAX_LEN 16384 MALLOC_LIMIT_MB 16)
gpgstack_fuzz_test(messages MAX_LEN 4096)
