#!/usr/bin/env bash
# The fuzz tree of the `fuzz` tests: configures gpgstack with clang,
# GPGSTACK_BUILD_FUZZERS=ON and without DDS, tests or benchmarks (a later run
# reconfigures the same tree, in seconds), then builds the target gpgstack_fuzzers
# only (-j2): the fuzzers and the libraries they link, instrumented
# (cmake/GpgstackFuzzing.cmake). -O1 -g, and no NDEBUG: Eigen's assertions are
# findings too.
# Exit code 77 (a skip) when clang is not installed; a clang without libFuzzer's
# runtime is a failure that says which package is missing.
#
# build-fuzz-tree.sh --source DIR --build DIR [--cmake PATH] [--generator G]
#   [--make-program PATH] [--launcher PATH] [--werror ON|OFF]
set -euo pipefail

source_dir= build_dir= cmake=cmake generator=Ninja make_program= launcher= werror=ON
while [[ $# -gt 0 ]]; do
  [[ $# -ge 2 ]] || { echo "fuzz tree: option $1 needs a value" >&2; exit 2; }
  case $1 in
    --source) source_dir=$2 ;;
    --build) build_dir=$2 ;;
    --cmake) cmake=$2 ;;
    --generator) generator=$2 ;;
    --make-program) make_program=$2 ;;
    --launcher) launcher=$2 ;;
    --werror) werror=$2 ;;
    *) echo "fuzz tree: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
[[ -n $source_dir && -n $build_dir ]] || { echo "fuzz tree: --source and --build are required" >&2; exit 2; }

# Debian's clang (package clang) and its runtime libraries (libclang-rt-dev), as
# deploy/install-deps.sh installs them.
cxx=$(command -v clang++ || command -v clang++-14 || true)
cc=$(command -v clang || command -v clang-14 || true)
if [[ -z $cxx || -z $cc ]]; then
  echo "fuzz tree: SKIPPED: clang is not installed (deploy/install-deps.sh installs it)"
  exit 77
fi
runtime=$("$cxx" -print-file-name=libclang_rt.fuzzer-x86_64.a)
if [[ $runtime != /* || ! -f $runtime ]]; then
  echo "fuzz tree: $cxx has no libFuzzer runtime (libclang_rt.fuzzer-x86_64.a): install" \
    "libclang-rt-dev (deploy/install-deps.sh)" >&2
  exit 1
fi

args=(-S "$source_dir" -B "$build_dir" -G "$generator"
      -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc"
      -DCMAKE_BUILD_TYPE=RelWithDebInfo
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g"
      -DGPGSTACK_BUILD_FUZZERS=ON -DGPGSTACK_WITH_DDS=OFF
      -DGPGSTACK_BUILD_TESTS=OFF -DGPGSTACK_BUILD_BENCHMARKS=OFF -DGPGSTACK_WERROR="$werror")
[[ -n $make_program ]] && args+=(-DCMAKE_MAKE_PROGRAM="$make_program")
[[ -n $launcher ]] && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher"
                             -DCMAKE_C_COMPILER_LAUNCHER="$launcher")

start=$SECONDS
mkdir -p "$build_dir"
log=$build_dir/fuzz-tree-build.log
: >"$log"
# step NAME COMMAND...: its output goes to the log (kept in the tree), printed (last
# 80 lines) on failure.
step() {
  local name=$1 t0=$SECONDS
  shift
  if ! "$@" >>"$log" 2>&1; then
    echo "---- last lines of the output of: $*" >&2
    tail -n 80 "$log" >&2
    echo "fuzz tree: FAILED: $name" >&2
    exit 1
  fi
  echo "fuzz tree: $name ($((SECONDS - t0)) s)"
}
step "configure $build_dir with $("$cxx" --version | head -n 1)" "$cmake" "${args[@]}"
step "build gpgstack_fuzzers (-j2)" "$cmake" --build "$build_dir" --target gpgstack_fuzzers -j 2
echo "fuzz tree: ready in $((SECONDS - start)) s"
