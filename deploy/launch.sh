#!/usr/bin/env bash
# Runs a scenario as gpgstack's service processes: perception replay, one planner
# and one learner per autonomous car, and telemetry; all inside
# one private network namespace this script makes (loopback only: nothing leaves
# the machine). Collects each run's record, result and logs into a run folder and
# prints the result table next to the paper's values. Each run's folder holds
# record.gpgrec (every message, from telemetry), world.gpgrec (perception's world
# states), result.yaml, report/ (telemetry's tables and plots) and the logs.
#
#   deploy/launch.sh                                  # all eight merging runs, lockstep, Cyclone DDS
#   deploy/launch.sh --human stubborn --belief courteous --learning learning --dds mixed
#   deploy/launch.sh --clock realtime --limits realtime --planner-arg=--inject-solve-delay-ms=300 --planner-arg=--inject-every=5
#
# Options:
#   --human H (repeatable)     true behaviour(s) of the human (default: courteous stubborn)
#   --belief B (repeatable)    the car's initial belief(s) (default: courteous stubborn)
#   --learning fixed|learning|both   (default: both)
#   --dds fastdds|cyclonedds|mixed   vendor of every process; mixed: perception and learner
#                              on Cyclone DDS, planner and telemetry on Fast DDS
#                              (default: cyclonedds)
#   --clock lockstep|realtime  (default: lockstep)
#   --limits deterministic|realtime  every solver's limits (default: deterministic with
#                              lockstep, realtime with the realtime clock)
#   --out DIR                  run folder (default: build/runs/<time>)
#   --build-dir DIR            where the programs are (default: build)
#   --planner-arg=ARG          passed on to every planner (repeatable)
#   --planner-arg-for=CAR=ARG  passed on to the planner of CAR only (repeatable)
#   --telemetry-arg=ARG        passed on to telemetry (repeatable)
#   --learner-arg=ARG          passed on to every learner (repeatable)
#   --role-prefix=ROLE=CMD     run ROLE's processes (perception, planner, learner,
#                              telemetry) under CMD, split at spaces: e.g.
#                              "nsenter -t PID -n" puts them on another (test) host
#   --perception-arg=ARG       passed on to perception replay (repeatable; e.g. the soak's
#                              --episodes=0 --duration-s=3600)
#   --nice N                   nice value of the learners, of telemetry's processing thread
#                              and of perception's human-driver simulation thread (default
#                              10; 0: all equal):
#                              the planner's solve, which has the deadline, gets the CPU first
#   --cpu-layout split|none    split (default, with 2 or more CPUs): the latency-critical
#                              chain (perception's publishing thread, planners, telemetry) on
#                              the first allowed CPU, the learners and the human-driver
#                              simulation on the last; none: wherever the kernel puts them
#   --scenario FILE            the scenario of every process (default: the services'
#                              configs', config/scenarios/merging.yaml); one planner and one
#                              learner per autonomous car of it
#   --steps N                  fewer steps than the scenario's
#   --sharing on|off           vehicle-to-vehicle sharing of the autonomous cars' own
#                              parameters (default: on); off: each car learns the others
#   --unshared-belief B        what a car believes of another car while it shares nothing:
#                              that car's behaviour B (default: the scenario's values)
#   --car-dds CAR=VENDOR       the vendor of one car's planner and learner (repeatable;
#                              overrides --dds for that car)
#   --secure                   DDS Security on every process (config/dds/secure-vehicle.yaml):
#                              a development fleet PKI is made in the run folder
#                              (deploy/make-fleet-pki.sh); the secure domain runs Cyclone DDS only
#   --restart-after MS         supervise: a process that dies (killed, crashed, perception
#                              with a non-zero exit) is started again after MS ms with the
#                              same command line, as systemd's Restart= would; its log
#                              goes on after a "launch: restarted" line, the run folder's
#                              "restarts" file gets "EPOCH_NS NAME OLD_PID NEW_PID EXIT",
#                              and a restarted telemetry's or perception's record is first
#                              moved aside (record.1.gpgrec, world.1.gpgrec, ...), so that
#                              the cut record stays (default: off)
#
# Stops everything it started on Ctrl-C, on SIGTERM and, unless supervising, when any
# process dies (then it exits 1 naming the process). Exit 0: every run completed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

