#!/usr/bin/env bash
# A soak run: the whole stack (deploy/launch.sh: perception replay, a planner and a
# learner per autonomous car, telemetry) in realtime mode for a given time, the
# scenario restarting from its initial state whenever it ends, the humans'
# behaviour alternating. While it runs it samples the CPU time and resident memory
# of every process from /proc and shows its progress (elapsed, cycles, deadline
# misses so far, the current end-to-end p99); at the end it writes the soak
# report (gpgstack-soak-report): latency percentiles per hop over the run and per
# minute, deadline outcomes, solve and learning times, CPU and memory with growth
# per hour after a warm-up, loss and refusal counters, SVG plots.
#
#   deploy/soak.sh --duration 1h --dds mixed
#   deploy/soak.sh --duration 120s --dds cyclonedds --scenario config/scenarios/merging.yaml
#
# Options:
#   --duration D               e.g. 120, 120s, 2m, 1h (required)
#   --dds fastdds|cyclonedds|mixed   (default: cyclonedds)
#   --scenario FILE            (default: the services' configs', config/scenarios/merging.yaml)
#   --out DIR                  (default: build/soak/<time>)
#   --sample-s S               /proc sampling period (default: 1)
#   --warmup-s W               memory growth is measured after this (default: 60, at most
#                              a third of the duration)
#   --build-dir DIR            (default: build)
#   --launch-arg=ARG           passed on to deploy/launch.sh (repeatable)
#   --realtime-priority P      SCHED_FIFO priority (1-99) of the planners, as a deployed
#                              planner runs, and of telemetry's DDS threads, which stamp
#                              arrivals; where not permitted each says so and runs with
#                              normal scheduling (default: normal scheduling)
#   --check                    exit 1 unless the soak passes #13's thresholds: no deadline
#                              miss, each planner's end-to-end p99 at most its solve p99
#                              + 2 ms, memory growth under 1 MB after the warm-up, nothing
#                              lost on the reliable topics (gpgstack-soak-report --check)
#   --report-arg=ARG           passed on to gpgstack-soak-report (repeatable)
# Bounded: perception stops after the duration (plus the episode running then); the
# script stops everything on Ctrl-C. Exit: launch.sh's when it fails; else the report
# tool's: 0, 1 when --check found a threshold exceeded (each named), 2 for an
# unreadable record; 2 for bad options.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
duration="" dds=cyclonedds scenario="" out="" sample_s=1 warmup_s="" launch_args=() report_args=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --duration) duration=$2; shift 2 ;;
    --dds) dds=$2; shift 2 ;;
    --scenario) scenario=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --sample-s) sample_s=$2; shift 2 ;;
    --warmup-s) warmup_s=$2; shift 2 ;;
    --build-dir) build_dir=$2; shift 2 ;;
    --launch-arg=*) launch_args+=("${1#--launch-arg=}"); shift ;;
    --check) report_args+=(--check); shift ;;
    --realtime-priority)
      launch_args+=("--planner-arg=--realtime-priority=$2" "--telemetry-arg=--arrival-priority=$2")
      shift 2 ;;
    --report-arg=*) report_args+=("${1#--report-arg=}"); shift ;;
    -h|--help) sed -n '2,37p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "soak: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ -n "$duration" ]] || { echo "soak: --duration is required (e.g. 120s, 2m, 1h)" >&2; exit 2; }
case $duration in
  *h) seconds=$(( ${duration%h} * 3600 )) ;;
  *m) seconds=$(( ${duration%m} * 60 )) ;;
  *s) seconds=${duration%s} ;;
  *) seconds=$duration ;;
