#!/usr/bin/env bash
# The speed benchmark (issue goals: learner, GPG, scale, horizon): builds
# gpgstack-speed-bench if needed and prints its one table. Every run is a closed
# loop in one process, run twice: deterministic mode gives the evaluation counts
# and evaluation-cap hits (the same on every machine), realtime mode the wall
# times under the scenario's time caps. A benchmark, not a test: times depend on
# the machine and its load; run it on an idle machine.
#
#   deploy/bench-speed.sh [--build-dir DIR] [gpgstack-speed-bench options...]
#
#   --sections LIST   merging, scale, horizon (default: all three)
#   --max-players P   largest queue scene of the scale section (default 8)
#   --horizons N...   horizons of the horizon section (default 10 15 30 60)
#   --steps S         closed-loop steps per run (default: the scenario's 55)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
args=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --build-dir) build_dir=$2; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) args+=("$1"); shift ;;
  esac
done
bench=$build_dir/libs/simulation/gpgstack-speed-bench
if [[ ! -x $bench ]]; then
  [[ -f $build_dir/CMakeCache.txt ]] || cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build_dir" --target gpgstack-speed-bench -j2
fi
exec "$bench" --config-dir "$root/config" "${args[@]}"
