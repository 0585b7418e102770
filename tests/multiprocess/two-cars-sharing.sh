#!/usr/bin/env bash
# Two autonomous cars (config/scenarios/merging-two-autonomous.yaml) across the
# services, one planner per car, lockstep and deterministic:
#   1. with vehicle-to-vehicle sharing both planners solve one game: their
#      predictions of every vehicle agree to 1e-6 in every cycle, with each car's
#      processes on its own vendor (red Cyclone DDS, yellow Fast DDS), and again
#      with DDS Security (a fresh fleet, every process with its identity);
#   2. a change of yellow's own parameters at cycle 5 reaches red's planner within
#      one cycle (red solves with the new version at cycle 5 or 6);
#   3. without sharing, each car believing the other 'assertive' and learning it,
#      the two planners' predictions disagree by more than 0.1;
#   4. --secure with a Fast DDS car is refused before anything starts (the secure
#      domain runs one vendor);
#   5. a compromised car under DDS Security: the secure run again while
#      gpgstack-hostile-peer (`compromised`) holds yellow's fleet identity and
#      turns it against red. The permissions refuse its writers of red's plan,
#      estimates and parameter topics and of world states at creation; on
#      yellow's own topics it sends plans in red's name (right after each of red's
#      plans, for its cycle and the next), estimates and shared parameters in red's
#      name. Each is refused as from the wrong sender and counted, and every
#      vehicle's trajectory is the unattacked secure run's, exactly (lockstep,
#      deterministic).
#
#   tests/multiprocess/two-cars-sharing.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -euo pipefail
src=$1 build=$2 out=$3
# One private network namespace for the whole test: the hostile peer of part 5
# must share the stack's (each launch would otherwise make its own).
. "$src/tests/netns/only-loopback.sh"
only_loopback || exec "$src/tests/netns/run-in-private-netns.sh" "$0" "$@"
rm -rf "$out"
mkdir -p "$out"
scene=$src/config/scenarios/merging-two-autonomous.yaml
record=$build/libs/records/gpgstack-record
fail() { echo "two-cars-sharing: FAILED: $*" >&2; exit 1; }
launch() {  # launch NAME ARGS...: one run of 12 steps into $out/NAME
  local name=$1; shift
  "$src/deploy/launch.sh" --build-dir "$build" --scenario "$scene" --human courteous \
    --belief courteous --steps 12 --out "$out/$name" "$@" >"$out/$name.log" 2>&1 \
    || { tail -n 20 "$out/$name.log" >&2; fail "the launch of run '$name' failed"; }
}

launch shared --learning fixed --car-dds yellow=fastdds
run=$out/shared/courteous-courteous-fixed
"$record" agreement "$run/record.gpgrec" --max-difference 1e-6 | tee "$out/shared-agreement.txt" \
  || fail "with sharing, the planners' predictions differ by more than 1e-6"
# The processes' events (service::Notifier, services/README.md), never their logs.
grep -qE "^shared in-use yellow 1 " "$run/planner-red.events" \
  || fail "red's planner never solved with yellow's shared parameters"
grep -qx "participant fastdds open" "$run/planner-yellow.events" || fail "yellow's planner did not run on Fast DDS"
echo "two-cars-sharing: ok: with sharing both planners predict the same trajectories (to 1e-6), the cars on two vendors"

launch secure --learning fixed --secure --steps 40
run=$out/secure/courteous-courteous-fixed
"$record" agreement "$run/record.gpgrec" --max-difference 1e-6 >/dev/null \
  || fail "with sharing under DDS Security, the planners' predictions differ by more than 1e-6"
grep -qx "participant cyclonedds secure red" "$run/planner-red.events" || fail "red's planner was not secure"
grep -qx "participant cyclonedds secure perception" "$run/perception_replay.events" || fail "perception was not secure"
echo "two-cars-sharing: ok: the same under DDS Security (every process with its fleet identity)"

# 5. The compromised car. The peer joins once both planners are up, before
# perception starts its run.
attacked=$out/secure-attacked
launch secure-attacked --learning fixed --secure --steps 40 &
launched=$!
run=$attacked/courteous-courteous-fixed
for _ in $(seq 400); do
  [[ $(cat "$run"/planner-*.events 2>/dev/null | grep -c "^matched writer gpgstack/plan/") -ge 2 ]] && break
  sleep 0.05
done
"$build/tests/faults/gpgstack-hostile-peer" --scenario "$scene" --car red --cases compromised \
  --dds cyclonedds --dds-config "$src/config/dds/secure-vehicle.yaml" --dds-fleet "$attacked/fleet" \
  --dds-identity yellow --repeat 5 --gap-ms 1 >"$out/secure-attacked-peer.log" 2>&1 &
peer=$!
wait "$launched" || fail "the attacked secure run failed"
wait "$peer" || fail "the hostile peer failed: $(tail -n 3 "$out/secure-attacked-peer.log")"
cat "$out/secure-attacked-peer.log"
for w in plan_on_its_topic estimates_on_its_topic parameters_on_its_topic world_state; do
  grep -q "^writer $w .* refused" "$out/secure-attacked-peer.log" \
    || fail "yellow's identity was not refused a writer for $w: $(grep "^writer $w" "$out/secure-attacked-peer.log")"
