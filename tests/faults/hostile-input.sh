#!/usr/bin/env bash
# Bad input against the running stack: during a realtime run (merging, exact
# collision model, learning, mixed vendors: perception and learner on Cyclone DDS,
# planner and telemetry on Fast DDS), gpgstack-hostile-peer joins the domain and
# writes, each case twice:
#   edge      with the vendor's own API, past gpgstack's validation: NaN and
#             infinite values, 65 vehicles, length fields claiming 10 million and
#             1 million vehicles, overlong strings, too many figures, on every topic;
#   semantic  well-formed messages that are not the scene's: on red's plan topic a
#             plan naming another vehicle, on its estimates topic estimates of
#             another learner, about no vehicle, with a weight of 1e9 or stamped 1 h
#             ahead; the car's shared parameters out of bounds, from another
#             vehicle, 1 h ahead, expired;
# then checks, from each service's own counters (its telemetry figures in the
# record), that every reader refused every case with the counter of its reason,
# that no process died or restarted, that no deadline was missed and that each
# process's resident memory grew by less than 32 MB across the attack. Then the
# forged-but-valid classes (tests/faults/hostile_peer.cpp, `forged`): right after
# each real plan of red a forged in-bounds one for the same cycle, plans with cycle
# 10^12 and a = 1e300, and right after each real world state a copy with the same
# cycle and stamp and another vehicle moved; last, world states that are not the
# scene's (a vehicle it does not have, the wrong size, stamped 1 h ahead and
# behind). Every reader accepts one writer per car and topic
# (transport::WriterTrust): each of these is refused as foreign and counted by
# every reader, perception counts a second source and goes on, the car's applied
# inputs never show the forged one, and it keeps the margin. Malformed config files
# and corrupted records given to the programs end with a clear error naming what
# is wrong. Bounded: perception runs at most 30 s.
#   hostile-input.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -euo pipefail
src=$1 build=$2 out=$3
if [[ "${GPGSTACK_PRIVATE_NETNS:-}" != 1 ]]; then
  exec "$src/tests/netns/run-in-private-netns.sh" "$0" "$@"
fi
rm -rf "$out"
mkdir -p "$out"
scene=$src/config/scenarios/merging.exact.yaml
peer=$build/tests/faults/gpgstack-hostile-peer
record_tool=$build/libs/records/gpgstack-record
"$src/deploy/launch.sh" --build-dir "$build" --out "$out/run" --clock realtime --limits realtime \
  --human courteous --belief courteous --learning learning --dds mixed --scenario "$scene" \
  --restart-after 1000 --perception-arg=--episodes=0 --perception-arg=--duration-s=30 \
  >"$out/launch.log" 2>&1 &
launch=$!
trap 'kill "$launch" 2>/dev/null || true; wait 2>/dev/null || true' EXIT
run=$out/run/courteous-courteous-learning
# shellcheck source=verdicts.sh
. "$(dirname "$0")/verdicts.sh"
services=(perception_replay planner learner telemetry)

for _ in $(seq 300); do
  grep -qx "cycle 5" "$run/perception_replay.events" 2>/dev/null && break
  sleep 0.1
done
grep -qx "cycle 5" "$run/perception_replay.events" 2>/dev/null || { echo "FAIL: the run did not reach cycle 5"; cat "$out/launch.log"; exit 1; }

# rss_kb NAME: the process's resident memory now (VmRSS), kB.
rss_kb() { awk '/^VmRSS:/ { print $2 }' "/proc/$(pid_of "$1")/status"; }
declare -A rss_before=()
for s in "${services[@]}"; do rss_before[$s]=$(rss_kb "$s"); done

"$peer" --scenario "$scene" --car red --cases edge,semantic >"$out/peer.log" 2>&1 \
  || { fail "the hostile peer failed: $(tail -3 "$out/peer.log")"; }
cat "$out/peer.log"
sleep 2  # every service reports its figures at least once a second

# 10 000 telemetry service names; telemetry's memory before and after them.
telemetry_before=$(rss_kb telemetry)
"$peer" --scenario "$scene" --car red --cases services >"$out/peer-services.log" 2>&1 \
  || fail "the hostile peer (service names) failed: $(tail -3 "$out/peer-services.log")"
