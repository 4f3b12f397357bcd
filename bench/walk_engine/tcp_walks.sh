#!/usr/bin/env bash
# N straight walks of `gaitswarm walk` over TCP, each against a fresh `gaitswarm sim --training`,
# beam yaw spread over -10..10 deg and y over -0.05..0.05 m; prints one line per walk and a summary
# (reached, falls, stopped standing, mean / min / max speed to the stop request). Optional env WRAP prefixes the walk client (for example
# WRAP="strace -f -o /dev/null" to run it about ten times slower: the walk must not change);
# PARAMS names the gait file (default: the walk's default). Physics "rcssserver3d" walks against a
# real rcssserver3d started by the launcher in $GAITSWARM_RCSSSERVER3D (default
# scripts/rcssserver3d/launch) on free ports, a fresh server per walk.
# usage: bench/walk_engine/tcp_walks.sh BUILD_DIR [fast|exact|rcssserver3d] [N] [DISTANCE]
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
  if [ "$physics" = rcssserver3d ]; then
    read -r ap mp < <(python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
    "${GAITSWARM_RCSSSERVER3D:-scripts/rcssserver3d/launch}" --agent-port "$ap" --server-port "$mp" \
      > "$tmp/server_$i.log" 2>&1 &
    sim=$!
    for _ in $(seq 300); do (exec 3<> "/dev/tcp/127.0.0.1/$ap") 2> /dev/null && break; sleep 0.05; done
  else
    "$bin" --log-level warn sim --physics "$physics" --training --agent-port 0 --server-port 0 \
      --port-file "$ports" > /dev/null &
    sim=$!
    for _ in $(seq 200); do [ -f "$ports" ] && break; sleep 0.05; done
    ap=$(sed 's/.*"agent_port":\([0-9]*\).*/\1/' "$ports")
    mp=$(sed 's/.*"monitor_port":\([0-9]*\).*/\1/' "$ports")
  fi
  ${WRAP:-} "$bin" --log-level warn walk --host 127.0.0.1 --port "$ap" --monitor-port "$mp" \
    ${PARAMS:+--params "$PARAMS"} --distance "$distance" --time 60 --start-yaw "$yaw" --start-y "$y" \
    --json "$tmp/w_$i.json" 2> "$tmp/walk_$i.err" > /dev/null || true
  [ -f "$tmp/w_$i.json" ] || { echo "walk $i: no result: $(tail -c 300 "$tmp/walk_$i.err")" >&2; echo '{"distance_m":0,"error":true}' > "$tmp/w_$i.json"; }
  kill -INT "$sim" 2>/dev/null || true; wait "$sim" 2>/dev/null || true
  echo "walk $i yaw $yaw y $y $(tr -d ' \n' < "$tmp/w_$i.json")"
done | tee "$tmp/all.txt"
awk -v d="$distance" '{ s = $0; gsub(/.*"distance_m":/, "", s); dist = s + 0
       f = ($0 ~ /"fell":true/); s = $0; gsub(/.*"speed_mps":/, "", s); v = s + 0
       n++; falls += f; if (dist >= d) { r++; sum += v; if (r == 1 || v < lo) lo = v; if (r == 1 || v > hi) hi = v }
       errors += ($0 ~ /"error":true/); stood += ($0 ~ /"stopped_standing":true/) }
     END { printf "summary walks %d reached %d falls %d stopped_standing %d errors %d mean_speed_mps %.4f min %.4f max %.4f\n",
           n, r, falls, stood, errors, r ? sum / r : 0, lo, hi }' "$tmp/all.txt"
