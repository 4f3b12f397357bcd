#!/usr/bin/env bash
# One gaitswarm training on a Slurm allocation: one job step per role (docs/cluster.md).
#
#   sbatch --nodes=N --ntasks=T [--exclusive] scripts/slurm/gaitswarm.sbatch CONFIG RUN_DIR
#
#   CONFIG   run config (configs/*.json schema; its swarm.groups G and agents_per_group K size
#            the job)
#   RUN_DIR  run directory on a file system every node shares (the master's --out, the swaps'
#            --state-dir, port files, logs/). Submitting again with the same RUN_DIR resumes
#            the run from its checkpoints.
#
# Layout (steps started with `srun --exact`, one CPU each unless said otherwise):
#   master        on the first node of the allocation
#   swap g        on node g mod N (one group per node when N = G)
#   agent g.i     beside its swap, each with its own simulator in the same step (a
#                 `gaitswarm sim` on 127.0.0.1, or the config's rcssserver3d); gait runs only
#   T must be at least 1 + G + G*K (also for benchmark functions, whose agents run without a
#   simulator). With --exclusive every CPU of a node is the job's and the placement always fits.
#
# How the roles find each other: the master binds its node's address (Slurm's NodeAddr) and
# writes its port to RUN_DIR/master.port; each swap binds its node's address and writes
# RUN_DIR/swap_g<G>.port; the agents read it. The shared secret is $GAITSWARM_TOKEN_FILE, else
# RUN_DIR/token (created with mode 0600 on first submission); never on a command line.
#
# Environment:
#   GAITSWARM             the gaitswarm executable (default: `gaitswarm` on PATH)
#   GAITSWARM_TOKEN_FILE  shared secret file (default RUN_DIR/token)
#   GAITSWARM_MASTER_PORT fixed master port (default 0 = any free port; set it behind a firewall)
#   GAITSWARM_SWAP_PORT   fixed swap port; swap g listens on GAITSWARM_SWAP_PORT + g (default any)
#   GAITSWARM_CONFIG_DIR  where configs/ is installed on the nodes (docs/training.md)
#   GAITSWARM_SRUN_OPTS   extra options for every srun (e.g. "--mem-per-cpu=2G")
#
#SBATCH --job-name=gaitswarm
#SBATCH --output=gaitswarm-%j.out
#SBATCH --time=04:00:00
set -uo pipefail