cat "$out/peer-services.log"
sleep 1
telemetry_grown=$(( $(rss_kb telemetry) - telemetry_before ))
[[ $telemetry_grown -lt 8192 ]] && ok "telemetry's resident memory grew by $telemetry_grown kB across 10 000 service names (bound: 64 services x 256 figures, about 2 MB)" \
  || fail "telemetry's resident memory grew by $telemetry_grown kB across 10 000 service names (limit 8 MB)"

# The forged-but-valid classes, then world states of a second source.
"$peer" --scenario "$scene" --car red --cases forged --repeat 10 --gap-ms 1 >"$out/peer-forged.log" 2>&1 \
  || fail "the hostile peer (forged) failed: $(tail -3 "$out/peer-forged.log")"
cat "$out/peer-forged.log"
"$peer" --scenario "$scene" --car red --cases world --repeat 1 >"$out/peer-world.log" 2>&1 \
  || fail "the hostile peer (world states) failed: $(tail -3 "$out/peer-world.log")"
cat "$out/peer-world.log"
sleep 2
# The planner's solve figures are read up to here, and within the first episode:
# the run goes on into one with the stubborn human, where the plan check refuses
# plans that would leave red no room to stop behind the white car (issue 23's
# braking tail, not the attack).
attack_end_ns=$(date +%s%N)

