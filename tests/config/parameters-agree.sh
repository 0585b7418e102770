#!/bin/bash
# Each service's parameters are declared once (config::ParameterTable); this checks
# that what users read agrees with the declarations:
# - config/services/<service>.yaml is what `<program> --print-parameters yaml` prints;
# - services/README.md's table of the service (between <!-- parameters: <service> -->
#   and <!-- /parameters -->) is what `--print-parameters markdown` prints;
# - `<program> --help` lists every declared option with its file key;
# - the planner's counters: services/README.md's table (<!-- counters: planner -->)
#   is what `gpgstack-planner --print-counters` prints.
#
#   tests/config/parameters-agree.sh BUILD_DIR            # check
#   tests/config/parameters-agree.sh BUILD_DIR --fix      # write the files from the declarations
set -euo pipefail
build=${1:?usage: parameters-agree.sh BUILD_DIR [--fix]}
fix=${2:-}
root=$(cd "$(dirname "$0")/../.." && pwd)
readme=$root/services/README.md
failed=0
fail() { echo "parameters-agree: $*" >&2; failed=1; }

# The text of README's block `name` (the lines between its two markers).
block() { awk -v start="<!-- $1 -->" -v stop="<!-- /${1%%:*} -->" '
  $0 == stop { inside = 0 } inside { print } $0 == start { inside = 1; found = 1 }
  END { if (!found) exit 3 }' "$readme"; }
# README with block `name` replaced by the text in file $2.
replace_block() { awk -v start="<!-- $1 -->" -v stop="<!-- /${1%%:*} -->" -v file="$2" '
  $0 == stop { inside = 0 } !inside { print }
  $0 == start { inside = 1; while ((getline line < file) > 0) print line }' "$readme" >"$readme.new"
  mv "$readme.new" "$readme"; }

check_text() {  # what, expected file, actual file
  if ! diff -u "$2" "$3" >/dev/null; then
    if [[ $fix == --fix ]]; then cp "$3" "$2"; echo "parameters-agree: wrote $1"; else
      fail "$1 differs from the declarations (tests/config/parameters-agree.sh BUILD --fix):"
      diff -u "$2" "$3" | head -20 >&2 || true
    fi
  fi
}

check_block() {  # README block name, the text the declarations print
  if ! block "$1" >"$tmp/readme-block"; then
    fail "services/README.md has no block <!-- $1 -->"
  elif ! diff -u "$tmp/readme-block" "$2" >/dev/null; then
    if [[ $fix == --fix ]]; then replace_block "$1" "$2"; echo "parameters-agree: wrote services/README.md ($1)"; else
      fail "services/README.md's block $1 differs from the declarations:"
      diff -u "$tmp/readme-block" "$2" | head -20 >&2 || true
    fi
  fi
}

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for entry in planner:planner perception_replay:perception-replay learner:learner telemetry:telemetry; do
  service=${entry%%:*}
  program=$build/services/$service/gpgstack-${entry#*:}
  [[ -x $program ]] || { fail "no program $program"; continue; }
  "$program" --print-parameters yaml >"$tmp/$service.yaml"
  check_text "config/services/$service.yaml" "$root/config/services/$service.yaml" "$tmp/$service.yaml"
  "$program" --print-parameters markdown >"$tmp/$service.md"
  check_block "parameters: $service" "$tmp/$service.md"
  # --help: every option of the table, with its file key. (CLI11 wraps long help
  # text: join the lines before looking.)
  "$program" --help | tr -s ' \n' ' ' >"$tmp/$service.help"
  while IFS='|' read -r _ key option _; do
    key=$(echo "$key" | tr -d ' `'); option=$(echo "$option" | tr -d ' `')
    [[ $key == key || $key == --- || -z $key ]] && continue
    grep -q -- "$option" "$tmp/$service.help" || fail "$program --help lists no $option"
    grep -q -- "file key $key)" "$tmp/$service.help" || fail "$program --help: $option names no file key $key"
  done <"$tmp/$service.md"
done

"$build/services/planner/gpgstack-planner" --print-counters >"$tmp/counters.md"
check_block "counters: planner" "$tmp/counters.md"
[[ $failed == 0 ]] && echo "parameters-agree: every service's file, README table and --help agree with its declarations"
exit $failed
