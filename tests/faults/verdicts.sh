# Sourced by the fault tests: one line per check ("ok: ..." or "FAIL: ..."), the
# test's exit status (status: 1 once any check failed), and the run's processes.

status=0
ok() { echo "ok: $*"; }
fail() { echo "FAIL: $*"; status=1; }

# pid_of NAME: the current pid of the run's process NAME, from launch.sh's pids
# file in the run folder $run (a restarted process's newest line).
pid_of() { awk -v n="$1" '$2 == n { p = $1 } END { print p }' "$run/pids" 2>/dev/null; }
