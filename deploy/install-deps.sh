#!/usr/bin/env bash
# Installs every Debian package gpgstack needs, and only those that are missing.
# Idempotent: a second run finds nothing to do and does not touch apt at all.
# Works as root or through sudo. Debian 12 (bookworm) package names.
# --without-dds: only what a GPGSTACK_WITH_DDS=OFF build needs (no DDS vendors,
# fastddsgen, Java). Default: everything.
set -euo pipefail

with_dds=1
for arg in "$@"; do
  case $arg in
    --without-dds) with_dds=0 ;;
    *) echo "install-deps: unknown argument $arg (known: --without-dds)" >&2; exit 2 ;;
  esac
done

# Everything but DDS: the numerical libraries, their tools and tests.
base_packages=(
  # toolchain (ccache: the package test's second, DDS-less build of the same
  # libraries reuses the first build's objects)
  build-essential cmake ninja-build pkg-config git ccache
  # numerics
  libeigen3-dev
  # tests and benchmarks; the format check of the sources
  libgtest-dev libgmock-dev libbenchmark-dev clang-format
  # the fuzz tests (tests/fuzz): clang, and its runtimes of libFuzzer, ASan and UBSan
  clang libclang-rt-dev
  # command line, config files, logging
  libcli11-dev libyaml-cpp-dev libspdlog-dev
  # record files (Protobuf frames, zlib's CRC-32)
  libprotobuf-dev protobuf-compiler zlib1g-dev
)

# GPGSTACK_WITH_DDS (the default): libs/transport, idl/ and the DDS tests.
dds_packages=(
  # DDS: Cyclone DDS 0.10 (C API, idlc) and Fast DDS 2.9 (fastddsgen needs a JRE)
  cyclonedds-dev cyclonedds-tools
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools default-jre-headless
  # private network namespaces for the DDS tests (unshare, ip)
  util-linux iproute2
  # telemetry's /metrics endpoint, and the real Prometheus (promtool, a scrape)
  # and curl its test uses
  libcpp-httplib-dev prometheus curl
  # DDS Security's fleet PKI (deploy/make-fleet-pki.sh) and its tests
  openssl
)

packages=("${base_packages[@]}")
((with_dds)) && packages+=("${dds_packages[@]}")

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
  -o Dpkg::Use-Pty=0 "${missing[@]}" >/dev/null
echo "install-deps: done"
