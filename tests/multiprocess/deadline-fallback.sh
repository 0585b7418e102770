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
figure() {  # figure FILE WORD: the number before WORD in the planner's last line
  grep "stopped after" "$1" | sed -E "s/.* ([0-9]+) $2.*/\1/"
}
mkdir -p "$out"
run plain
run injected --planner-arg=--inject-solve-delay=300ms --planner-arg=--every=5
status=0
check() {  # check WHAT ACTUAL EXPECTED
  if [[ "$2" == "$3" ]]; then echo "ok: $1 = $2"; else echo "FAIL: $1 = $2, expected $3"; status=1; fi
}
plain=$out/plain/courteous-courteous-fixed
injected=$out/injected/courteous-courteous-fixed
check "plain: solved" "$(figure "$plain/planner.log" solved)" 55
check "plain: shifted" "$(figure "$plain/planner.log" shifted)" 0
check "plain: deadline misses" "$(figure "$plain/planner.log" 'deadline misses')" 0
check "injected: injected delays" "$(figure "$injected/planner.log" 'injected delays')" 11
check "injected: shifted" "$(figure "$injected/planner.log" shifted)" 11
check "injected: deadline misses" "$(figure "$injected/planner.log" 'deadline misses')" 11
check "injected: late" "$(figure "$injected/planner.log" late)" 0
check "injected: car received shifted plans" \
  "$(grep plans_received_fallback "$injected/result.yaml" | awk '{print $2}')" 11
check "injected: the car applied the shifted plans (inputs from the planner's fallbacks)" \
  "$(grep applied_from_fallback_plan "$injected/result.yaml" | awk '{print $2}')" 11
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
