#!/bin/sh
# Runs a command inside a private network namespace whose only interface is
# loopback (brought up here), so that nothing a DDS participant sends can leave
# the machine, whatever its configuration. Every test and benchmark that starts a
# DDS participant runs through this (CMake sets it as the test executor).
#
#   tests/netns/run-in-private-netns.sh COMMAND [ARGS...]
#
# As root it makes only the network namespace, so that the command keeps root's
# privileges (SCHED_FIFO for --realtime-priority, mlockall); otherwise it uses a
# user namespace (--map-root-user), which needs no root, only unprivileged user
# namespaces (on by default on Debian 12), and grants no real-time scheduling.
set -eu
if [ "$#" -eq 0 ]; then
  echo "usage: $0 COMMAND [ARGS...]" >&2
  exit 2
fi
. "$(dirname "$0")/only-loopback.sh"
if [ "${GPGSTACK_PRIVATE_NETNS:-}" = 1 ]; then
  only_loopback && exec "$@"  # already inside one
  echo "$0: GPGSTACK_PRIVATE_NETNS=1, but this network namespace has other interfaces than lo ($(other_interfaces)): making a private one" >&2
fi
if ! command -v unshare >/dev/null 2>&1 || ! command -v ip >/dev/null 2>&1; then
  echo "$0: needs unshare (util-linux) and ip (iproute2); run deploy/install-deps.sh" >&2
  exit 2
fi
user_ns=--map-root-user
[ "$(id -u)" = 0 ] && user_ns=
exec unshare --net $user_ns sh -c '
  ip link set lo up || { echo "run-in-private-netns: cannot bring up lo" >&2; exit 2; }
  GPGSTACK_PRIVATE_NETNS=1 exec "$@"' run-in-private-netns "$@"
