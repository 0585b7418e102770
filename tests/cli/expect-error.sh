#!/usr/bin/env bash
# expect-error.sh CODE REGEX COMMAND [ARGS...]
# Runs COMMAND and passes when it exits with CODE (not a signal, not another code)
# and its output (stdout and stderr) matches the extended regular expression REGEX: a program
# given bad input must say what is wrong and exit cleanly, never abort. CODE 0 checks a
# success that must print REGEX (CTest's PASS_REGULAR_EXPRESSION ignores the exit code).
set -u
want_code=$1 regex=$2
shift 2
err=$(mktemp)
trap 'rm -f "$err"' EXIT
"$@" >"$err" 2>&1 </dev/null
code=$?
if [[ $code -ne $want_code ]]; then
  echo "expect-error: '$*' exited with $code, expected $want_code; its output:" >&2
  cat "$err" >&2
  exit 1
fi
if ! grep -Eq -- "$regex" "$err"; then
  echo "expect-error: output of '$*' does not match /$regex/; it was:" >&2
  cat "$err" >&2
  exit 1
fi
echo "ok: exit $code, output matches /$regex/"
