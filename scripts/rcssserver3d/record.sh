#!/usr/bin/env bash
# Records one closed-loop gaitswarm client (`walk`, `eval`, `probe`) against a real rcssserver3d
# as a fixture trace
# (tests/fixtures/rcssserver3d/README.md, section 2): a fresh server from the launcher in
# $GAITSWARM_RCSSSERVER3D (default scripts/rcssserver3d/launch), record_proxy.py between it and
# the client, the trace written to OUT. The client gets --host/--port/--monitor-port appended.
#
# usage: scripts/rcssserver3d/record.sh GAITSWARM_BINARY OUT.jsonl COMMAND [options...]
#   scripts/rcssserver3d/record.sh build/release/bin/gaitswarm walk_default.jsonl walk --distance 15
#   scripts/rcssserver3d/record.sh build/release/bin/gaitswarm eval1.jsonl eval --trials 1
set -euo pipefail
bin=${1:?gaitswarm binary}
out=${2:?output trace}
shift 2
here=$(cd "$(dirname "$0")" && pwd)
free_ports() {
  python3 -c 'import socket
s = [socket.socket() for _ in range(4)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])'
}
read -r sa sm pa pm < <(free_ports)
"${GAITSWARM_RCSSSERVER3D:-$here/launch}" --agent-port "$sa" --server-port "$sm" > /dev/null 2>&1 &
server=$!
trap 'kill -INT "$server" 2> /dev/null || true; wait "$server" 2> /dev/null || true' EXIT
for _ in $(seq 300); do (exec 3<> "/dev/tcp/127.0.0.1/$sa") 2> /dev/null && break; sleep 0.05; done
ready=$(mktemp)
rm -f "$ready"
python3 "$here/record_proxy.py" --server-agent-port "$sa" --server-monitor-port "$sm" \
  --agent-port "$pa" --monitor-port "$pm" --out "$out" --port-file "$ready" &
proxy=$!
for _ in $(seq 200); do [ -f "$ready" ] && break; sleep 0.05; done
rm -f "$ready"
status=0
"$bin" --log-level warn "$@" --host 127.0.0.1 --port "$pa" --monitor-port "$pm" || status=$?
wait "$proxy"
exit "$status"
