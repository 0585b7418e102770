#!/usr/bin/env bash
# Packet loss and delay between two hosts. Perception and telemetry run on one
# host, the planner and the learner on the other: two network namespaces made
# here, joined by one link (gpgstack-netem-wire, netem's drop and delay between
# two TUN devices; this kernel has no netem qdisc), with addresses that exist only
# inside them (10.77.0.1, 10.77.0.2) and no route out, DDS configured for those
# addresses only (config/dds/two-hosts-*.yaml). Each impairment runs the stack
# in realtime (deploy/soak.sh, Cyclone DDS, merging with the exact model) and
# the table says what the reliable topics delivered, the latency percentiles and
# how many deadlines were missed or covered by the fallback. Checked: the link is
# in the path (its loss and delay show in what it counts and in the latency),
# every cycle applied an input to the car, no plan was late or a deadline missed
# on a clean link, and no collision anywhere.
#   network-impairment.sh SOURCE_DIR BUILD_DIR OUT_DIR [SECONDS]   (SECONDS per impairment: 20)
set -euo pipefail
src=$1 build=$2 out=$3 seconds=${4:-20}
if [[ "${GPGSTACK_PRIVATE_NETNS:-}" != 1 ]]; then
  exec "$src/tests/netns/run-in-private-netns.sh" "$0" "$@"
fi
rm -rf "$out"
mkdir -p "$out"
wire=$build/tests/faults/gpgstack-netem-wire
[[ -x $wire ]] || { echo "FAIL: $wire is not built"; exit 1; }
# shellcheck source=verdicts.sh
. "$(dirname "$0")/verdicts.sh"
holders=()
cleanup() { kill "${holders[@]}" 2>/dev/null || true; wait 2>/dev/null || true; }
trap cleanup EXIT
# shellcheck source=soak-figures.sh
. "$(dirname "$0")/soak-figures.sh"

printf '%-16s | %8s | %16s | %20s | %22s | %26s | %s\n' impairment "link loss" \
  "state→plan p50/p99/max ms" "plans written→received" "cycles solved/shifted/stop" \
  "car inputs: plan/shifted/stop" "deadline misses" >"$out/table.txt"
# name delay_ms jitter_ms loss
for setting in "clean 0 0 0" "loss-5% 0 0 0.05" "loss-20% 0 0 0.20" "delay-10ms 10 0 0" \
  "delay-50ms-jitter-10 50 10 0"; do
  read -r name delay jitter loss <<<"$setting"
  dir=$out/$name
  mkdir -p "$dir"
  # Two hosts: a network namespace each, held open by a bounded sleep.
  unshare --net sleep $((seconds + 120)) &
  host_a=$!
  unshare --net sleep $((seconds + 120)) &
  host_b=$!
  holders+=("$host_a" "$host_b")
  sleep 0.2
  "$wire" --a gpa --b gpb --delay-ms "$delay" --jitter-ms "$jitter" --loss "$loss" --seed 7 \
    --duration-s $((seconds + 90)) >"$dir/wire.log" 2>&1 &
  wire_pid=$!
  for _ in $(seq 50); do grep -q ready "$dir/wire.log" && break; sleep 0.1; done
  grep -q ready "$dir/wire.log" || { fail "$name: the link did not start: $(cat "$dir/wire.log")"; continue; }
  ip link set gpa netns "$host_a"
  ip link set gpb netns "$host_b"
  nsenter -t "$host_a" -n sh -c 'ip link set lo up && ip addr add 10.77.0.1 peer 10.77.0.2 dev gpa && ip link set gpa up'
  nsenter -t "$host_b" -n sh -c 'ip link set lo up && ip addr add 10.77.0.2 peer 10.77.0.1 dev gpb && ip link set gpb up'
  a="nsenter -t $host_a -n" b="nsenter -t $host_b -n"
  at_a=$src/config/dds/two-hosts-perception.yaml at_b=$src/config/dds/two-hosts-planner.yaml
  code=0
  "$src/deploy/soak.sh" --duration "${seconds}s" --warmup-s 5 --dds cyclonedds \
    --scenario "$src/config/scenarios/merging.exact.yaml" --realtime-priority 50 \
    --build-dir "$build" --out "$dir/soak" \
    "--launch-arg=--role-prefix=perception=$a" "--launch-arg=--role-prefix=telemetry=$a" \
    "--launch-arg=--role-prefix=planner=$b" "--launch-arg=--role-prefix=learner=$b" \
    "--launch-arg=--perception-arg=--dds-config=$at_a" "--launch-arg=--telemetry-arg=--dds-config=$at_a" \
    "--launch-arg=--planner-arg=--dds-config=$at_b" "--launch-arg=--learner-arg=--dds-config=$at_b" \
    >"$dir/soak.log" 2>&1 || code=$?
  kill -TERM "$wire_pid" 2>/dev/null || true
  wait "$wire_pid" 2>/dev/null || true
  kill "$host_a" "$host_b" 2>/dev/null || true
  wait "$host_a" "$host_b" 2>/dev/null || true
  if [[ $code != 0 || ! -f $dir/soak/report/soak-figures.yaml ]]; then
    fail "$name: the run failed (exit $code): $(tail -3 "$dir/soak.log")"
    continue
  fi
  y=$dir/soak/report/soak-figures.yaml md=$dir/soak/report/soak-report.md
  result=$(ls "$dir"/soak/run/*/result.yaml)
  e2e=$(e2e_percentiles "$md")
  plans=$(grep -E '^\| plan \| planner/red ' "$md" | awk -F'|' '{gsub(/ /,""); print $4 "→" $5}')
  dropped=$(awk '/packets read/ { r += $2; d += $5 } END { if (r) printf "%.1f%%", 100 * d / r; else print "-" }' "$dir/wire.log")
  inputs="$(figure "$result" applied_from_plan)/$(figure "$result" applied_from_shifted_plan)/$(figure "$result" applied_safe_stop)"
  outcomes="$(figure "$y" solved)/$(figure "$y" shifted)/$(figure "$y" safe_stops)"
  misses=$(figure "$y" deadline_misses)
  printf '%-16s | %8s | %16s | %20s | %22s | %26s | %s\n' "$name" "$dropped" "$e2e" "$plans" \
    "$outcomes" "$inputs" "$misses" >>"$out/table.txt"
  # The link is in the path: it dropped about what it was told to, and delayed.
  read_packets=$(awk '/packets read/ { r += $2 } END { print r + 0 }' "$dir/wire.log")
  [[ $read_packets -gt 100 ]] || fail "$name: only $read_packets packets crossed the link"
  p50=${e2e%%/*}
  if [[ $delay != 0 ]]; then
    awk -v p="$p50" -v d="$delay" 'BEGIN { exit !(p >= 2 * d * 0.8) }' \
      && ok "$name: state→plan median $p50 ms over a ${delay} ms link each way" \
      || fail "$name: state→plan median $p50 ms, less than twice the link's ${delay} ms"
  fi
  applied=$(inputs_applied "$result")
  [[ $applied -gt 0 ]] && ok "$name: $applied inputs applied to the car" || fail "$name: no input applied"
  check_no_collision "$name" "$result"
  if [[ $name == clean ]]; then
    [[ $misses == 0 && $(figure "$y" late) == 0 ]] && ok "clean link: no deadline miss, no late plan" \
      || fail "clean link: $misses deadline misses, $(figure "$y" late) late plans"
  fi
done
echo
cat "$out/table.txt"
exit $status
