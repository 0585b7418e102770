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

for _ in $(seq 300); do
  grep -q "shared parameters of 'yellow': version 2 " "$run/planner-red.log" 2>/dev/null && break
  sleep 0.1
done
grep -q "shared parameters of 'yellow': version 2 " "$run/planner-red.log" 2>/dev/null \
  || { echo "FAIL: red never accepted yellow's changed parameters (version 2)"; cat "$out/launch.log"; exit 1; }
ok "red accepted yellow's change: $(grep -m1 -o "shared parameters of 'yellow': version 2 [^,]*" "$run/planner-red.log")"
sleep 1
pid=$(pid_of planner-yellow)
kill -KILL "$pid"
echo "killed yellow's planner (pid $pid)"
wait "$launch" || fail "launch failed: $(tail -3 "$out/launch.log")"
trap - EXIT

grep -q " planner-yellow" "$run/restarts" && ok "yellow's planner was restarted" || fail "yellow's planner was not restarted"
# Red's acceptances of yellow's values: the first run's, then the restarted one's.
mapfile -t runs < <(grep -o "shared parameters of 'yellow': version [0-9]* (run of [0-9.]* s) accepted, sent [0-9.]* ms ago" "$run/planner-red.log" \
  | sed -E 's/.*\(run of ([0-9.]+) s\).*/\1/' | uniq)
if [[ ${#runs[@]} -ge 2 ]]; then
  again=$(grep -m1 -o "shared parameters of 'yellow': version 1 (run of ${runs[1]} s) accepted, sent [0-9.]* ms ago" "$run/planner-red.log" || true)
  sent_ago=$(grep -oE "sent [0-9.]+ ms ago" <<<"$again" | grep -oE "[0-9.]+")
  [[ -n $again ]] && awk -v d="$sent_ago" 'BEGIN { exit !(d <= 500) }' \
    && ok "red accepted the restarted yellow's first value (run of ${runs[1]} s, after ${runs[0]} s) $sent_ago ms after it was sent" \
    || fail "red did not accept the restarted yellow's first value within 500 ms: '$again'"
else
  fail "red saw no value of the restarted yellow (runs: ${runs[*]:-none})"
fi
old=$(grep -c "refused shared parameters.*old_version\|old_version" "$run/planner-red.log" || true)
[[ $old -eq 0 ]] && ok "red refused no value of yellow as an old version" || fail "red refused $old values as old versions"
exit $status
