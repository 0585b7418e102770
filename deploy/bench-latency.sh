#!/usr/bin/env bash
# The latency benchmark of the services: runs the courteous merging scenario in
# realtime (55 steps of 0.2 s) once per DDS setup (all Cyclone DDS, all Fast DDS,
# mixed), N times each, and prints, from telemetry's records pooled per setup,
# end-to-end latency world state -> plan next to the solve time of the same
# cycles, and the hop latencies (gpgstack-latency-table).
# A benchmark, not a test: figures depend on the machine and its load.
#
#   deploy/bench-latency.sh [--learning fixed|learning] [--repeat N] [--out DIR]
#                           [--dds LIST] [--build-dir DIR] [launch.sh options...]
#
#   --dds LIST     comma-separated setups (default: cyclonedds,fastdds,mixed)
#   --repeat N     runs per setup, pooled into its row (default 3: 165 cycles)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
setups=cyclonedds,fastdds,mixed learning=learning repeat=3 out="" extra=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --dds) setups=$2; shift 2 ;;
    --learning) learning=$2; shift 2 ;;
    --repeat) repeat=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --build-dir) build_dir=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) extra+=("$1"); shift ;;
  esac
done
out=${out:-$build_dir/bench/latency-$(date +%Y%m%d-%H%M%S)}
mkdir -p "$out"
rows=()
IFS=, read -ra list <<<"$setups"
for i in "${!list[@]}"; do
  dds=${list[$i]} files=()
  for k in $(seq "$repeat"); do
    dir=$out/$i-$dds-$k
    echo "bench-latency: $dds run $k -> $dir" >&2
    "$root/deploy/launch.sh" --build-dir "$build_dir" --out "$dir" --clock realtime \
      --human courteous --belief courteous --learning "$learning" --dds "$dds" "${extra[@]}" \
      >"$dir.log" 2>&1 || { echo "bench-latency: run failed, see $dir.log" >&2; exit 1; }
    files+=("$(ls "$dir"/*/record.gpgrec)")
  done
  rows+=("$dds=$(IFS=,; echo "${files[*]}")")
done
"$build_dir/services/telemetry/gpgstack-latency-table" "${rows[@]}"
echo "bench-latency: runs in $out" >&2
