#!/usr/bin/env bash
# The planner stopped (SIGSTOP) for longer than a horizon during a realtime run
# (stubborn/stubborn merging run, 55 steps: the car merges behind the human, so
# nobody follows it when it brakes): the car goes on with the last plan it received,
# stage by stage (the plan shifted, as a vehicle controller holds its trajectory),
# then brakes (safe stop) once that plan is the scenario's fallback_stages (5) old,
# the contingency every plan was checked for; when the planner is
# continued (SIGCONT) its plans are applied again, and the run ends without a
# collision. Runs in a private network namespace.
#   planner-stopped.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -euo pipefail
src=$1 build=$2 out=$3
if [[ "${GPGSTACK_PRIVATE_NETNS:-}" != 1 ]]; then
  exec "$src/tests/netns/run-in-private-netns.sh" "$0" "$@"
fi
rm -rf "$out"
mkdir -p "$out"
"$src/deploy/launch.sh" --build-dir "$build" --out "$out/run" --clock realtime \
  --human stubborn --belief stubborn --learning fixed --dds cyclonedds >"$out/launch.log" 2>&1 &
launch=$!
trap 'kill -CONT $(pgrep -P "$launch" 2>/dev/null) 2>/dev/null || true; kill "$launch" 2>/dev/null || true; wait 2>/dev/null || true' EXIT
run=$out/run/stubborn-stubborn-fixed
status=0
fail() { echo "FAIL: $*"; status=1; }

# Wait for cycle 10 of the run, then stop the planner for 4 s (20 cycles of 0.2 s,
# longer than the 15-step horizon).
# (perception's events: service::Notifier's "cycle N" lines.)
for _ in $(seq 300); do
  grep -qx "cycle 10" "$run/perception_replay.events" 2>/dev/null && break
  sleep 0.1
done
grep -qx "cycle 10" "$run/perception_replay.events" || { echo "FAIL: the run did not reach cycle 10"; cat "$out/launch.log"; exit 1; }
planner=$(pgrep -P "$launch" -f gpgstack-planner)
kill -STOP "$planner"
echo "planner $planner stopped after cycle $(grep -c '^cycle ' "$run/perception_replay.events")"
sleep 4
kill -CONT "$planner"
echo "planner continued"
wait "$launch" || fail "launch failed: $(tail -3 "$out/launch.log")"

figure() { grep "^$1:" "$run/result.yaml" | awk '{print $2}'; }
shifted=$(figure applied_from_shifted_plan) stops=$(figure applied_safe_stop) plan=$(figure applied_from_plan)
echo "inputs applied: $plan from plans, $shifted from the last plan shifted, $stops safe stops"
# The last plan before the stop covers 4 more cycles (5 stages, the first applied
# fresh), then the car brakes for the rest of the 20 cycles.
[[ $shifted -ge 4 ]] && echo "ok: the car followed its last plan, shifted, for $shifted cycles" \
  || fail "only $shifted inputs from the shifted plan (expected at least 4)"
[[ $stops -ge 10 ]] && echo "ok: then it braked ($stops safe-stop inputs)" \
  || fail "$stops safe-stop inputs (expected at least 10)"
[[ $((plan + shifted + stops)) -eq 55 ]] && echo "ok: every one of the 55 steps applied an input" \
  || fail "inputs applied: $((plan + shifted + stops)), expected 55"
[[ $plan -ge 25 ]] && echo "ok: plans were applied again after the planner continued ($plan in all)" \
  || fail "only $plan inputs from fresh plans"
solved=$(awk '$1 == "plans_solved:" { print $2 }' "$run/planner.summary.yaml")
[[ $solved -ge 30 ]] && echo "ok: the continued planner solved again ($solved solved plans in all)" \
  || fail "the planner solved only $solved plans"
violation=$(figure max_violation)
if awk "BEGIN{exit !($violation < 1e-2)}"; then echo "ok: no collision (violation $violation)";
else fail "violation $violation"; fi
exit $status
