#!/usr/bin/env bash
# The package test: a downstream project (tests/package/consumer) built against an
# installed gpgstack, then run. Two modes:
#   installed-build  install the given gpgstack build tree into a temporary prefix
#   numerical-only   configure, build (-j2) and install a second gpgstack with
#                    GPGSTACK_WITH_DDS=OFF, no tests, no benchmarks, the DDS packages
#                    hidden from find_package, into a temporary prefix
# then configure, build and run the consumer against that prefix (in numerical-only
# mode with the DDS packages hidden too), and run the installed tools briefly.
# Everything happens in one temporary folder, removed at the end (kept when
# GPGSTACK_PACKAGE_TEST_KEEP=1). Each step gets what is left of --time-limit, so the
# script fails (and cleans up) before CTest's TIMEOUT would kill it.
#
# run-consumer-test.sh --mode MODE --source DIR --build DIR --expect-dds ON|OFF
#   [--cmake PATH] [--generator G] [--make-program PATH] [--build-type T]
#   [--cxx PATH] [--cc PATH] [--launcher PATH] [--werror ON|OFF] [--time-limit S]
set -euo pipefail

mode= source_dir= build_dir= expect_dds=
cmake=cmake generator=Ninja make_program= build_type=Release cxx= cc= launcher= werror=ON
time_limit=1500
while [[ $# -gt 0 ]]; do
  [[ $# -ge 2 ]] || { echo "package test: option $1 needs a value" >&2; exit 2; }
  case $1 in
    --mode) mode=$2 ;;
    --source) source_dir=$2 ;;
    --build) build_dir=$2 ;;
    --expect-dds) expect_dds=$2 ;;
    --cmake) cmake=$2 ;;
    --generator) generator=$2 ;;
    --make-program) make_program=$2 ;;
    --build-type) build_type=$2 ;;
    --cxx) cxx=$2 ;;
    --cc) cc=$2 ;;
    --launcher) launcher=$2 ;;
    --werror) werror=$2 ;;
    --time-limit) time_limit=$2 ;;
    *) echo "package test: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
case $mode in installed-build | numerical-only) ;; *)
  echo "package test: --mode must be installed-build or numerical-only, not '$mode'" >&2; exit 2 ;;
esac
[[ -n $source_dir && -n $build_dir && -n $expect_dds ]] || {
  echo "package test: --source, --build and --expect-dds are required" >&2; exit 2; }
[[ $mode == numerical-only && $expect_dds != OFF ]] && {
  echo "package test: numerical-only builds without DDS: --expect-dds must be OFF" >&2; exit 2; }

start=$SECONDS
work=$(mktemp -d "${TMPDIR:-/tmp}/gpgstack-package-test.XXXXXX")
cleanup() {
  if [[ ${GPGSTACK_PACKAGE_TEST_KEEP:-0} == 1 ]]; then
    echo "package test: kept $work"
  else
    rm -rf "$work"
  fi
}
trap cleanup EXIT
prefix=$work/prefix

# The DDS packages, hidden from every find_package of the numerical-only case.
hide_dds=(-DCMAKE_DISABLE_FIND_PACKAGE_CycloneDDS=ON -DCMAKE_DISABLE_FIND_PACKAGE_fastrtps=ON
          -DCMAKE_DISABLE_FIND_PACKAGE_fastcdr=ON -DCMAKE_DISABLE_FIND_PACKAGE_Java=ON)
# The same toolchain as the build under test.
toolchain=(-G "$generator" -DCMAKE_BUILD_TYPE="$build_type")
[[ -n $make_program ]] && toolchain+=(-DCMAKE_MAKE_PROGRAM="$make_program")
[[ -n $cxx ]] && toolchain+=(-DCMAKE_CXX_COMPILER="$cxx")
[[ -n $cc ]] && toolchain+=(-DCMAKE_C_COMPILER="$cc")
[[ -n $launcher ]] && toolchain+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"
                                  -DCMAKE_C_COMPILER_LAUNCHER="$launcher")

fail() {
  echo "package test FAILED ($mode): $*" >&2
  exit 1
}

# step NAME COMMAND...: runs COMMAND within the time left, its output in a log that
# is printed (last 80 lines) when it fails.
step() {
  local name=$1 log
  shift
  log=$work/$(echo "$name" | tr -c 'a-zA-Z0-9\n' '-').log
  local left=$((time_limit - (SECONDS - start)))
  ((left > 0)) || fail "out of time (--time-limit $time_limit s) before: $name"
  local t0=$SECONDS
  if ! timeout --kill-after=10 "$left" "$@" >"$log" 2>&1; then
    echo "---- last lines of the output of: $*" >&2
    tail -n 80 "$log" >&2
    echo "----" >&2
    fail "$name"
  fi
  echo "package test: $name ($((SECONDS - t0)) s)"
}

