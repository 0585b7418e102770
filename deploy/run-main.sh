#!/usr/bin/env bash
# The main job: install, build, run. Until the merging scenario lands this runs the
# solver demo on every test problem and prints its stats table.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
BUILD_DIR=$build_dir "$root/deploy/build.sh"
"$build_dir/libs/solver/gpgstack-solver-demo" "$@"