esac
[[ "$seconds" =~ ^[0-9]+$ && $seconds -ge 10 ]] || { echo "soak: --duration $duration: at least 10 s, e.g. 120s, 2m, 1h" >&2; exit 2; }
case $dds in fastdds|cyclonedds|mixed) ;; *) echo "soak: --dds must be fastdds, cyclonedds or mixed" >&2; exit 2 ;; esac
[[ "$sample_s" =~ ^[0-9]+(\.[0-9]+)?$ ]] || { echo "soak: --sample-s $sample_s is not a number of seconds" >&2; exit 2; }
[[ -n "$warmup_s" ]] || warmup_s=$(( seconds / 3 < 60 ? seconds / 3 : 60 ))
scenario_arg=()
[[ -n "$scenario" ]] && scenario_arg=(--scenario "$scenario")
out=${out:-$build_dir/soak/$(date +%Y%m%d-%H%M%S)}
mkdir -p "$out"
rm -rf "$out/run" "$out/report" "$out/processes.csv" "$out/launch.log"  # a previous soak of this folder
report_tool=$build_dir/services/telemetry/gpgstack-soak-report
[[ -x $report_tool ]] || { echo "soak: $report_tool is not built (run deploy/build.sh)" >&2; exit 2; }

echo "soak: $seconds s on $dds -> $out" >&2
"$root/deploy/launch.sh" --build-dir "$build_dir" --out "$out/run" --clock realtime --limits realtime \
  --learning learning --human courteous --belief courteous --dds "$dds" "${scenario_arg[@]}" \
  --perception-arg=--episodes=0 --perception-arg=--duration-s="$seconds" "${launch_args[@]}" \
  >"$out/launch.log" 2>&1 &
launch=$!
# TERM, not INT: launch.sh runs in the background here, where bash ignores SIGINT.
trap 'kill -TERM "$launch" 2>/dev/null || true; wait "$launch" 2>/dev/null || true; exit 130' INT TERM
run=$out/run/courteous-courteous-learning
hz=$(getconf CLK_TCK)
echo "time_s,process,pid,cpu_s,rss_kb" >"$out/processes.csv"
start=$(date +%s.%N)
next_progress=10
while kill -0 "$launch" 2>/dev/null; do
  now=$(date +%s.%N)
  t=$(awk -v a="$now" -v b="$start" 'BEGIN{printf "%.3f", a-b}')
  if [[ -r $run/pids ]]; then
    while read -r pid name; do
      [[ -r /proc/$pid/stat ]] || continue
      # Fields after the command's closing parenthesis: utime and stime are 12th and 13th.
      cpu=$(sed 's/.*) //' "/proc/$pid/stat" 2>/dev/null | awk -v hz="$hz" '{printf "%.2f", ($12+$13)/hz}') || continue
      rss=$(awk '/^VmRSS:/{print $2}' "/proc/$pid/status" 2>/dev/null) || continue
      [[ -n "$cpu" && -n "$rss" ]] && echo "$t,$name,$pid,$cpu,$rss" >>"$out/processes.csv"
    done <"$run/pids"
  fi
  if awk -v t="$t" -v n="$next_progress" 'BEGIN{exit !(t >= n)}'; then
    # From the processes' events (service::Notifier), not their logs.
    cycles=$(grep -c '^cycle ' "$run/perception_replay.events" 2>/dev/null || true)
    misses=$(cat "$run"/planner*.events 2>/dev/null | grep -c '^plan [0-9]* [a-z-]* late$' || true)
    printf 'soak: %5.0f / %d s, %s cycles, %s deadline misses\n' \
      "$t" "$seconds" "${cycles:-0}" "${misses:-0}" >&2
    next_progress=$((next_progress + 10))
  fi
  sleep "$sample_s"
done
code=0
wait "$launch" || code=$?
tail -n 4 "$out/launch.log" >&2 || true
[[ $code == 0 ]] || { echo "soak: the launch failed (exit $code; $out/launch.log)" >&2; exit "$code"; }
"$report_tool" --record "$run/record.gpgrec" --processes "$out/processes.csv" --out "$out/report" \
  --warmup-s "$warmup_s" --title "$seconds s, $dds" \
  --scenario "${scenario:-$root/config/scenarios/merging.yaml}" "${report_args[@]}" || code=$?
echo "soak: report in $out/report/soak-report.md" >&2
exit "$code"