expect_file() {
  [[ -e $prefix/$1 ]] || fail "the install has no $1 (an install rule is missing)"
}

if [[ $mode == installed-build ]]; then
  [[ -f $build_dir/CMakeCache.txt ]] || fail "$build_dir is not a configured build tree"
  step "install $build_dir" "$cmake" --install "$build_dir" --prefix "$prefix"
else
  inner=$work/gpgstack-build
  step "configure gpgstack with GPGSTACK_WITH_DDS=OFF" "$cmake" -S "$source_dir" -B "$inner" \
    "${toolchain[@]}" -DGPGSTACK_WITH_DDS=OFF -DGPGSTACK_BUILD_TESTS=OFF \
    -DGPGSTACK_BUILD_BENCHMARKS=OFF -DGPGSTACK_WERROR="$werror" "${hide_dds[@]}"
  # Nothing of DDS may have been looked for: a find_program or find_package leaves
  # its cache entry even when it found nothing.
  if found=$(grep -E '^(FASTDDSGEN|IDLC|Java_[A-Z_]+|CycloneDDS_DIR|fastrtps_DIR|fastcdr_DIR)[:=]' \
      "$inner/CMakeCache.txt"); then
    fail "configure with GPGSTACK_WITH_DDS=OFF looked for DDS tools or packages: $found"
  fi
  step "build gpgstack with GPGSTACK_WITH_DDS=OFF" "$cmake" --build "$inner" -j 2
  step "install it" "$cmake" --install "$inner" --prefix "$prefix"
fi

# The install tree.
cmakedir=$(cd "$prefix" && ls -d lib*/cmake/gpgstack lib/*/cmake/gpgstack 2>/dev/null | head -n 1 || true)
[[ -n $cmakedir ]] || fail "the install has no lib/cmake/gpgstack"
for f in gpgstackConfig.cmake gpgstackConfigVersion.cmake gpgstackTargets.cmake; do
  expect_file "$cmakedir/$f"
done
for f in bin/gpgstack-experiment bin/gpgstack-solver-demo share/gpgstack/config/scenarios/merging.yaml \
         include/gpgstack/solver/alm_solver.hpp include/gpgstack/scenario/scenario.hpp include/gpgstack/config/node.hpp \
         include/gpgstack/names/name_table.hpp; do
  expect_file "$f"
done
if [[ $expect_dds == ON ]]; then
  expect_file bin/gpgstack-dds-echo
  expect_file include/gpgstack/transport/participant.hpp
else
  [[ ! -e $prefix/bin/gpgstack-dds-echo && ! -e $prefix/include/gpgstack/transport ]] ||
    fail "GPGSTACK_WITH_DDS=OFF, yet the install has the transport"
fi
# Relocatable: no path into the source or build tree.
if leaks=$(grep -rlF -e "$source_dir/" -e "$build_dir/" "$prefix/$cmakedir"); then
  fail "installed CMake files name the source or build tree: $leaks"
fi
if grep -qE 'gpgstack(::|_)warnings' "$prefix/$cmakedir"/*.cmake; then
  fail "the warnings target gpgstack_warnings leaked into the export"
fi

# The consumer, against the install only.
consumer_args=("${toolchain[@]}" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
               -DEXPECT_WITH_DDS="$expect_dds")
[[ $expect_dds == OFF ]] && consumer_args+=("${hide_dds[@]}")
step "configure the consumer (find_package(gpgstack))" "$cmake" -S "$source_dir/tests/package/consumer" \
  -B "$work/consumer-build" "${consumer_args[@]}"
found_dir=$(sed -n 's/^gpgstack_DIR:PATH=//p' "$work/consumer-build/CMakeCache.txt")
[[ $found_dir == "$prefix/$cmakedir" ]] ||
  fail "the consumer found gpgstack in '$found_dir', not in the install $prefix/$cmakedir"
step "build the consumer" "$cmake" --build "$work/consumer-build" -j 2
step "run the consumer" "$work/consumer-build/consumer"
cat "$work/run-the-consumer.log"

# The installed tools start.
step "run installed gpgstack-solver-demo" "$prefix/bin/gpgstack-solver-demo" -p rosenbrock-2
step "run installed gpgstack-experiment --help" "$prefix/bin/gpgstack-experiment" --help
# From another folder, with no --scenario: the installed scenario and paper file.
step "run installed gpgstack-experiment" env -C "$work" "$prefix/bin/gpgstack-experiment" -q \
  --human courteous --belief courteous
grep -q "^courteous courteous |   36.17" "$work/run-installed-gpgstack-experiment.log" ||
  fail "the installed gpgstack-experiment did not print the courteous/courteous row"
if [[ $expect_dds == ON ]]; then
  step "run installed gpgstack-dds-echo --help" "$prefix/bin/gpgstack-dds-echo" --help
fi

echo "package test passed ($mode, GPGSTACK_WITH_DDS=$expect_dds) in $((SECONDS - start)) s"
