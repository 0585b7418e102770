#!/bin/sh
# Runs a command inside a private network namespace whose only interface is
# loopback (brought up here), so that nothing a DDS participant sends can leave
# the machine, whatever its configuration. Every test and benchmark that starts a
# DDS participant runs through this (CMake sets it as the test executor).
#
#   tests/netns/run-in-private-netns.sh COMMAND [ARGS...]
#
# Uses a user namespace (--map-root-user), so it needs no root, only unprivileged
# user namespaces (on by default on Debian 12).
set -eu
if [ "$#" -eq 0 ]; then
  echo "usage: $0 COMMAND [ARGS...]" >&2
  exit 2
fi
if [ "${GPGSTACK_PRIVATE_NETNS:-}" = 1 ]; then
  exec "$@"  # already inside one
fi
if ! command -v unshare >/dev/null 2>&1 || ! command -v ip >/dev/null 2>&1; then
  echo "$0: needs unshare (util-linux) and ip (iproute2); run deploy/install-deps.sh" >&2
  exit 2
fi
exec unshare --net --map-root-user sh -c '
  ip link set lo up || { echo "run-in-private-netns: cannot bring up lo" >&2; exit 2; }
  GPGSTACK_PRIVATE_NETNS=1 exec "$@"' run-in-private-netns "$@"
