#!/usr/bin/env bash
# Telemetry's /metrics endpoint checked with Debian's Prometheus tools: during a
# realtime run of the services (launch.sh, courteous merging run, 30 steps), the
# exposition passes `promtool check metrics`, and a real Prometheus server, started
# here on loopback, scrapes it and answers a query for the solved plans. Runs in a
# private network namespace (its own loopback and ports).
#   telemetry-prometheus.sh SOURCE_DIR BUILD_DIR OUT_DIR
set -euo pipefail
src=$1 build=$2 out=$3
if [[ "${GPGSTACK_PRIVATE_NETNS:-}" != 1 ]]; then
  exec "$src/tests/netns/run-in-private-netns.sh" "$0" "$@"
fi
for tool in prometheus promtool curl; do
  command -v $tool >/dev/null || { echo "needs $tool (deploy/install-deps.sh installs it)"; exit 1; }
done
rm -rf "$out"
mkdir -p "$out"
port=9464 prom_port=9090
cat >"$out/prometheus.yml" <<YAML
global: {scrape_interval: 1s, scrape_timeout: 1s}
scrape_configs:
  - job_name: gpgstack
    static_configs: [{targets: ['127.0.0.1:$port']}]
YAML
promtool check config "$out/prometheus.yml" >/dev/null
prometheus --config.file="$out/prometheus.yml" --storage.tsdb.path="$out/tsdb" \
  --web.listen-address="127.0.0.1:$prom_port" >"$out/prometheus.log" 2>&1 &
prom=$!
"$src/deploy/launch.sh" --build-dir "$build" --out "$out/run" --clock realtime --steps 30 \
  --human courteous --belief courteous --learning learning --dds cyclonedds \
  --telemetry-arg=--http-port=$port >"$out/launch.log" 2>&1 &
launch=$!
cleanup() { kill "$launch" "$prom" 2>/dev/null || true; wait 2>/dev/null || true; }
trap cleanup EXIT
status=0
fail() { echo "FAIL: $*"; status=1; }

# 1. The exposition, fetched once plans and the services' figures are in, passes promtool.
metrics=""
for _ in $(seq 150); do
  if curl -sf "http://127.0.0.1:$port/metrics" >"$out/metrics.txt" 2>/dev/null &&
    grep -Eq '^gpgstack_plans_total\{vehicle="red",status="solved"\} [1-9]' "$out/metrics.txt" &&
    grep -q '^gpgstack_service_figure{service="planner/red"' "$out/metrics.txt"; then
    metrics=ok
    break
  fi
  sleep 0.1
done
if [[ $metrics == ok ]]; then
  if promtool check metrics <"$out/metrics.txt" >"$out/promtool.txt" 2>&1; then
    echo "ok: promtool check metrics ($(grep -vc '^#' "$out/metrics.txt") samples)"
  else
    fail "promtool check metrics:"; cat "$out/promtool.txt"
  fi
  for family in gpgstack_latency_seconds gpgstack_solve_seconds gpgstack_learning_seconds \
    gpgstack_plans_total gpgstack_service_figure; do
    grep -q "^$family" "$out/metrics.txt" && echo "ok: $family exposed" || fail "no $family"
  done
else
  fail "no /metrics with solved plans on 127.0.0.1:$port within 15 s"; tail -5 "$out/launch.log"
fi

# 2. A real Prometheus server scrapes it: the query answers with the solved plans.
answer=""
for _ in $(seq 60); do
  answer=$(promtool query instant "http://127.0.0.1:$prom_port" \
    'gpgstack_plans_total{status="solved",vehicle="red"}' 2>/dev/null || true)
  [[ "$answer" =~ =\>\ ([1-9][0-9]*) ]] && break
  answer=""
  sleep 0.25
done
if [[ -n "$answer" ]]; then echo "ok: Prometheus scraped telemetry: $answer"
else fail "Prometheus did not scrape gpgstack_plans_total (see $out/prometheus.log)"; fi
up=$(promtool query instant "http://127.0.0.1:$prom_port" 'up{job="gpgstack"}' 2>/dev/null || true)
[[ "$up" =~ =\>\ 1 ]] && echo "ok: target up" || fail "target not up: $up"

# 3. The run completes, and telemetry's report and record are in its folder.
if wait "$launch"; then echo "ok: run completed"; else fail "launch failed:"; tail -5 "$out/launch.log"; fi
run=$out/run/courteous-courteous-learning
for f in report/report.txt report/latency.yaml report/latency.svg report/trajectories.svg record.gpgrec; do
  [[ -s $run/$f ]] && echo "ok: $f written" || fail "no $f"
done
exit $status