# Inside a private network namespace (only lo), whatever GPGSTACK_PRIVATE_NETNS
# says: the script makes one where this is not.
# shellcheck source=../tests/netns/only-loopback.sh
. "$root/tests/netns/only-loopback.sh"
if [[ "${GPGSTACK_PRIVATE_NETNS:-}" != 1 ]] || ! only_loopback; then
  exec "$root/tests/netns/run-in-private-netns.sh" "$0" "$@"
fi

scenario="" humans=() beliefs=() learning=both dds=cyclonedds clock=lockstep limits="" out="" steps="" nice=10 cpu_layout=split
build_dir=${BUILD_DIR:-$root/build}
planner_args=() telemetry_args=() perception_args=() learner_args=() sharing=on unshared_belief="" secure=0
restart_after_ms=""
declare -A car_dds=() car_planner_args=() role_prefix=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --human) humans+=("$2"); shift 2 ;;
    --belief) beliefs+=("$2"); shift 2 ;;
    --learning) learning=$2; shift 2 ;;
    --dds) dds=$2; shift 2 ;;
    --clock) clock=$2; shift 2 ;;
    --limits) limits=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --build-dir) build_dir=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --scenario) scenario=$2; shift 2 ;;
    --nice) nice=$2; shift 2 ;;
    --cpu-layout) cpu_layout=$2; shift 2 ;;
    --sharing) sharing=$2; shift 2 ;;
    --unshared-belief) unshared_belief=$2; shift 2 ;;
    --car-dds) [[ "$2" == *=* ]] || { echo "launch: --car-dds $2: expected CAR=VENDOR" >&2; exit 2; }
      car_dds[${2%%=*}]=${2#*=}; shift 2 ;;
    --secure) secure=1; shift ;;
    --restart-after) restart_after_ms=$2; shift 2 ;;
    --planner-arg=*) planner_args+=("${1#--planner-arg=}"); shift ;;
    --planner-arg-for=*=*) spec=${1#--planner-arg-for=}
      car_planner_args[${spec%%=*}]+="${spec#*=}"$'\n'; shift ;;
    --telemetry-arg=*) telemetry_args+=("${1#--telemetry-arg=}"); shift ;;
    --perception-arg=*) perception_args+=("${1#--perception-arg=}"); shift ;;
    --learner-arg=*) learner_args+=("${1#--learner-arg=}"); shift ;;
    --role-prefix=*=*) spec=${1#--role-prefix=}
      case ${spec%%=*} in perception|planner|learner|telemetry) ;;
        *) echo "launch: --role-prefix: unknown role '${spec%%=*}' (perception, planner, learner, telemetry)" >&2; exit 2 ;; esac
      role_prefix[${spec%%=*}]=${spec#*=}; shift ;;
    -h|--help) sed -n '2,67p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "launch: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
scenario_arg=()
if [[ -n "$scenario" ]]; then
  [[ -f "$scenario" ]] || { echo "launch: --scenario $scenario: no such file" >&2; exit 2; }
  scenario=$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")
  scenario_arg=(--scenario "$scenario")
fi
[[ ${#humans[@]} -gt 0 ]] || humans=(courteous stubborn)
[[ ${#beliefs[@]} -gt 0 ]] || beliefs=(courteous stubborn)
case $learning in fixed) modes=(false) ;; learning) modes=(true) ;; both) modes=(false true) ;;
  *) echo "launch: --learning must be fixed, learning or both" >&2; exit 2 ;; esac
case $dds in
  fastdds|cyclonedds) v_perception=$dds v_planner=$dds v_learner=$dds v_telemetry=$dds ;;
  mixed) v_perception=cyclonedds v_planner=fastdds v_learner=cyclonedds v_telemetry=fastdds ;;
  *) echo "launch: --dds must be fastdds, cyclonedds or mixed" >&2; exit 2 ;;
