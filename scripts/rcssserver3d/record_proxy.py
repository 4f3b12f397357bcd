#!/usr/bin/env python3
"""Records the traffic of one NAO client with an rcssserver3d-compatible server as a trace in the
format of tests/fixtures/rcssserver3d/traces (its README, section 2): one JSON object per line,
{"cycle": k, "phase": P, "recv": <frame k>, "sent": <what the client sent before frame k+1>
[, "trainer": <monitor-port commands sent while frame k was the newest>]}. Cycle -1 (phase
"connect") holds what the client sent before the first frame; the last record (phase "end") has
"sent": null when the client closed after it.

It is a TCP proxy: point the client at --agent-port/--monitor-port and it forwards everything to
the server unchanged (framing: 4-byte big-endian length, then the payload), in both directions.
Monitor frames from the server are forwarded, not recorded.

  scripts/rcssserver3d/record_proxy.py --server-agent-port 3100 --server-monitor-port 3200 \
      --agent-port 3110 --monitor-port 3210 --out walk.jsonl &
  gaitswarm walk --host 127.0.0.1 --port 3110 --monitor-port 3210 --distance 15

Standard library only. Ends when the agent client disconnects (or after --timeout seconds of
silence).
"""
import argparse
import json
import selectors
import socket
import struct
import sys


class Framer:
    def __init__(self):
        self.buf = b""

    def feed(self, data):
        self.buf += data
        out = []
        while len(self.buf) >= 4:
            (n,) = struct.unpack(">I", self.buf[:4])
            if len(self.buf) < 4 + n:
                break
            out.append(self.buf[4:4 + n].decode("ascii", errors="replace"))
            self.buf = self.buf[4 + n:]
        return out


def listen(port):
    s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    s.bind(("127.0.0.1", port))
    s.listen(1)
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--server-host", default="127.0.0.1")
    ap.add_argument("--server-agent-port", type=int, default=3100)
    ap.add_argument("--server-monitor-port", type=int, default=3200)
    ap.add_argument("--agent-port", type=int, default=3110, help="port the client connects its NAO to")
    ap.add_argument("--monitor-port", type=int, default=3210, help="port the client sends trainer commands to")
    ap.add_argument("--out", required=True, help="trace file to write (JSON lines)")
    ap.add_argument("--timeout", type=float, default=60.0, help="give up after this many seconds of silence")
    ap.add_argument("--port-file", help="write 'ready' here once both ports listen")
    a = ap.parse_args()

    agent_l = listen(a.agent_port)
    mon_l = listen(a.monitor_port)
    if a.port_file:
        with open(a.port_file, "w") as f:
            f.write("ready\n")
    sel = selectors.DefaultSelector()
    sel.register(agent_l, selectors.EVENT_READ, "agent_listen")
    sel.register(mon_l, selectors.EVENT_READ, "mon_listen")
    peers = {}      # role -> socket
    framers = {}    # role -> Framer
    other = {"agent_client": "agent_server", "agent_server": "agent_client",
             "mon_client": "mon_server", "mon_server": "mon_client"}
    records = [{"cycle": -1, "phase": "connect", "recv": None, "sent": ""}]
    done = False

    def connect_upstream(role, port):
        u = socket.create_connection((a.server_host, port), timeout=10)
        u.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        u.setblocking(True)
        peers[role] = u
        framers[role] = Framer()
        sel.register(u, selectors.EVENT_READ, role)

    while not done:
        events = sel.select(timeout=a.timeout)
        if not events:
            print("record_proxy: no traffic for %.0f s; stopping" % a.timeout, file=sys.stderr)
            break
        for key, _ in events:
            role = key.data
            if role in ("agent_listen", "mon_listen"):
                c, _ = key.fileobj.accept()
                c.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
                client = "agent_client" if role == "agent_listen" else "mon_client"
                if client in peers:  # one client of each kind
                    c.close()
                    continue
                peers[client] = c
                framers[client] = Framer()
                sel.register(c, selectors.EVENT_READ, client)
                connect_upstream(other[client],
                                 a.server_agent_port if client == "agent_client" else a.server_monitor_port)
                continue
            data = key.fileobj.recv(1 << 16)
            if not data:
                if role.startswith("agent"):
                    done = True
                    break
                for r in (role, other[role]):
                    if r in peers:
                        sel.unregister(peers[r])
                        peers.pop(r).close()
                continue
            peer = peers.get(other[role])
            if peer is not None:
                peer.sendall(data)
            for msg in framers[role].feed(data):
                if role == "agent_server":
                    records.append({"cycle": records[-1]["cycle"] + 1, "phase": "run", "recv": msg, "sent": ""})
                elif role == "agent_client":
                    records[-1]["sent"] += msg
                elif role == "mon_client":
                    records[-1]["trainer"] = records[-1].get("trainer", "") + msg
    for s in list(peers.values()):
        s.close()
    if len(records) > 1:
        records[-1]["phase"] = "end"
    for r in records:
        if r["sent"] == "":
            r["sent"] = None
    with open(a.out, "w") as f:
        for r in records:
            f.write(json.dumps(r, separators=(",", ":")) + "\n")
    print("record_proxy: %d frames written to %s" % (len(records) - 1, a.out), file=sys.stderr)


if __name__ == "__main__":
    main()
