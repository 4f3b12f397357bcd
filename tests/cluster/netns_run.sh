#!/usr/bin/env bash
# Multi-host training on one machine: Linux network namespaces stand in for the hosts of a LAN.
#
#   host m   10.87.0.1   gaitswarm master
#   host g0  10.87.0.10  gaitswarm swap --group 0, its agents, one gaitswarm sim per agent
#   host g1  10.87.0.11  gaitswarm swap --group 1, the same
#
# The hosts are joined by a bridge that lives in a fourth namespace (the "switch"), so the
# machine's own network namespace is never touched. Every daemon binds its host's address (no
# 127.0.0.1 anywhere: the master's swaps come from 10.87.0.1x, which the test checks), the
# master's port reaches the group hosts through a port file as it would through a shared
# directory, every host has its own copy of the token file (mode 0600) and its own state
# directory. When the run ends, the groups' journals are copied to the master's run directory
# and merged with `gaitswarm history`, as docs/cluster.md tells users to do.
#
# Two trainings run end to end: rastrigin10 (2 groups x 3 agents, no simulator) and a short gait
# training (2 groups x 2 agents, F1 10 s episode, fast physics). Checked: best.json (stop reason,
# the evaluation count stops at the budget: at the first exchange that reaches it), the exchange
# log (an lbest of every group in every exchange), history.csv (one row per journaled
# evaluation, as many as the master counted, rows from every group), and that each group's swap
# joined from its own host's address.
#
# Usage: netns_run.sh GAITSWARM_BINARY SOURCE_DIR
# Exit:  0 passed, 1 failed, 77 skipped (not root, or network namespaces not permitted here).
set -uo pipefail

bin=${1:?usage: netns_run.sh GAITSWARM_BINARY SOURCE_DIR}
src=${2:?usage: netns_run.sh GAITSWARM_BINARY SOURCE_DIR}
bin=$(readlink -f "$bin")
src=$(readlink -f "$src")

skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; failed=1; }
[ "$(id -u)" -eq 0 ] || skip "network namespaces need root (run as root to test the multi-host topology)"
command -v ip >/dev/null || skip "no 'ip' (iproute2) on this machine"
command -v jq >/dev/null || skip "no jq on this machine (scripts/install-deps.sh installs it)"

# Unique per run: parallel test runs, and other network-namespace tests on this machine, never
# see each other's namespaces.
prefix="gsw$$"
sw="${prefix}sw"
hosts=(m g0 g1)
declare -A addr=([m]=10.87.0.1 [g0]=10.87.0.10 [g1]=10.87.0.11)
work=$(mktemp -d "${TMPDIR:-/tmp}/gaitswarm_netns.XXXXXX")
pids=()
failed=0
created=()