esac
case $clock in lockstep|realtime) ;; *) echo "launch: --clock must be lockstep or realtime" >&2; exit 2 ;; esac
case $sharing in on|off) ;; *) echo "launch: --sharing must be on or off" >&2; exit 2 ;; esac
if [[ -n "$restart_after_ms" ]] && ! [[ "$restart_after_ms" =~ ^[0-9]+$ && $restart_after_ms -le 60000 ]]; then
  echo "launch: --restart-after $restart_after_ms: milliseconds, 0 … 60000" >&2; exit 2
fi
for car in "${!car_dds[@]}"; do
  case ${car_dds[$car]} in fastdds|cyclonedds) ;;
    *) echo "launch: --car-dds $car=${car_dds[$car]}: the vendor must be fastdds or cyclonedds" >&2; exit 2 ;;
  esac
done
# Why split: on a virtual machine, waking a thread on an idle vCPU can take
# milliseconds (the hypervisor must run that vCPU again); keeping every hop of the
# state -> plan chain on one CPU avoids those wake-ups, and the CPU-heavy work that
# has no deadline of its own runs on the other (deploy/bench-latency.sh measures it).
critical=() background=() sim_cpu=()
case $cpu_layout in
  split)
    allowed=$(grep Cpus_allowed_list /proc/self/status | awk '{print $2}')
    first=$(echo "$allowed" | grep -oE '^[0-9]+')
    last=$(echo "$allowed" | grep -oE '[0-9]+$')
    if [[ -n "$first" && -n "$last" && "$first" != "$last" ]] && command -v taskset >/dev/null; then
      critical=(taskset -c "$first") background=(taskset -c "$last") sim_cpu=(--simulation-cpu "$last")
    fi ;;
  none) ;;
  *) echo "launch: --cpu-layout must be split or none" >&2; exit 2 ;;
esac
[[ -n "$limits" ]] || { [[ $clock == lockstep ]] && limits=deterministic || limits=realtime; }
# The autonomous cars of the scenario: one planner and one learner each.
mapfile -t cars < <("$build_dir/services/planner/gpgstack-planner" --config "$root/config/services/planner.yaml" \
  "${scenario_arg[@]}" --list-autonomous 2>/dev/null)
