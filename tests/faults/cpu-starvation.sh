#!/usr/bin/env bash
# CPU starvation: a bounded CPU hog (one busy process per core, 10 s, normal
# priority) during a realtime run (deploy/soak.sh, merging with the exact model,
# mixed vendors), once with the planner at normal scheduling and once at
# SCHED_FIFO 50 (--realtime-priority, where the privilege exists). The table
# gives the deadline outcomes and the latency of each; checked: with the
# priority no deadline is missed; without it, every miss is covered by the
# fallback (a shifted plan or a safe stop); every cycle applied an input to the
# car; no collision.
#   cpu-starvation.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -euo pipefail
src=$1 build=$2 out=$3
if [[ "${GPGSTACK_PRIVATE_NETNS:-}" != 1 ]]; then
  exec "$src/tests/netns/run-in-private-netns.sh" "$0" "$@"
fi
rm -rf "$out"
mkdir -p "$out"
# shellcheck source=verdicts.sh
. "$(dirname "$0")/verdicts.sh"
# shellcheck source=soak-figures.sh
. "$(dirname "$0")/soak-figures.sh"
hogs=()
trap 'kill "${hogs[@]}" 2>/dev/null || true; wait 2>/dev/null || true' EXIT
cores=$(nproc)
printf '%-22s | %6s | %8s | %8s | %9s | %5s | %8s | %24s\n' planner plans solved shifted "safe stop" late misses \
  "state→plan p50/p99/max ms" >"$out/table.txt"
for mode in normal fifo; do
  priority=()
  [[ $mode == fifo ]] && priority=(--realtime-priority 50)
  dir=$out/$mode
  "$src/deploy/soak.sh" --duration 20s --warmup-s 5 --dds mixed \
    --scenario "$src/config/scenarios/merging.exact.yaml" "${priority[@]}" \
    --build-dir "$build" --out "$dir" >"$out/$mode.log" 2>&1 &
  soak=$!
  # The hog from the 6th second, for 10 s: one busy loop per core.
  sleep 6
  hogs=()
  for _ in $(seq "$cores"); do timeout 10 sh -c 'while :; do :; done' & hogs+=($!); done
  echo "$mode: CPU hog on $cores cores for 10 s"
  wait "${hogs[@]}" 2>/dev/null || true
  hogs=()
  wait "$soak" || { fail "$mode: the run failed: $(tail -3 "$out/$mode.log")"; continue; }
  y=$dir/report/soak-figures.yaml md=$dir/report/soak-report.md
  result=$(ls "$dir"/run/*/result.yaml)
  granted=normal
  # What the planner was granted, from its events (service::Notifier: scheduling …).
  [[ $mode == fifo ]] && { grep -qx "scheduling fifo 50" "$dir"/run/*/planner.events && granted="SCHED_FIFO 50" || granted="FIFO refused"; }
  e2e=$(e2e_percentiles "$md")
  misses=$(figure "$y" deadline_misses) shifted=$(figure "$y" shifted) stops=$(figure "$y" safe_stops)
  printf '%-22s | %6s | %8s | %8s | %9s | %5s | %8s | %24s\n' "$granted" "$(figure "$y" plans)" \
    "$(figure "$y" solved)" "$shifted" "$stops" "$(figure "$y" late)" "$misses" "$e2e" >>"$out/table.txt"
  if [[ $granted == "SCHED_FIFO 50" ]]; then
    [[ $misses == 0 ]] && ok "SCHED_FIFO: no deadline missed under the hog" || fail "SCHED_FIFO: $misses deadline misses"
  fi
  awk -v m="$misses" -v f="$((shifted + stops))" 'BEGIN { exit !(m <= f) }' \
    && ok "$mode: every one of the $misses misses was covered by the fallback ($shifted shifted, $stops safe stops)" \
    || fail "$mode: $misses misses but $shifted shifted and $stops safe stops"
  cycles=$(figure "$y" world_states)
  applied=$(inputs_applied "$result")
  [[ $applied -ge $((cycles - 1)) ]] && ok "$mode: $applied inputs applied in $cycles cycles" \
    || fail "$mode: $applied inputs applied in $cycles cycles"
  check_no_collision "$mode" "$result"
done
echo
cat "$out/table.txt"
exit $status
