#!/usr/bin/env bash
# GPGSTACK_PRIVATE_NETNS=1 in a namespace with other interfaces than lo (as the
# variable would be if set by hand in a normal shell) must not be believed: both
# run-in-private-netns.sh and deploy/launch.sh make a private namespace instead.
# The test makes its own namespace and gives it a veth pair, the stand-in
# for the host's, so nothing here touches the host's network.
#   variable-is-not-trusted.sh SOURCE_DIR
set -euo pipefail
src=$1
if [[ "${GPGSTACK_INNER:-}" != 1 ]]; then
  exec unshare --net --map-root-user env GPGSTACK_INNER=1 "$0" "$@"
fi
ip link set lo up
ip link add gpgstack-fake type veth peer name gpgstack-peer
fail() { echo "FAIL: $*"; exit 1; }

seen=$(GPGSTACK_PRIVATE_NETNS=1 "$src/tests/netns/run-in-private-netns.sh" \
  sh -c '. "$0"; printf "[%s]" "$(other_interfaces)"' "$src/tests/netns/only-loopback.sh" \
  2>"$PWD/netns-note.txt")
[[ $seen == "[]" ]] || fail "the command saw other interfaces than lo: $seen"
grep -q "has other interfaces than lo (.*gpgstack-fake.*)" "$PWD/netns-note.txt" \
  || fail "no note about the interfaces: $(cat "$PWD/netns-note.txt")"
echo "ok: run-in-private-netns.sh made a private namespace despite GPGSTACK_PRIVATE_NETNS=1: $(cat "$PWD/netns-note.txt")"

# launch.sh: its usage error comes from inside the private namespace it made.
out=$(GPGSTACK_PRIVATE_NETNS=1 "$src/deploy/launch.sh" --no-such-option 2>&1 || true)
grep -q "has other interfaces than lo" <<<"$out" || fail "launch.sh trusted the variable: $out"
echo "ok: launch.sh re-entered a private namespace"

# Inside a real private namespace the variable short-cuts as before.
ip link del gpgstack-fake  # and its peer
seen=$(GPGSTACK_PRIVATE_NETNS=1 "$src/tests/netns/run-in-private-netns.sh" sh -c 'echo $$' 2>&1)
[[ $seen =~ ^[0-9]+$ ]] || fail "in a namespace with lo alone the runner did more than run the command: $seen"
echo "ok: with lo alone the runner runs the command where it is"