[[ ${#cars[@]} -gt 0 ]] || { echo "launch: the scenario has no autonomous car (or the planner is not built)" >&2; exit 2; }
for car in "${!car_dds[@]}" "${!car_planner_args[@]}"; do
  printf '%s\n' "${cars[@]}" | grep -qx "$car" || { echo "launch: $car (--car-dds or --planner-arg-for): not an autonomous car of the scenario (${cars[*]})" >&2; exit 2; }
done
car_vendor() { echo "${car_dds[$1]:-$2}"; }
if ((secure)); then
  # The policy of config/dds/secure-vehicle.yaml: one vendor on the secure domain.
  for v in "$v_perception" "$v_planner" "$v_learner" "$v_telemetry" "${car_dds[@]}"; do
    if [[ $v != cyclonedds ]]; then
      echo "launch: --secure runs every process on Cyclone DDS (secure handshakes between Fast DDS 2.9.1 and Cyclone DDS 0.10.2 fail when Fast DDS starts them: config/dds/README.md); drop --dds/--car-dds $v" >&2
      exit 2
    fi
  done
fi
out=${out:-$build_dir/runs/$(date +%Y%m%d-%H%M%S)}
mkdir -p "$out"
security_args() { :; }
if ((secure)); then
  fleet=$out/fleet
  if [[ ! -d $fleet ]]; then
    "$root/deploy/make-fleet-pki.sh" --out "$fleet" --vehicles "$(IFS=,; echo "${cars[*]}")" \
      --observers perception,telemetry >"$out/fleet-pki.log" 2>&1 \
      || { echo "launch: making the fleet PKI failed ($out/fleet-pki.log)" >&2; cat "$out/fleet-pki.log" >&2; exit 1; }
  fi
  echo "launch: DDS Security with the development fleet in $fleet" >&2
fi
# security_args IDENTITY: the DDS options of a process (none without --secure).
security_args() {
  ((secure)) || return 0
  echo --dds-config "$root/config/dds/secure-vehicle.yaml" --dds-fleet "$fleet"
  [[ -n "${1:-}" ]] && echo --dds-identity "$1"
  return 0
}
cfg=$root/config/services
bin=$build_dir/services
for p in perception_replay/gpgstack-perception-replay planner/gpgstack-planner learner/gpgstack-learner \
  telemetry/gpgstack-telemetry; do
  [[ -x "$bin/$p" ]] || { echo "launch: $bin/$p is not built (run deploy/build.sh)" >&2; exit 2; }
done

declare -A names=()
stop_pids() {  # stop_pids PID...: SIGINT, then SIGKILL after 5 s
  local pids=("$@")
  [[ ${#pids[@]} -gt 0 ]] || return 0
  kill -INT "${pids[@]}" 2>/dev/null || true
  for _ in $(seq 50); do
    local alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [[ $alive == 0 ]] && break
    sleep 0.1
  done
  kill -KILL "${pids[@]}" 2>/dev/null || true
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; unset "names[$p]"; done
}
stop_all() {  # telemetry last: it records what the others say as they stop
  local others=() last=()
  for p in "${!names[@]}"; do
    if [[ ${names[$p]} == telemetry ]]; then last+=("$p"); else others+=("$p"); fi
  done
  stop_pids "${others[@]}"
  stop_pids "${last[@]}"
}
trap 'echo "launch: interrupted: stopping every process" >&2; stop_all; exit 130' INT TERM

declare -A command_of=() log_of=()
start() {  # start NAME LOG CMD...: also lists "PID NAME" in the run's pids file (soak.sh samples them)
  local name=$1 log=$2 role prefix=()
  shift 2
  role=${name%%-*}
  [[ $role == perception_replay ]] && role=perception
  [[ -n "${role_prefix[$role]:-}" ]] && read -r -a prefix <<<"${role_prefix[$role]}"
  set -- "${prefix[@]}" "$@"
  # Its events (service::Notifier: ready, matched …, cycle N, stopped) go to
  # NAME.events on descriptor 3: what this script waits on, never its log.
  GPGSTACK_NOTIFY_FD=3 "$@" >"$log" 2>&1 3>>"${log%.log}.events" &
  names[$!]=$name
  command_of[$name]=$(printf '%q ' "$@")
  log_of[$name]=$log
  echo "$! $name" >>"$(dirname "$log")/pids"
}
# move_aside FILE: FILE.gpgrec becomes FILE.N.gpgrec, N the first free number.
move_aside() {
  local file=$1 n=1
  [[ -e $file ]] || return 0
  while [[ -e ${file%.gpgrec}.$n.gpgrec ]]; do n=$((n + 1)); done
  mv "$file" "${file%.gpgrec}.$n.gpgrec"
}
restart() {  # restart NAME OLD_PID EXIT: the supervisor's restart of a process that died
  local name=$1 old=$2 code=$3 dir
  dir=$(dirname "${log_of[$name]}")
  sleep "$(awk -v ms="$restart_after_ms" 'BEGIN{printf "%.3f", ms / 1000}')"
  [[ $name == telemetry ]] && move_aside "$dir/record.gpgrec"
  [[ $name == perception_replay ]] && move_aside "$dir/world.gpgrec"
  local at
  at=$(date +%s%N)
  echo "launch: restarted $name at $at (pid $old ended with $code)" >>"${log_of[$name]}"
  eval "set -- ${command_of[$name]}"
  local log=${log_of[$name]}
  GPGSTACK_NOTIFY_FD=3 "$@" >>"$log" 2>&1 3>>"${log%.log}.events" &
  names[$!]=$name
  echo "$! $name" >>"$dir/pids"
  echo "$at $name $old $! $code" >>"$dir/restarts"
  echo "launch: $name (pid $old) ended with $code: restarted as pid $! after $restart_after_ms ms" >&2
  restarted_pid=$!
}

run_one() {  # run_one HUMAN BELIEF LEARNING
  local human=$1 belief=$2 learn=$3
  local label="$human-$belief-$([[ $learn == true ]] && echo learning || echo fixed)"
  local dir=$out/$label
  mkdir -p "$dir"
  echo "launch: run $label ($dds, $clock, $limits) -> $dir" >&2
  local sec
  read -r -a sec <<<"$(security_args telemetry | tr '\n' ' ')"
  start "telemetry" "$dir/telemetry.log" "${critical[@]}" "$bin/telemetry/gpgstack-telemetry" \
    --config "$cfg/telemetry.yaml" --record "$dir/record.gpgrec" --report-dir "$dir/report" \
    --dds "$v_telemetry" "${sec[@]}" --processing-nice "$nice" "${scenario_arg[@]}" "${telemetry_args[@]}"
  # Its readers exist before anyone writes (discovery then runs during the
  # planner's handshake with perception).
  for _ in $(seq 100); do
    grep -qx ready "$dir/telemetry.events" 2>/dev/null && break
    sleep 0.05
  done
  # Sharing: each car's processes wait for the other cars' parameters before
  # their first cycle in lockstep runs, so that cycle 0 already uses them.
  local share_args=(--sharing "$([[ $sharing == on ]] && echo true || echo false)")
  [[ $sharing == on && $clock == lockstep && ${#cars[@]} -gt 1 ]] && share_args+=(--wait-for-shared true)
  [[ -n "$unshared_belief" ]] && share_args+=(--unshared-belief "$unshared_belief")
  local waits=() waited=0
  for car in "${cars[@]}"; do
    local suffix=""
    [[ ${#cars[@]} -gt 1 ]] && suffix="-$car"
    read -r -a sec <<<"$(security_args | tr '\n' ' ')"
    if [[ $learn == true ]]; then
      start "learner$suffix" "$dir/learner$suffix.log" "${background[@]}" "$bin/learner/gpgstack-learner" \
        --config "$cfg/learner.yaml" --vehicle "$car" --summary "$dir/learner$suffix.summary.yaml" \
        --belief "$belief" --limits "$limits" --dds "$(car_vendor "$car" "$v_learner")" "${sec[@]}" \
        --nice "$nice" "${share_args[@]}" "${scenario_arg[@]}" "${learner_args[@]}"
    fi
    local own_args=()
    [[ -n "${car_planner_args[$car]:-}" ]] && mapfile -t own_args < <(printf '%s' "${car_planner_args[$car]}")
    start "planner$suffix" "$dir/planner$suffix.log" "${critical[@]}" "$bin/planner/gpgstack-planner" \
      --config "$cfg/planner.yaml" --vehicle "$car" --summary "$dir/planner$suffix.summary.yaml" \
      --belief "$belief" --limits "$limits" --wait-for-estimates "$([[ $learn == true && $clock == lockstep ]] && echo true || echo false)" \
      --dds "$(car_vendor "$car" "$v_planner")" "${sec[@]}" "${share_args[@]}" "${scenario_arg[@]}" \
      "${planner_args[@]}" "${own_args[@]}"
    # Perception starts once telemetry has matched each car's plan writer (and
    # estimates writer: one topic of each per car) and every planner's plan writer
    # has matched telemetry (a match is one-sided for a while), so that the record
    # holds every plan from cycle 0.
    waits+=("$dir/telemetry.events|^matched reader gpgstack/plan/$car [1-9]")
    [[ $learn == true ]] && waits+=("$dir/telemetry.events|^matched reader gpgstack/parameter_estimates/$car [1-9]")
    waits+=("$dir/planner$suffix.events|^matched writer gpgstack/plan/$car [1-9]")
  done
  for w in "${waits[@]}"; do
    until grep -qE "${w#*|}" "${w%%|*}" 2>/dev/null; do
      sleep 0.05
      waited=$((waited + 1))
      if [[ $waited -gt 200 ]]; then
        echo "launch: no '${w#*|}' in ${w%%|*} after 10 s; starting anyway" >&2
        break
      fi
    done
  done
  local extra=()
  [[ -n "$steps" ]] && extra+=(--steps "$steps")
  extra+=("${scenario_arg[@]}")
  read -r -a sec <<<"$(security_args perception | tr '\n' ' ')"
  start "perception_replay" "$dir/perception_replay.log" \
    "${critical[@]}" "$bin/perception_replay/gpgstack-perception-replay" \
    --config "$cfg/perception_replay.yaml" --summary "$dir/perception_replay.summary.yaml" \
    --simulation-nice "$nice" "${sim_cpu[@]}" \
    --human "$human" --belief "$belief" --learning "$learn" --clock "$clock" --limits "$limits" \
    --dds "$v_perception" "${sec[@]}" --record "$dir/world.gpgrec" --result "$dir/result.yaml" \
    "${extra[@]}" "${perception_args[@]}"
  local perception=$!
  # Wait for perception to finish; any other process ending first is a failure.
  while true; do
    local done_pid=""
    wait -n -p done_pid || true
    [[ -n "$done_pid" ]] || continue
    local code=0
    wait "$done_pid" 2>/dev/null || code=$?
    local who=${names[$done_pid]:-?}
    unset "names[$done_pid]"
    if [[ -n "$restart_after_ms" && ( $done_pid != "$perception" || $code != 0 ) ]]; then
      restart "$who" "$done_pid" "$code"
      [[ $done_pid == "$perception" ]] && perception=$restarted_pid
      continue
    fi
    if [[ $done_pid == "$perception" ]]; then
      if [[ $code != 0 ]]; then
        echo "launch: perception_replay exited with $code (log: $dir/perception_replay.log)" >&2
        tail -n 3 "$dir/perception_replay.log" >&2 || true
        # What the planner saw meanwhile (matches, misses): the other side of a
        # missing plan.
        for log in "$dir"/planner*.log; do
          echo "launch: the planner's last lines ($log):" >&2
          tail -n 8 "$log" >&2 || true
        done
        stop_all
        exit 1
      fi
      break
    fi
    echo "launch: $who died during run $label (exit $code; log: $dir/$who.log)" >&2
    tail -n 3 "$dir/$who.log" >&2 || true
    stop_all
    exit 1
  done
  stop_all
  for log in "$dir"/*.log; do
    if grep -q "\] error:" "$log"; then echo "launch: errors in $log:" >&2; grep "\] error:" "$log" >&2; fi
  done
}

for learn in "${modes[@]}"; do
  for human in "${humans[@]}"; do
    for belief in "${beliefs[@]}"; do
      run_one "$human" "$belief" "$learn"
    done
  done
done

# The paper's values where the scenario has them (<stem>.paper.yaml beside it).
scenario_file=${scenario:-$root/config/scenarios/merging.yaml}
paper_file="$(dirname "$scenario_file")/$(basename "$scenario_file" .yaml).paper.yaml"
paper_arg=()
[[ -f "$paper_file" ]] && paper_arg=(--paper "$paper_file")
"$build_dir/libs/simulation/gpgstack-run-table" "${paper_arg[@]}" "$out"/*/result.yaml
echo "launch: records, results and logs in $out" >&2
