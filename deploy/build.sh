#!/usr/bin/env bash
# Installs what is missing, then configures and builds gpgstack (Release, -j2),
# through ccache where it works (GPGSTACK_CCACHE=0: not): the suite's package
# test builds the numerical libraries a second time, without DDS, with the same
# commands, and takes them from the cache (on a clean 2-core machine 172 s
# without it).
# BUILD_DIR (default: build) and JOBS (default: 2) may be set in the environment.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
jobs=${JOBS:-2}

"$root/deploy/install-deps.sh"
launcher=()
if [[ ${GPGSTACK_CCACHE:-1} != 0 ]] && command -v ccache >/dev/null && ccache --show-stats >/dev/null 2>&1; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
cmake --build "$build_dir" -j "$jobs"