for s in "${services[@]}"; do
  pid=$(pid_of "$s")
  if [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; then
    grown=$(( $(rss_kb "$s") - rss_before[$s] ))
    [[ $grown -lt 32768 ]] && ok "$s alive; its resident memory grew by $grown kB across the attack" \
      || fail "$s: its resident memory grew by $grown kB across the attack (limit 32 MB)"
  else
    fail "$s died during the attack"
  fi
done
kill -0 "$launch" 2>/dev/null && ok "the run goes on" || fail "the run stopped during the attack: $(tail -3 "$out/launch.log")"
[[ ! -s "$run/restarts" ]] && ok "no process died or was restarted" || fail "processes were restarted: $(cat "$run/restarts")"

# Perception ends its 30 s by itself and writes its result.
for _ in $(seq 300); do [[ -s "$run/result.yaml" ]] && break; sleep 0.1; done
sleep 1
kill -TERM "$launch" 2>/dev/null || true
wait "$launch" || true
trap - EXIT

# sent CASE: how many of CASE the peer wrote.
sent() { awk -v c="$1" '$1 == "sent" && $2 == c { n = $4 } END { print n + 0 }' "$out/peer.log" "$out/peer-services.log" "$out/peer-forged.log" "$out/peer-world.log"; }
sum_sent() { local n=0 c; for c in "$@"; do n=$((n + $(sent "$c") + 0)); done; echo $n; }
"$record_tool" dump "$run/record.gpgrec" --format figures >"$out/figures.csv"
# figure SERVICE NAME [UNTIL_NS]: the service's last value of the figure (up to
# the stamp UNTIL_NS). Telemetry reports its own figures every few seconds and
# when it stops.
figure() {
  awk -F, -v s="$1" -v n="$2" -v t="${3:-0}" '(t == 0 || $1 < t) && $2 == s && $4 == n { v = $5 } END { print v + 0 }' "$out/figures.csv"
}
expect() {  # expect SERVICE FIGURE EXPECTED WHAT
  local got
  got=$(figure "$1" "$2")
  [[ $got == "$3" ]] && ok "$1 $2 = $got: $4" || fail "$1 $2 = $got, expected $3: $4"
}

world_edge=$(sum_sent world_nan_px world_inf_speed world_65_vehicles world_claims_10M_vehicles world_claims_1M_vehicles_in_1MB)
for s in planner/red telemetry; do
  expect "$s" rejected/gpgstack/world_state "$world_edge" "malformed world states, refused at the edge (Fast DDS)"
done
# Cyclone DDS drops a sample larger than MaxSampleSize at its first fragment,
# before allocating; from a best-effort writer (world states) it says nothing
# (0.10's drop_oversize logs only when the gap it pushes is valuable, i.e. for a
# reliable writer), so those are dropped uncounted.
cyclone_counted=$((world_edge - $(sent world_claims_1M_vehicles_in_1MB)))
for s in perception_replay learner/red; do
  expect "$s" rejected/gpgstack/world_state "$cyclone_counted" \
    "malformed world states, refused at the edge (Cyclone DDS; the 1 MB ones dropped uncounted)"
done
telemetry_edge=$(sum_sent telemetry_40_char_service telemetry_65_figures)
expect telemetry rejected/gpgstack/telemetry "$telemetry_edge" "malformed telemetry"
plan_edge=$(sum_sent plan_nan_input plan_short_inputs)
for s in perception_replay telemetry; do
  expect "$s" rejected/gpgstack/plan/red "$plan_edge" "malformed plans"
done
estimates_edge=$(sum_sent estimates_nan_parameter)
for s in planner/red telemetry; do
  expect "$s" rejected/gpgstack/parameter_estimates/red "$estimates_edge" "malformed estimates"
done
params_edge=$(sum_sent parameters_nan_length)
expect telemetry rejected/gpgstack/vehicle_parameters/red "$params_edge" "malformed shared parameters"
expect learner/red rejected/vehicle_parameters/own "$params_edge" "malformed shared parameters"
expect perception_replay plans_wrong_sender "$(sent plan_of_another_vehicle)" "plans naming another vehicle on red's plan topic"
expect planner/red estimates_wrong_sender "$(sent estimates_of_another_estimator)" "estimates of another learner on red's estimates topic"
# Estimates in the name of red's own learner come from another writer: refused as
# foreign before what they say is read.
for s in planner/red telemetry; do
  expect "$s" foreign/gpgstack/parameter_estimates/red \
    "$(sum_sent estimates_of_unknown_vehicle estimates_weight_1e9 estimates_stamped_1h_ahead)" \
    "estimates in red's learner's name from another writer (about no vehicle, a weight of 1e9, 1 h ahead)"
done
expect planner/red estimates_refused 0 "no foreign estimate reached the planner's checks"
# Values in red's name on its topic from another writer than red's planner:
# refused as foreign; another vehicle's id is its own key, refused by the table.
expect learner/red shared_refused_foreign_writer \
  "$(sum_sent parameters_cost_weight_1e9 parameters_stamped_1h_ahead parameters_expired)" \
  "red's shared parameters from another writer (out of bounds, 1 h ahead, expired)"
expect learner/red shared_refused_wrong_sender "$(sent parameters_of_another_vehicle)" "another vehicle's id on the car's topic"
for reason in out_of_bounds future_stamp expired old_version implausible_version; do
  expect learner/red "shared_refused_$reason" 0 "no foreign value reached the table's $reason check"
done
overflowed=$(figure telemetry overflow_services)
[[ $overflowed -ge 9000 ]] && ok "telemetry kept a bounded number of services and counted $overflowed more (of $(sent telemetry_service_names) names sent)" \
  || fail "telemetry counted only $overflowed services over its bound (of $(sent telemetry_service_names) names sent)"
expect planner/red deadline_misses 0 "no deadline missed"
expect planner/red plans_late 0 "no plan late"
# Solves under attack: up to the attack's end, or the second episode's start if
# that came first.
episode2_ns=$(awk -F, '$2 == "perception_replay" && $4 == "episodes" && $5 >= 2 { print $1; exit }' "$out/figures.csv")
window_ns=$attack_end_ns
[[ -n $episode2_ns && $episode2_ns -lt $window_ns ]] && window_ns=$episode2_ns
solved=$(figure planner/red plans_solved "$window_ns") cycles=$(figure planner/red cycles "$window_ns")
[[ $cycles -ge 30 && $solved -ge $((cycles - 2)) ]] && ok "the planner solved $solved of $cycles cycles under attack (first episode)" \
  || fail "the planner solved $solved of $cycles cycles under attack (first episode)"

# The forged plans and world states: refused as foreign by every reader, counted.
forged_plans=$(sum_sent plan_forged_in_bounds plan_cycle_1e12 plan_input_1e300)
[[ $(sent plan_forged_in_bounds) -ge 8 ]] && ok "the peer forged $(sent plan_forged_in_bounds) plans, each right after a real one" \
  || fail "the peer forged only $(sent plan_forged_in_bounds) plans"
for s in perception_replay telemetry; do
  expect "$s" foreign/gpgstack/plan/red "$forged_plans" "forged plans for red from another writer (in bounds, cycle 10^12, a = 1e300)"
done
world_sent=$(sum_sent world_modified_copy world_of_unknown_vehicle world_wrong_length world_stamped_1h_ahead world_stamped_1h_behind)
for s in planner/red learner/red telemetry perception_replay; do
  expect "$s" foreign/gpgstack/world_state "$world_sent" "world states of a second source (modified copies, not the scene's)"
done
# (What perception and the planner told their operators, for the reader; the
# verdicts are the counters above.)
echo "perception's log: $(grep -m1 -o "a second source publishes world states[^;]*" "$run/perception_replay.log" || echo nothing)"
echo "the planner's log: $(grep -m1 -o "refused a sample from a foreign writer.*" "$run/planner.log" | cut -c1-160 || echo nothing)"
# The car's trajectory: no applied input is the forged one, the margin is kept.
"$record_tool" dump "$run/record.gpgrec" --topic world_state --format csv >"$out/world.csv"
forged_applied=$(awk -F, 'NR > 1 && $3 == 0 && ($9 - 1.234567)^2 < 1e-12 && ($10 - 0.0123457)^2 < 1e-12' "$out/world.csv" | wc -l)
red_steps=$(awk -F, 'NR > 1 && $3 == 0' "$out/world.csv" | wc -l)
[[ $forged_applied -eq 0 && $red_steps -gt 50 ]] && ok "red applied no forged input in $red_steps steps" \
  || fail "red applied the forged input in $forged_applied of $red_steps steps"
min_distance=$(awk '/^min_distance:/ { print $2 }' "$run/result.yaml")
awk -v d="$min_distance" 'BEGIN { exit !(d >= 0.28) }' && ok "smallest distance $min_distance m (margin 0.3 m)" \
  || fail "smallest distance $min_distance m, below the margin"
# Every process stopped cleanly: its last event is "stopped" (service::Notifier),
# and the launcher restarted none.
for s in planner learner telemetry perception_replay; do
  [[ $(tail -n 1 "$run/$s.events" 2>/dev/null) == stopped ]] && ok "$s stopped cleanly" \
    || fail "$s did not stop cleanly (its last event: '$(tail -n 1 "$run/$s.events" 2>/dev/null)')"
done
[[ ! -s $run/restarts ]] || fail "processes were restarted: $(cat "$run/restarts")"

# Bad files given to the programs: a clear error naming what is wrong, no crash.
printf 'name: broken\ngame:\n  ts: [0.2\n' >"$out/malformed.yaml"
head -c 300 "$run/record.gpgrec" >"$out/cut.gpgrec"
{ head -c 200 "$run/record.gpgrec"; head -c 400 /dev/zero | tr '\0' '\377'; } >"$out/corrupt.gpgrec"
file_case() {  # file_case WHAT EXPECTED_TEXT CMD...
  local what=$1 expected=$2 code=0
  shift 2
  "$@" >"$out/file-case.out" 2>&1 || code=$?
  if [[ $code -ge 1 && $code -lt 128 ]] && grep -q "$expected" "$out/file-case.out"; then
    ok "$what: exit $code, $(grep -m1 "$expected" "$out/file-case.out" | cut -c1-140)"
  else
    fail "$what: exit $code, $(head -c 300 "$out/file-case.out")"
  fi
}
printf 'dds:\n  vendor: cyclonedds\nnetwork:\n  interfaces: [8.8.8.8]\n' >"$out/public-interface.yaml"
printf 'dds:\n  vendor: cyclonedds\n  domian_id: 3\n' >"$out/typo.yaml"
sed 's/^\( *horizon:\).*/\1 1000000000/' "$scene" >"$out/huge-horizon.yaml"
printf 'cost_weight: [0, 1e300]\n' >"$out/bounds.yaml"
file_case "a malformed scenario to the planner" "malformed.yaml" \
  "$build/services/planner/gpgstack-planner" --scenario "$out/malformed.yaml"
file_case "a scenario with a horizon of 10^9 steps" "horizon" \
  "$build/services/planner/gpgstack-planner" --scenario "$out/huge-horizon.yaml"
file_case "a DDS config on a public interface" "8.8.8.8" \
  "$build/services/planner/gpgstack-planner" --scenario "$scene" --dds-config "$out/public-interface.yaml"
file_case "a DDS config with a misspelt key" "domian_id" \
  "$build/services/planner/gpgstack-planner" --scenario "$scene" --dds-config "$out/typo.yaml"
file_case "parameter bounds of 1e300" "cost_weight" \
  "$build/services/planner/gpgstack-planner" --scenario "$scene" --parameter-bounds "$out/bounds.yaml"
file_case "a record cut after 300 bytes" "cut.gpgrec" "$record_tool" dump "$out/cut.gpgrec"
file_case "a record with a corrupted tail" "corrupt.gpgrec" "$record_tool" dump "$out/corrupt.gpgrec"
exit $status
