#!/usr/bin/env bash
# A car restarted after changing its own parameters is accepted again at once:
# two autonomous cars (merging-two-autonomous, realtime, Cyclone DDS), yellow
# changes its headway weight at cycle 5 (its second version), then its planner is
# killed (kill -9) and started again by launch.sh's supervisor. Its new run sends
# version 1 again. Before, red's planner refused that as older than version 2 for
# the rest of the run (49 refusals in the issue's run): now a version carries its
# sender's start time (libs/sharing parameter_version.hpp), so red accepts the
# restarted yellow's first value within one sharing period (500 ms) of it being
# sent, and refuses nothing as old. With `secure`, under DDS Security (every
# process with its fleet identity), as the issue found it: there the restarted
# yellow was refused 49 times. Bounded: perception runs 14 s.
#   restart-shared-parameters.sh SOURCE_DIR BUILD_DIR OUT_DIR [secure]
set -euo pipefail
src=$1 build=$2 out=$3
security=()
[[ ${4:-} == secure ]] && security=(--secure)
if [[ "${GPGSTACK_PRIVATE_NETNS:-}" != 1 ]]; then
  exec "$src/tests/netns/run-in-private-netns.sh" "$0" "$@"
fi
rm -rf "$out"
mkdir -p "$out"
"$src/deploy/launch.sh" --build-dir "$build" --out "$out/run" --clock realtime --limits realtime \
  --human courteous --belief courteous --learning fixed --dds cyclonedds "${security[@]}" \
  --scenario "$src/config/scenarios/merging-two-autonomous.yaml" --restart-after 1000 \
  --planner-arg-for=yellow=--change-own-parameter=5:headway=3.0 \
  --perception-arg=--episodes=0 --perception-arg=--duration-s=14 >"$out/launch.log" 2>&1 &
launch=$!
trap 'kill "$launch" 2>/dev/null || true; wait 2>/dev/null || true' EXIT
run=$out/run/courteous-courteous-fixed
# shellcheck source=verdicts.sh
. "$(dirname "$0")/verdicts.sh"

# Red's planner's events (service::Notifier: "shared accepted CAR CHANGES RUN_MS AGE_MS").
accepted() { awk '$1 == "shared" && $2 == "accepted" && $3 == "yellow"' "$run/planner-red.events" 2>/dev/null; }
for _ in $(seq 300); do
  accepted | awk '$4 == 2 { found = 1 } END { exit !found }' && break
  sleep 0.1
done
accepted | awk '$4 == 2 { found = 1 } END { exit !found }' \
  || { echo "FAIL: red never accepted yellow's changed parameters (version 2)"; cat "$out/launch.log"; exit 1; }
ok "red accepted yellow's change: $(accepted | awk '$4 == 2 { print "version 2 of the run started at " $5 " ms, sent " $6 " ms before"; exit }')"
sleep 1
pid=$(pid_of planner-yellow)
kill -KILL "$pid"
echo "killed yellow's planner (pid $pid)"
wait "$launch" || fail "launch failed: $(tail -3 "$out/launch.log")"
trap - EXIT

grep -q " planner-yellow" "$run/restarts" && ok "yellow's planner was restarted" || fail "yellow's planner was not restarted"
# Red's acceptances of yellow's values: the first run's, then the restarted one's
# (a later run start, RUN_MS).
mapfile -t runs < <(accepted | awk '{ print $5 }' | uniq)
if [[ ${#runs[@]} -ge 2 ]]; then
  sent_ago=$(accepted | awk -v r="${runs[1]}" '$5 == r && $4 == 1 { print $6; exit }')
  [[ -n $sent_ago ]] && awk -v d="$sent_ago" 'BEGIN { exit !(d <= 500) }' \
    && ok "red accepted the restarted yellow's first value (run of ${runs[1]} ms, after ${runs[0]} ms) $sent_ago ms after it was sent" \
    || fail "red did not accept the restarted yellow's first value within 500 ms: '${sent_ago:-none}'"
else
  fail "red saw no value of the restarted yellow (runs: ${runs[*]:-none})"
fi
# Red's refusals of old versions, from its summary (its counters at the clean stop).
old=$(awk '$1 == "shared_refused_old_version:" { print $2 }' "$run/planner-red.summary.yaml")
[[ -n $old ]] || fail "no shared_refused_old_version in red's summary"
old=${old:-0}
[[ $old -eq 0 ]] && ok "red refused no value of yellow as an old version" || fail "red refused $old values as old versions"
exit $status
