#!/usr/bin/env bash
# The deadline across processes, realtime clock and limits (the courteous merging
# run): with no injected delay every cycle is solved in time; with a 300 ms delay
# injected into every fifth solve, exactly those cycles publish the shifted plan,
# the car receives them, telemetry counts exactly those, and the run ends without
# collision. The planner runs at SCHED_FIFO as deployed (the suite runs two tests
# at a time: at normal scheduling a neighbour's load made one plain solve late).
#   deadline-fallback.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -euo pipefail
src=$1 build=$2 out=$3
rm -rf "$out"
run() {  # run NAME ARGS...
  local name=$1; shift
  "$src/deploy/launch.sh" --build-dir "$build" --out "$out/$name" --clock realtime \
    --human courteous --belief courteous --learning fixed --dds mixed \
    --planner-arg=--realtime-priority=50 --telemetry-arg=--arrival-priority=50 "$@" >"$out-$name.log" 2>&1 \
    || { echo "launch failed:"; cat "$out-$name.log"; exit 1; }
}
figure() {  # figure RUN COUNTER: the planner's counter in its summary file (services/README.md)
  awk -v k="$2:" '$1 == k { print $2 }' "$1/planner.summary.yaml"
}
mkdir -p "$out"
run plain
run injected --planner-arg=--inject-solve-delay-ms=300 --planner-arg=--inject-every=5
status=0
check() {  # check WHAT ACTUAL EXPECTED
  if [[ "$2" == "$3" ]]; then echo "ok: $1 = $2"; else echo "FAIL: $1 = $2, expected $3"; status=1; fi
}
plain=$out/plain/courteous-courteous-fixed
injected=$out/injected/courteous-courteous-fixed
check "plain: solved" "$(figure "$plain" plans_solved)" 55
check "plain: shifted" "$(figure "$plain" plans_shifted)" 0
check "plain: deadline misses" "$(figure "$plain" deadline_misses)" 0
check "injected: injected delays" "$(figure "$injected" injected_delays)" 11
check "injected: shifted" "$(figure "$injected" plans_shifted)" 11
check "injected: deadline misses" "$(figure "$injected" deadline_misses)" 11
check "injected: late" "$(figure "$injected" plans_late)" 0
check "injected: car received shifted plans" \
  "$(grep plans_received_fallback "$injected/result.yaml" | awk '{print $2}')" 11
# Every missed cycle's input came from a fallback: the planner's shifted plan as
# published, or, when that plan reached the car a hair after its tick (the planner
# publishes at the deadline, 10 ms before it; once under the full suite's load),
# the car's own shift of the plan it holds: the same input.
result() { awk -v k="$1:" '$1 == k { print $2 }' "$injected/result.yaml"; }
echo "injected: of the missed cycles, $(result applied_from_fallback_plan) applied the planner's shifted plan, $(result applied_from_shifted_plan) the car's own shift"
check "injected: the car applied a fallback in every missed cycle (the planner's shifted plan or its own shift)" \
  "$(( $(result applied_from_fallback_plan) + $(result applied_from_shifted_plan) ))" 11
telemetry() {  # telemetry RUN KEY: red's plan count KEY in telemetry's report
  grep -E '^  red: \{solved:' "$1/report/latency.yaml" | sed -E "s/.*[{ ]$2: ([0-9]+).*/\1/"
}
check "plain: telemetry counts solved" "$(telemetry "$plain" solved)" 55
check "plain: telemetry counts shifted" "$(telemetry "$plain" shifted)" 0
check "plain: telemetry counts late" "$(telemetry "$plain" late)" 0
check "injected: telemetry counts solved" "$(telemetry "$injected" solved)" 44
check "injected: telemetry counts shifted" "$(telemetry "$injected" shifted)" 11
check "injected: telemetry counts late" "$(telemetry "$injected" late)" 0
check "injected: telemetry relays the planner's misses" \
  "$(grep -E '^    deadline_misses:' "$injected/report/latency.yaml" | awk '{print $2}')" 11
violation=$(grep max_violation "$injected/result.yaml" | awk '{print $2}')
if awk "BEGIN{exit !($violation < 1e-2)}"; then echo "ok: no collision (violation $violation)";
else echo "FAIL: violation $violation"; status=1; fi
exit $status
