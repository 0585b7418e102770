#!/usr/bin/env bash
# The scale soak: the same game with 1, 2 and 4 autonomous cars, each car a planner
# and a learner process of its own (config/scenarios/queue/queue-5.yaml,
# queue-5-2-autonomous.yaml, queue-5-4-autonomous.yaml: 5 players, product-form
# collisions), one deploy/soak.sh run each, in turn, then one table of what the
# extra cars cost: deadline outcomes, end-to-end latency and its middleware share,
# solve times, CPU and memory of every process. The game has the same players and
# constraints in every run; what differs is who is human: with fewer autonomous
# cars more players are human drivers, whose behaviour alternates between
# episodes (courteous, stubborn) and is learned, and the stubborn episodes are the
# hard solves. So compare the middleware's share (end to end minus the solve), the
# CPU and the memory per car, not the solve times.
#
#   deploy/soak-scale.sh --duration 2m --dds cyclonedds --realtime-priority 50
#
# Options: --duration D (required), --dds V (default cyclonedds), --out DIR (default
# build/soak-scale/<time>), --build-dir DIR, --realtime-priority P, --cars "1 2 4"
# (which runs). Each run's folder is OUT/cars-N (soak.sh's report in report/); the
# table is printed and written to OUT/scale.md. Bounded: D per run plus the report.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
duration="" dds=cyclonedds out="" build_dir=${BUILD_DIR:-$root/build} priority="" cars="1 2 4"
while [[ $# -gt 0 ]]; do
  case $1 in
    --duration) duration=$2; shift 2 ;;
    --dds) dds=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --build-dir) build_dir=$2; shift 2 ;;
    --realtime-priority) priority=$2; shift 2 ;;
    --cars) cars=$2; shift 2 ;;
    *) echo "soak-scale: unknown option $1" >&2; exit 2 ;;
  esac
done
[[ -n "$duration" ]] || { echo "soak-scale: --duration is required (e.g. 2m)" >&2; exit 2; }
out=${out:-$build_dir/soak-scale/$(date +%Y%m%d-%H%M%S)}
mkdir -p "$out"
scene_of() {
  case $1 in
    1) echo "$root/config/scenarios/queue/queue-5.yaml" ;;
    2 | 4) echo "$root/config/scenarios/queue/queue-5-$1-autonomous.yaml" ;;
    *) echo "soak-scale: --cars: 1, 2 or 4, not '$1'" >&2; exit 2 ;;
  esac
}
for n in $cars; do scene_of "$n" >/dev/null; done
priority_arg=()
[[ -n "$priority" ]] && priority_arg=(--realtime-priority "$priority")
for n in $cars; do
  echo "soak-scale: $n autonomous car(s), $duration on $dds" >&2
  "$root/deploy/soak.sh" --duration "$duration" --dds "$dds" --scenario "$(scene_of "$n")" \
    --out "$out/cars-$n" --build-dir "$build_dir" "${priority_arg[@]}" || true
done

# figure FILE KEY: a flat YAML value (soak-figures.yaml).
figure() { awk -v k="$2:" '$1 == k { print $2 }' "$1"; }
# worst REPORT HOP COLUMN: the largest value of a column (5: p50 ... ) over the
# hop's rows (one per planner) of the whole-run latency table.
worst() { awk -F'|' -v h="$2" -v c="$3" '{ gsub(/ /, "", $2) } $2 == h { v = $(c) + 0; if (v > m) m = v } END { printf "%.2f", m }' "$1"; }
# processes REPORT: "count cpu_sum_mean_% planner_cpu_mean_% learner_cpu_mean_% rss_sum_MB"
processes() {
  awk -F'|' '/^## Processes/ { p = 1; next } /^## / { p = 0 } p && /^\| [a-z]/ && !/^\| process/ {
      gsub(/ /, "", $2); n++; cpu += $3; rss += $6
      if ($2 ~ /^planner/) { pc += $3; pn++ } if ($2 ~ /^learner/) { lc += $3; ln++ }
    } END { printf "%d %.1f %.1f %.1f %.1f", n, cpu, pn ? pc / pn : 0, ln ? lc / ln : 0, rss }' "$1"
}
{
  echo "# Scale soak: $duration per run, $dds$([[ -n "$priority" ]] && echo ", planners at SCHED_FIFO $priority")"
  echo
  echo "The queue-5 scene (5 players) with 1, 2 and 4 of them autonomous cars, each a planner and a learner process; the other players are human drivers, courteous and stubborn in turn, learned. Cycles: world states; solved ... late: plans of all planners. Latencies are the worst planner's [ms]; CPU is the mean over the run, % of one core, all processes summed; RSS at the end, all processes summed."
  echo
  echo "| cars | processes | cycles | solved | shifted | safe stop | late | misses | e2e p50 | e2e p99 | solve p99 | e2e − solve p99 | CPU all % | CPU per planner % | CPU per learner % | RSS all MB |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
  for n in $cars; do
    f=$out/cars-$n/report/soak-figures.yaml r=$out/cars-$n/report/soak-report.md
    if [[ ! -r $f || ! -r $r ]]; then echo "| $n | the run failed: $out/cars-$n/launch.log |"; continue; fi
    read -r procs cpu pcpu lcpu rss <<<"$(processes "$r")"
    echo "| $n | $procs | $(figure "$f" world_states) | $(figure "$f" solved) | $(figure "$f" shifted) | $(figure "$f" safe_stops) | $(figure "$f" late) | $(figure "$f" deadline_misses) | $(worst "$r" world_state_to_plan 5) | $(worst "$r" world_state_to_plan 7) | $(worst "$r" solve 6) | $(worst "$r" "endtoendminussolve(eachsolvedplan)" 6) | $cpu | $pcpu | $lcpu | $rss |"
  done
} | tee "$out/scale.md"
echo "soak-scale: $out/scale.md" >&2
