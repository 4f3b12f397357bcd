#!/usr/bin/env bash
# N straight walks of `gaitswarm walk` over TCP, each against a fresh `gaitswarm sim --training`,
# beam yaw spread over -10..10 deg and y over -0.05..0.05 m; prints one line per walk and a summary
# (reached, falls, mean / min / max speed). Optional env WRAP prefixes the walk client (for example
# WRAP="strace -f -o /dev/null" to run it about ten times slower: the walk must not change).
# usage: bench/walk_engine/tcp_walks.sh BUILD_DIR [fast|exact] [N] [DISTANCE]
set -euo pipefail
build=${1:?build directory}
physics=${2:-fast}
n=${3:-20}
distance=${4:-15}
bin="$build/bin/gaitswarm"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for i in $(seq 0 $((n - 1))); do
  yaw=$(awk -v i="$i" -v n="$n" 'BEGIN { printf "%.3f", (n > 1 ? -10 + 20 * i / (n - 1) : 0) }')
  y=$(awk -v i="$i" -v n="$n" 'BEGIN { printf "%.4f", (n > 1 ? 0.05 - 0.1 * i / (n - 1) : 0) }')
  ports="$tmp/ports_$i.json"
  "$bin" --log-level warn sim --physics "$physics" --training --agent-port 0 --server-port 0 \
    --port-file "$ports" > /dev/null &
  sim=$!
  for _ in $(seq 200); do [ -f "$ports" ] && break; sleep 0.05; done
  ap=$(sed 's/.*"agent_port":\([0-9]*\).*/\1/' "$ports")
  mp=$(sed 's/.*"monitor_port":\([0-9]*\).*/\1/' "$ports")
  ${WRAP:-} "$bin" --log-level warn walk --host 127.0.0.1 --port "$ap" --monitor-port "$mp" \
    --distance "$distance" --time 60 --start-yaw "$yaw" --start-y "$y" --json "$tmp/w_$i.json" \
    > /dev/null 2>&1 || true
  kill "$sim"; wait "$sim" 2>/dev/null || true
  echo "walk $i yaw $yaw y $y $(tr -d ' \n' < "$tmp/w_$i.json")"
done | tee "$tmp/all.txt"
awk -v d="$distance" '{ s = $0; gsub(/.*"distance_m":/, "", s); dist = s + 0
       f = ($0 ~ /"fell":true/); s = $0; gsub(/.*"speed_mps":/, "", s); v = s + 0
       n++; falls += f; if (dist >= d) { r++; sum += v; if (r == 1 || v < lo) lo = v; if (r == 1 || v > hi) hi = v } }
     END { printf "summary walks %d reached %d falls %d mean_speed_mps %.4f min %.4f max %.4f\n",
           n, r, falls, r ? sum / r : 0, lo, hi }' "$tmp/all.txt"
