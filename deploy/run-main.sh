#!/usr/bin/env bash
# The main job: install, build, run. Runs the paper's merging experiment (all eight
# closed-loop runs) as the service processes over DDS (deploy/launch.sh, arguments
# passed on) and prints its result table next to the paper's; then the same eight
# runs with the exact collision model (merging.exact.yaml, the model of every other
# shipped scene), with each car's progress (did it merge, at which step) first,
# so that a newcomer sees both what the paper measured and what the car would do;
# then the one-process reference tool for each, whose tables must be the same
# (figures go to build/figures and build/figures/exact). With --scenario, only
# that scene.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
BUILD_DIR=$build_dir "$root/deploy/build.sh"
scenes=("$root/config/scenarios/merging.yaml" "$root/config/scenarios/merging.exact.yaml")
for arg in "$@"; do
  [[ $arg == --scenario || $arg == --scenario=* ]] && scenes=()
done
if [[ ${#scenes[@]} -eq 0 ]]; then
  "$root/deploy/launch.sh" --build-dir "$build_dir" "$@"
  exit
fi
# args_for NAME: the arguments with a given --out DIR turned into DIR/NAME (the two
# scenes' runs have the same names).
args_for() {
  local name=$1 next_is_out=0 a
  shift
  for a in "$@"; do
    if [[ $next_is_out == 1 ]]; then
      printf '%s\0' "$a/$name"
      next_is_out=0
    elif [[ $a == --out ]]; then
      printf '%s\0' "$a"
      next_is_out=1
    else
      printf '%s\0' "$a"
    fi
  done
}
mapfile -d '' paper_args < <(args_for paper "$@")
mapfile -d '' exact_args < <(args_for exact "$@")
echo "The paper's merging experiment (product-form collision model), across the services:"
"$root/deploy/launch.sh" --build-dir "$build_dir" --scenario "${scenes[0]}" "${paper_args[@]}"
echo
echo "The same experiment with the exact collision model (separating lines, 0.3 m margin at"
echo "all times, checked plans), the default of every other scene, across the services:"
"$root/deploy/launch.sh" --build-dir "$build_dir" --scenario "${scenes[1]}" "${exact_args[@]}"
echo
echo "The one-process reference (gpgstack-experiment), for comparison: the paper's model"
"$build_dir/libs/simulation/gpgstack-experiment" --scenario "${scenes[0]}" \
  --figures "$build_dir/figures" --quiet
echo
echo "and the exact model"
"$build_dir/libs/simulation/gpgstack-experiment" --scenario "${scenes[1]}" \
  --figures "$build_dir/figures/exact" --quiet