cleanup() {
  local rc=$?
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$p" 2>/dev/null
    wait "$p" 2>/dev/null
  done
  # Anything still inside our namespaces was started by this script.
  for ns in "${created[@]}"; do
    for p in $(ip netns pids "$ns" 2>/dev/null); do kill -KILL "$p" 2>/dev/null; done
    ip netns del "$ns" 2>/dev/null
  done
  if [ "$rc" -eq 0 ] || [ "$rc" -eq 77 ]; then rm -rf "$work"; else echo "kept for inspection: $work"; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# ---- the network -------------------------------------------------------------------------------
ip netns add "$sw" 2>/dev/null || skip "ip netns add is not permitted here"
created+=("$sw")
ip -n "$sw" link add br0 type bridge 2>/dev/null || skip "no bridge device in a network namespace here"
ip -n "$sw" link set br0 up
for h in "${hosts[@]}"; do
  ns="${prefix}$h"
  ip netns add "$ns" || { echo "FAILED: ip netns add $ns"; exit 1; }
  created+=("$ns")
  # The veth pair is created directly inside the two namespaces: no name in the machine's own.
  ip link add eth0 netns "$ns" type veth peer name "p$h" netns "$sw" || { echo "FAILED: veth for $h"; exit 1; }
  ip -n "$sw" link set "p$h" master br0 up
  ip -n "$ns" addr add "${addr[$h]}/24" dev eth0
  ip -n "$ns" link set eth0 up
  ip -n "$ns" link set lo up
done
echo "hosts: m=${addr[m]} g0=${addr[g0]} g1=${addr[g1]} (namespaces ${prefix}*)"

# ---- helpers -----------------------------------------------------------------------------------
# on_host HOST DIR LOG CMD...: starts CMD in HOST's namespace, working directory DIR (the host's
# own disk), stdout+stderr to LOG; the pid (of CMD itself: ip netns exec execs it) in $last_pid.
on_host() {
  local h=$1 dir=$2 log=$3
  shift 3
  (cd "$dir" && exec ip netns exec "${prefix}$h" env -u GAITSWARM_TOKEN GAITSWARM_CONFIG_DIR="$src/configs" "$@") \
    >"$log" 2>&1 &
  last_pid=$!
  pids+=("$last_pid")
}

# wait_file FILE PID SECONDS: until FILE is non-empty; fails if PID exits first or on time-out.
wait_file() {
  local f=$1 pid=$2 t=$3
  local deadline=$((SECONDS + t))
  while [ ! -s "$f" ]; do
    kill -0 "$pid" 2>/dev/null || { fail "process $pid exited before writing $f"; return 1; }
    [ "$SECONDS" -lt "$deadline" ] || { fail "no $f after ${t} s"; return 1; }
    sleep 0.05
  done
  # a port file is written atomically; a JSON port file may still be in flight: wait for it to parse
  while ! jq -e . "$f" >/dev/null 2>&1; do
    [ "$SECONDS" -lt "$deadline" ] || { fail "$f does not parse"; return 1; }
    sleep 0.05
  done
}

# wait_exit PID SECONDS: the process's exit status, 124 on time-out.
wait_exit() {
  local pid=$1 t=$2
  local deadline=$((SECONDS + t))
  while kill -0 "$pid" 2>/dev/null; do
    # a zombie still answers kill -0; `wait` below reaps it
    [ "$(ps -o stat= -p "$pid" 2>/dev/null | cut -c1)" = Z ] && break
    [ "$SECONDS" -lt "$deadline" ] || return 124
    sleep 0.05
  done
  wait "$pid"
}

# ---- one training across the hosts -------------------------------------------------------------
# train NAME CONFIG_JSON
train() {
  local name=$1 cfg_json=$2
  local run="$work/$name"
  local groups agents budget gait t0
  groups=$(jq -r .swarm.groups <<<"$cfg_json")
  agents=$(jq -r .swarm.agents_per_group <<<"$cfg_json")
  budget=$(jq -r .max_evaluations <<<"$cfg_json")
  gait=$([ "$(jq -r .objective.function <<<"$cfg_json")" = gait ] && echo 1 || echo 0)
  t0=$SECONDS
  echo "== $name: $groups groups x $agents agents, budget $budget"
  mkdir -p "$run/m" "$run/g0" "$run/g1"
  # One token, the same file on every host, readable by its owner only.
  (umask 077 && head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' >"$run/m/token")
  for h in g0 g1; do cp -p "$run/m/token" "$run/$h/token"; done
  echo "$cfg_json" >"$run/m/config.json"

  on_host m "$run/m" "$run/m/master.log" "$bin" master --config "$run/m/config.json" --out "$run/m" \
    --listen "${addr[m]}:0" --port-file "$run/m/master.port" --token-file "$run/m/token"
  local master_pid=$last_pid
  wait_file "$run/m/master.port" "$master_pid" 20 || return
  local master_at
  master_at="${addr[m]}:$(cat "$run/m/master.port")"

  local -a swap_pids=() agent_pids=() sim_pids=()
  local g i h dir
  for ((g = 0; g < groups; g++)); do
    h="g$g"
    dir="$run/$h"
    on_host "$h" "$dir" "$dir/swap.log" "$bin" swap --master "$master_at" --group "$g" \
      --listen "${addr[$h]}:0" --state-dir "$dir" --port-file "$dir/swap.port" --retry 20 --token-file "$dir/token"
    swap_pids+=("$last_pid")
    if [ "$gait" = 1 ]; then
      for ((i = 0; i < agents; i++)); do
        on_host "$h" "$dir" "$dir/sim$i.log" "$bin" sim --training --physics fast --host "${addr[$h]}" \
          --agent-port 0 --server-port 0 --port-file "$dir/sim$i.ports.json" --seed $((100 * g + i + 1))
        sim_pids+=("$last_pid")
      done
    fi
  done
  local s=0
  for ((g = 0; g < groups; g++)); do
    h="g$g"
    dir="$run/$h"
    wait_file "$dir/swap.port" "${swap_pids[$g]}" 20 || return
    for ((i = 0; i < agents; i++)); do
      local sim_args=()
      if [ "$gait" = 1 ]; then
        wait_file "$dir/sim$i.ports.json" "${sim_pids[$s]}" 20 || return
        s=$((s + 1))
        sim_args=(--host "${addr[$h]}" --port "$(jq -r .agent_port "$dir/sim$i.ports.json")"
          --monitor-port "$(jq -r .monitor_port "$dir/sim$i.ports.json")")
      fi
      on_host "$h" "$dir" "$dir/agent$i.log" "$bin" agent --swap "${addr[$h]}:$(cat "$dir/swap.port")" \
        "${sim_args[@]}" --retry 20 --token-file "$dir/token"
      agent_pids+=("$last_pid")
    done
  done

  local rc
  wait_exit "$master_pid" 90
  rc=$?
  [ "$rc" -eq 0 ] || { fail "$name: master exit $rc (124 = time-out); log:"; tail -20 "$run/m/master.log"; return; }
  for p in "${swap_pids[@]}" "${agent_pids[@]}"; do
    wait_exit "$p" 30
    rc=$?
    [ "$rc" -eq 0 ] || fail "$name: process $p (swap or agent) exit $rc"
  done
  for p in "${sim_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${sim_pids[@]}"; do wait_exit "$p" 10 >/dev/null; done
  local wall=$((SECONDS - t0))

  # Gather the groups' journals on the master's host and merge them.
  for ((g = 0; g < groups; g++)); do cp "$run/g$g/evaluations_g$g.jsonl" "$run/m/"; done
  ip netns exec "${prefix}m" env GAITSWARM_CONFIG_DIR="$src/configs" "$bin" history "$run/m" \
    >"$run/m/history.log" 2>&1 || { fail "$name: gaitswarm history failed"; cat "$run/m/history.log"; return; }

  # ---- checks ----
  local best="$run/m/best.json"
  [ -s "$best" ] || { fail "$name: no best.json"; return; }
  [ "$(jq -r .stop_reason "$best")" = "evaluation budget" ] || fail "$name: stop_reason $(jq -c .stop_reason "$best")"
  # The master stops at the first exchange that reaches the budget; evaluations are counted
  # per exchange (G*K*P of them, less the particles that left the box and were not evaluated).
  local evals per_exchange
  evals=$(jq -r .evaluations "$best")
  per_exchange=$((groups * agents * $(jq -r .swarm.exchange_period <<<"$cfg_json")))
  [ "$evals" -ge "$budget" ] && [ "$evals" -lt $((budget + per_exchange)) ] ||
    fail "$name: $evals evaluations for a budget of $budget (exchanges of $per_exchange)"
  jq -e '.cost | type == "number"' "$best" >/dev/null || fail "$name: best cost $(jq -c .cost "$best")"
  local exchanges
  exchanges=$(wc -l <"$run/m/exchanges.jsonl")
  [ "$exchanges" -ge 1 ] || fail "$name: empty exchange log"
  jq -e --argjson g "$groups" 'select((.lbest_costs | length) != $g)' "$run/m/exchanges.jsonl" >/dev/null &&
    fail "$name: an exchange without an lbest from every group"
  local journaled rows
  journaled=$(cat "$run"/m/evaluations_g*.jsonl | jq -s 'map(select(.evaluated)) | length')
  rows=$(($(wc -l <"$run/m/history.csv") - 1))
  [ "$rows" -eq "$journaled" ] || fail "$name: history.csv has $rows rows, the journals $journaled evaluations"
  [ "$rows" -eq "$evals" ] || fail "$name: history.csv has $rows rows, the master counted $evals evaluations"
  for ((g = 0; g < groups; g++)); do
    local n
    n=$(awk -F, -v g="$g" 'NR > 1 && $2 == g' "$run/m/history.csv" | wc -l)
    [ "$n" -ge 1 ] || fail "$name: no history row from group $g"
    grep -q "swap of group $g joined from ${addr[g$g]}" "$run/m/master.log" ||
      fail "$name: group $g did not join from its host ${addr[g$g]}"
  done
  if [ "$gait" = 1 ]; then
    [ "$(jq '.parameters | length' "$best")" = 13 ] || fail "$name: best.json has $(jq '.parameters | length' "$best") parameters"
    head -1 "$run/m/history.csv" | grep -q step_length || fail "$name: history.csv header lacks the gait parameters"
    head -1 "$run/m/history.csv" | grep -q distance_m || fail "$name: history.csv header lacks the episode metrics"
  fi
  echo "$name: ${wall} s wall, $(jq .evaluations "$best") evaluations, $exchanges exchanges, best cost $(jq .cost "$best"), $rows history rows"
}

train rastrigin '{"algorithm": "pclpso", "objective": {"function": "rastrigin", "dimension": 10},
  "max_evaluations": 1200, "seed": 5,
  "swarm": {"groups": 2, "agents_per_group": 3, "exchange_period": 5},
  "distributed": {"retry_s": 20}}'
[ "$failed" -eq 0 ] || exit 1
train gait '{"algorithm": "pclpso",
  "objective": {"function": "gait", "parameter_space": "configs/walk/parameters.json",
                "base": "configs/walk/default.json", "fitness": "configs/fitness/f1.json", "init_spread": 0.05},
  "max_evaluations": 16, "seed": 3,
  "swarm": {"groups": 2, "agents_per_group": 2, "exchange_period": 1},
  "simulator": {"physics": "fast"},
  "distributed": {"retry_s": 20}}'
[ "$failed" -eq 0 ] || exit 1
echo "PASSED: multi-host training over network namespaces"
