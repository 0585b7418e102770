# Sourced by the fault tests that run deploy/soak.sh: reading its figures and the
# run's result. Expects ok and fail to be defined (verdicts.sh).

# figure FILE KEY: KEY's value in a flat YAML file (soak-figures.yaml, result.yaml).
figure() { grep "^$2:" "$1" | awk '{print $2}'; }

# e2e_percentiles REPORT: red's end-to-end latency "p50/p99/max" (ms) from soak-report.md.
e2e_percentiles() {
  grep -E '^\| world_state_to_plan \| red ' "$1" | awk -F'|' '{gsub(/ /,""); print $5 "/" $7 "/" $9}'
}

# inputs_applied RESULT: the car's inputs from plans, shifted plans and safe stops, summed.
inputs_applied() {
  echo $(( $(figure "$1" applied_from_plan) + $(figure "$1" applied_from_shifted_plan) + $(figure "$1" applied_safe_stop) ))
}

# check_no_collision LABEL RESULT: the run's smallest distance between two vehicles is positive.
check_no_collision() {
  local m
  m=$(figure "$2" min_distance)
  awk -v m="${m:-0}" 'BEGIN { exit !(m > 0) }' && ok "$1: no collision (smallest distance $m m)" \
    || fail "$1: smallest distance ${m:-?} m"
}