done
sent() { awk -v c="$1" '$1 == "sent" && $2 == c { n = $4 } END { print n + 0 }' "$out/secure-attacked-peer.log"; }
for c in plan_in_its_name plan_in_its_name_next_cycle estimates_in_its_name parameters_in_its_name; do
  [[ $(sent "$c") -ge 3 ]] || fail "the peer sent only $(sent "$c") of $c"
done
"$record" dump "$run/record.gpgrec" --format figures >"$out/secure-attacked-figures.csv"
figure() {  # figure SERVICE NAME: its last value
  awk -F, -v s="$1" -v n="$2" '$2 == s && $4 == n { v = $5 } END { print v + 0 }' "$out/secure-attacked-figures.csv"
}
expect() {  # expect SERVICE FIGURE EXPECTED WHAT
  local got
  got=$(figure "$1" "$2")
  [[ $got == "$3" ]] || fail "$1 $2 = $got, expected $3: $4"
  echo "two-cars-sharing: ok: $1 $2 = $got: $4"
}
expect perception_replay plans_wrong_sender $(( $(sent plan_in_its_name) + $(sent plan_in_its_name_next_cycle) )) \
  "plans in red's name on yellow's topic"
expect planner/yellow estimates_wrong_sender "$(sent estimates_in_its_name)" "estimates in red's name on yellow's topic"
expect planner/red shared_refused_wrong_sender "$(sent parameters_in_its_name)" "shared parameters in red's name on yellow's topic"
# The trajectory: every vehicle's state in every cycle, as without the attacker.
trajectory() {  # trajectory RUN_DIR: cycle, vehicle, state and input, without stamps
  "$record" dump "$1/world.gpgrec" --topic world_state --format csv | cut -d, -f1,3-
}
trajectory "$out/secure/courteous-courteous-fixed" >"$out/secure-trajectory.csv"
trajectory "$run" >"$out/secure-attacked-trajectory.csv"
[[ $(wc -l <"$out/secure-trajectory.csv") -gt 40 ]] || fail "the secure run recorded no trajectory"
diff "$out/secure-trajectory.csv" "$out/secure-attacked-trajectory.csv" >"$out/secure-attacked-diff.txt" \
  || fail "the attacked secure run differs from the unattacked one: $(head -n 4 "$out/secure-attacked-diff.txt")"
echo "two-cars-sharing: ok: with yellow's identity turned against red, every forgery was refused and the trajectory is the unattacked run's"

launch change --learning fixed --planner-arg-for=yellow=--change-own-parameter=5:headway=3.0
run=$out/change/courteous-courteous-fixed
grep -qx "own headway 3 5" "$run/planner-yellow.events" \
  || fail "yellow's planner did not change its parameter at cycle 5"
used=$(awk '$1 == "shared" && $2 == "in-use" && $3 == "yellow" && $4 == 2 { print $6; exit }' "$run/planner-red.events")
[[ -n "$used" ]] || fail "red's planner never solved with yellow's version 2"
sent_ago="$(awk '$1 == "shared" && $2 == "accepted" && $3 == "yellow" && $4 == 2 { print $6; exit }' "$run/planner-red.events") ms"
[[ $used -le 6 ]] || fail "yellow changed at cycle 5, red used it only at cycle $used"
echo "two-cars-sharing: ok: yellow's change at cycle 5 reached red's planner at cycle $used (accepted $sent_ago after it was sent)"

launch unshared --learning learning --sharing off --unshared-belief assertive
run=$out/unshared/courteous-courteous-learning
"$record" agreement "$run/record.gpgrec" | tee "$out/unshared-agreement.txt"
# Each planner takes its own learner's estimates only (each car's topic is its own):
# none refused, none from another estimator (their summaries).
for car in red yellow; do
  summary=$run/planner-$car.summary.yaml
  [[ -s $summary ]] || fail "no summary of $car's planner"
  for counter in estimates_refused estimates_wrong_sender; do
    n=$(awk -v k="$counter:" '$1 == k { print $2 }' "$summary")
    [[ ${n:-missing} == 0 ]] || fail "$car's planner: $counter = ${n:-missing}"
  done
done
if "$record" agreement "$run/record.gpgrec" --max-difference 0.1 >/dev/null; then
  fail "without sharing and with wrong beliefs the planners still agree to 0.1"
fi
echo "two-cars-sharing: ok: without sharing the planners' predictions disagree (largest difference above 0.1)"

if "$src/deploy/launch.sh" --build-dir "$build" --scenario "$scene" --secure --car-dds yellow=fastdds \
  --out "$out/refused" >"$out/refused.log" 2>&1; then
  fail "--secure with a Fast DDS car was not refused"
fi
grep -q "secure runs every process on Cyclone DDS" "$out/refused.log" \
  || fail "the refusal does not say why: $(cat "$out/refused.log")"
echo "two-cars-sharing: ok: --secure with a Fast DDS car is refused, naming the policy"
