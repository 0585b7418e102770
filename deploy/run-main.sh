#!/usr/bin/env bash
# The main job: install, build, run. Runs the paper's merging experiment (all eight
# closed-loop runs) as the service processes over DDS (deploy/launch.sh, arguments
# passed on) and prints its result table next to the paper's; then the one-process
# reference tool, whose table must be the same (figures go to build/figures).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
BUILD_DIR=$build_dir "$root/deploy/build.sh"
"$root/deploy/launch.sh" --build-dir "$build_dir" "$@"
echo
echo "The one-process reference (gpgstack-experiment), for comparison:"
"$build_dir/libs/simulation/gpgstack-experiment" --scenario "$root/config/scenarios/merging.yaml" \
  --figures "$build_dir/figures" --quiet
