#!/usr/bin/env bash
# The cost of DDS Security on vehicle-to-vehicle sharing: round trips of a car's
# shared parameters, secure (config/dds/secure-vehicle.yaml's plugins with a fresh
# development fleet) against plain, per vendor (Cyclone DDS, Fast DDS; the secure
# domain runs one vendor, config/dds/README.md), median and p99, and the time until
# two cars have matched. A benchmark, not a test: the figures depend on the
# machine and its load.
#
#   deploy/bench-v2v-security.sh [--count N] [--rounds R] [--build-dir DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
args=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --build-dir) build_dir=$2; shift 2 ;;
    --count|--rounds|--warmup|--match-timeout-s) args+=("$1" "$2"); shift 2 ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "bench-v2v-security: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
bench=$build_dir/libs/transport/bench/v2v_security_bench
[[ -x $bench ]] || { echo "bench-v2v-security: $bench is not built (run deploy/build.sh)" >&2; exit 2; }
fleet=$(mktemp -d)
trap 'rm -rf "$fleet"' EXIT
"$root/deploy/make-fleet-pki.sh" --out "$fleet/fleet" --vehicles red,yellow >/dev/null
"$root/tests/netns/run-in-private-netns.sh" "$bench" --fleet "$fleet/fleet" "${args[@]}"
