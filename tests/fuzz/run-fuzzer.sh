#!/usr/bin/env bash
# One `fuzz` test: runs a libFuzzer target of tests/fuzz for a bounded time on a
# scratch copy of its committed corpus (the source tree is never written), then
# prints what it ran: executions, coverage, corpus growth, peak memory.
# Any finding fails the test: a crash or sanitizer report, an input slower than
# --timeout, more memory than --rss-limit-mb, one allocation over --malloc-limit-mb,
# a leak. libFuzzer leaves the input in <work>/artifacts/, and the output names it.
# Exit code 77 (a skip) when the fuzzer was not built because clang is missing.
#
# run-fuzzer.sh --fuzzer PATH --corpus DIR --work DIR --time S --timeout S
#   --rss-limit-mb MB --max-len BYTES [--malloc-limit-mb MB]
set -euo pipefail

fuzzer= corpus= work= time= timeout= rss= max_len= malloc=
while [[ $# -gt 0 ]]; do
  [[ $# -ge 2 ]] || { echo "fuzz: option $1 needs a value" >&2; exit 2; }
  case $1 in
    --fuzzer) fuzzer=$2 ;;
    --corpus) corpus=$2 ;;
    --work) work=$2 ;;
    --time) time=$2 ;;
    --timeout) timeout=$2 ;;
    --rss-limit-mb) rss=$2 ;;
    --max-len) max_len=$2 ;;
    --malloc-limit-mb) malloc=$2 ;;
    *) echo "fuzz: unknown option $1" >&2; exit 2 ;;
  esac
  shift 2
done
[[ -n $fuzzer && -n $corpus && -n $work && -n $time && -n $timeout && -n $rss && -n $max_len ]] || {
  echo "fuzz: --fuzzer, --corpus, --work, --time, --timeout, --rss-limit-mb and --max-len are required" >&2
  exit 2
}
name=${fuzzer##*/}

if [[ ! -x $fuzzer ]]; then
  if ! command -v clang++ >/dev/null && ! command -v clang++-14 >/dev/null; then
    echo "$name: SKIPPED: clang is not installed, so the fuzz tree was not built"
    exit 77
  fi
  echo "$name: FAILED: $fuzzer was not built (see the test fuzz_tree_builds)" >&2
  exit 1
fi
[[ -d $corpus ]] || { echo "$name: FAILED: no seed corpus $corpus" >&2; exit 1; }

# A fresh copy each run: what libFuzzer adds to it stays out of the source tree
# (and out of the next run, which starts from the committed seeds again).
rm -rf "$work"
mkdir -p "$work/corpus" "$work/artifacts"
cp "$corpus"/* "$work/corpus/"
seeds=$(find "$work/corpus" -type f | wc -l)
log=$work/fuzz.log

options=(-max_total_time="$time" -timeout="$timeout" -rss_limit_mb="$rss" -max_len="$max_len"
         -artifact_prefix="$work/artifacts/" -print_final_stats=1)
[[ -n $malloc ]] && options+=(-malloc_limit_mb="$malloc")
echo "$name: ${options[*]} on $seeds seeds (log: $log)"
status=0
UBSAN_OPTIONS=print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS} \
  "$fuzzer" "${options[@]}" "$work/corpus" >"$log" 2>&1 || status=$?

# "#123456 DONE cov: 1234 ft: 5678 corp: 90/12Kb ...", "stat::peak_rss_mb: 60", ...
last=$(grep -E '^#[0-9]+.* cov: ' "$log" | tail -n 1 || true)
stat() { sed -n "s/^stat::$1: *//p" "$log" | tail -n 1; }
field() { sed -n "s/.* $1: \([^ ]*\).*/\1/p" <<<"$last"; }
runs=$(stat number_of_executed_units)
seconds=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log")
summary="${runs:-?} executions in ${seconds:-?} s ($(stat average_exec_per_sec)/s), coverage"
summary+=" $(field cov) edges, $(field ft) features, corpus $seeds -> $(field corp | cut -d/ -f1)"
summary+=" inputs, slowest input $(stat slowest_unit_time_sec) s, peak RSS $(stat peak_rss_mb) MB"

mapfile -t findings < <(find "$work/artifacts" -type f | sort)
if [[ $status -ne 0 || ${#findings[@]} -gt 0 ]]; then
  echo "---- last lines of $log:" >&2
  tail -n 60 "$log" >&2
  echo "----" >&2
  echo "$name: FAILED (libFuzzer exit code $status) after $summary" >&2
  for f in "${findings[@]}"; do
    echo "$name: finding: $f (reproduce: $fuzzer $f)" >&2
  done
  [[ ${#findings[@]} -gt 0 ]] || echo "$name: no input was saved: see the log above" >&2
  exit 1
fi
echo "$name: passed, no finding: $summary"