usage() { echo "usage: sbatch [options] gaitswarm.sbatch CONFIG RUN_DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
config=$(readlink -f "$1")
run=$(readlink -m "$2")
gs=${GAITSWARM:-$(command -v gaitswarm || true)}
{ [ -n "$gs" ] && [ -x "$gs" ]; } || { echo "gaitswarm not found: set GAITSWARM=/path/to/gaitswarm" >&2; exit 2; }
[ -n "${SLURM_JOB_ID:-}" ] || { echo "not inside a Slurm job: submit with sbatch" >&2; exit 2; }
# A run being resumed keeps the config it started with.
if [ -f "$run/master.json" ] && [ -f "$run/config.json" ]; then config="$run/config.json"; fi

# A value of the config (jq, else python3).
json_get() {
  if command -v jq >/dev/null; then
    jq -r "$1 // empty" "$config"
  else
    python3 - "$config" "$1" <<'EOF'
import json, sys
v = json.load(open(sys.argv[1]))
for k in sys.argv[2].lstrip(".").split("."):
    v = v.get(k) if isinstance(v, dict) else None
print("" if v is None else v)
EOF
  fi
}
groups=$(json_get .swarm.groups)
agents=$(json_get .swarm.agents_per_group)
objective=$(json_get .objective.function)
physics=$(json_get .simulator.physics)
physics=${physics:-fast}
rcss=$(json_get .simulator.rcssserver3d)
{ [ -n "$groups" ] && [ -n "$agents" ]; } || { echo "$config: no swarm.groups / swarm.agents_per_group" >&2; exit 2; }

mapfile -t nodes < <(scontrol show hostnames "$SLURM_JOB_NODELIST")
n_nodes=${#nodes[@]}
needed=$((1 + groups + groups * agents))
if [ "${SLURM_NTASKS:-0}" -lt "$needed" ]; then
  echo "this run needs $needed tasks (1 master + $groups swaps + $((groups * agents)) agents): sbatch --ntasks=$needed" >&2
  exit 2
fi

# The IPv4 address other nodes reach NODE at: Slurm's NodeAddr, resolved.
node_ip() {
  local a
  a=$(scontrol show node "$1" -o | tr ' ' '\n' | sed -n 's/^NodeAddr=//p')
  a=${a:-$1}
  if [[ $a =~ ^[0-9.]+$ ]]; then echo "$a"; else getent ahostsv4 "$a" | awk 'NR == 1 { print $1 }'; fi
}

mkdir -p "$run/logs"
resume=()
if [ -f "$run/master.json" ]; then
  stopped=$(grep -o '"stopped":"[^"]*"' "$run/master.json" | cut -d'"' -f4)
  if [ -n "$stopped" ] && [ "$stopped" != interrupted ]; then
    echo "the run in $run has finished already ($stopped); nothing to resume"
    [ -f "$run/history.csv" ] || "$gs" history "$run"
    exit
  fi
  resume=(--resume)
  echo "resuming the run in $run"
else
  cp "$config" "$run/config.json"
fi
config="$run/config.json"
token=${GAITSWARM_TOKEN_FILE:-$run/token}
if [ ! -s "$token" ]; then
  (umask 077 && head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' >"$token")
fi
unset GAITSWARM_TOKEN  # the file is the one secret every step uses

# srun_step NODE NAME CMD...: one job step of one task on NODE, output in RUN_DIR/logs/NAME.log.
step_pids=()
srun_step() {
  local node=$1 name=$2
  shift 2
  # shellcheck disable=SC2086
  srun --nodes=1 --ntasks=1 --cpus-per-task=1 --exact --nodelist="$node" --job-name="$name" \
    --output="$run/logs/$name.log" --open-mode=append ${GAITSWARM_SRUN_OPTS:-} "$@" &
  step_pids+=($!)
}
stop_steps() {
  for p in "${step_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  wait
}
trap 'stop_steps; exit 130' INT TERM

# wait_file FILE PID SECONDS: until FILE is non-empty, while step PID lives.
wait_file() {
  local deadline=$((SECONDS + $3))
  until [ -s "$1" ]; do
    kill -0 "$2" 2>/dev/null || { echo "step $2 ended before writing $1" >&2; return 1; }
    [ "$SECONDS" -lt "$deadline" ] || { echo "no $1 after $3 s" >&2; return 1; }
    sleep 0.2
  done
}

# ---- master ----
master_node=${nodes[0]}
master_ip=$(node_ip "$master_node")
rm -f "$run/master.port"
srun_step "$master_node" master "$gs" master --config "$config" --out "$run" \
  --listen "$master_ip:${GAITSWARM_MASTER_PORT:-0}" --port-file "$run/master.port" --token-file "$token" "${resume[@]}"
master_pid=${step_pids[-1]}
wait_file "$run/master.port" "$master_pid" 60 || { stop_steps; exit 1; }
master_at="$master_ip:$(cat "$run/master.port")"
echo "master on $master_node at $master_at; $groups groups x $agents agents on $n_nodes nodes"

# ---- swaps ----
for ((g = 0; g < groups; g++)); do
  node=${nodes[$((g % n_nodes))]}
  port=0
  [ -n "${GAITSWARM_SWAP_PORT:-}" ] && port=$((GAITSWARM_SWAP_PORT + g))
  rm -f "$run/swap_g$g.port"
  srun_step "$node" "swap$g" "$gs" swap --master "$master_at" --group "$g" --listen "$(node_ip "$node"):$port" \
    --state-dir "$run" --port-file "$run/swap_g$g.port" --token-file "$token" "${resume[@]}"
done

# ---- agents (each with its simulator) ----
# One step: start the simulator on this node's loopback, wait for its ports, run the agent, stop
# the simulator. Runs on the agent's node (bash -c below), so it gets everything as arguments.
# shellcheck disable=SC2317  # called through bash -c
agent_step() {
  local gs=$1 swap_at=$2 token=$3 run=$4 name=$5 seed=$6 physics=$7 rcss=$8 sim_agent_port=$9 sim_monitor_port=${10}
  local sim_pid="" sim=() ports="$run/$name.sim.json"
  if [ -n "$rcss" ]; then
    "$rcss" --agent-port "$sim_agent_port" --server-port "$sim_monitor_port" >"$run/logs/$name.rcssserver3d.log" 2>&1 &
    sim_pid=$!
    # up once its monitor port accepts a connection (the agent port is left alone: a connection
    # there would be a robot)
    local deadline=$((SECONDS + 60))
    until (exec 3<>"/dev/tcp/127.0.0.1/$sim_monitor_port") 2>/dev/null; do
      { kill -0 "$sim_pid" 2>/dev/null && [ "$SECONDS" -lt "$deadline" ]; } || { echo "$name: rcssserver3d did not start" >&2; exit 1; }
      sleep 0.2
    done
    sim=(--host 127.0.0.1 --port "$sim_agent_port" --monitor-port "$sim_monitor_port")
  elif [ "$physics" != none ]; then
    rm -f "$ports"
    "$gs" sim --training --physics "$physics" --host 127.0.0.1 --agent-port 0 --server-port 0 \
      --port-file "$ports" --seed "$seed" >"$run/logs/$name.sim.log" 2>&1 &
    sim_pid=$!
    local deadline=$((SECONDS + 60))
    until [ -s "$ports" ] && grep -q monitor_port "$ports"; do
      { kill -0 "$sim_pid" 2>/dev/null && [ "$SECONDS" -lt "$deadline" ]; } || { echo "$name: the simulator did not start" >&2; exit 1; }
      sleep 0.1
    done
    sim=(--host 127.0.0.1 --port "$(sed 's/.*"agent_port": *\([0-9]*\).*/\1/' "$ports")"
      --monitor-port "$(sed 's/.*"monitor_port": *\([0-9]*\).*/\1/' "$ports")")
  fi
  "$gs" agent --swap "$swap_at" "${sim[@]}" --token-file "$token" --retry 120
  local rc=$?
  if [ -n "$sim_pid" ]; then
    kill -TERM "$sim_pid" 2>/dev/null
    wait "$sim_pid" 2>/dev/null
  fi
  exit "$rc"
}
sim_physics=$physics
[ "$objective" = gait ] || sim_physics=none
[ "$objective" = gait ] || rcss=""
for ((g = 0; g < groups; g++)); do
  node=${nodes[$((g % n_nodes))]}
  wait_file "$run/swap_g$g.port" "${step_pids[$((1 + g))]}" 60 || { stop_steps; exit 1; }
  swap_at="$(node_ip "$node"):$(cat "$run/swap_g$g.port")"
  for ((i = 0; i < agents; i++)); do
    a=$((g * agents + i))
    srun_step "$node" "agent$g.$i" bash -c "$(declare -f agent_step); agent_step \"\$@\"" agent_step \
      "$gs" "$swap_at" "$token" "$run" "agent$g.$i" "$((1000 + a))" "$sim_physics" "$rcss" \
      "$((31000 + a))" "$((32000 + a))"
  done
done

# ---- the run ends when the master does ----
wait "$master_pid"
master_rc=$?
echo "master exited with $master_rc"
rc=$master_rc
# A finished master has told every swap (and so every agent) to stop; a failed one has not.
[ "$master_rc" -eq 0 ] || stop_steps
for p in "${step_pids[@]:1}"; do
  wait "$p" || { s=$?; [ "$master_rc" -eq 0 ] && echo "a swap or agent step failed (exit $s)" >&2; }
done
if [ "$master_rc" -eq 0 ]; then
  "$gs" history "$run" || rc=1
  echo "results: $run/best.json, $run/history.csv"
else
  echo "the master failed: see $run/logs/master.log; submit again with the same RUN_DIR to resume" >&2
fi
exit "$rc"
