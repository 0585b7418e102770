#!/usr/bin/env bash
# The main job: install, build, run. Runs the paper's merging experiment (all eight
# closed-loop runs) and prints its result tables next to the paper's; figures go to
# build/figures. Until the DDS services land (issue #4) it runs in one process.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
BUILD_DIR=$build_dir "$root/deploy/build.sh"
"$build_dir/libs/simulation/gpgstack-merging" --scenario "$root/config/scenarios/merging.yaml" \
  --figures "$build_dir/figures" "$@"
