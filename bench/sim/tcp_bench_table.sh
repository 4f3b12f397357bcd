#!/usr/bin/env bash
# Runs gaitswarm_sim_tcp_bench REPEATS times per configuration and prints one markdown row per
# configuration: sim s per wall s (min / median / max), server CPU per cycle (median), VmRSS.
# Configurations: physics fast and exact, 22 joints every cycle or only (syn), with server and
# agent pinned to one core (taskset -c 0, as rcssserver3d's steady figures in the fixtures README)
# and unpinned (each may use its own core).
# usage: bench/sim/tcp_bench_table.sh BUILD_DIR [REPEATS] [CYCLES]
set -euo pipefail
build=${1:?build directory}
repeats=${2:-5}
cycles=${3:-3000}
bench="$build/bench/sim/gaitswarm_sim_tcp_bench"
echo "| physics | workload | cores | sim s per wall s: min / median / max ($repeats runs) | server CPU per cycle (median) | VmRSS |"
echo "|---|---|---|---|---|---|"
for physics in fast exact; do
  for workload in moving syn; do
    for pin in one two; do
      flag=(); [ "$workload" = moving ] && flag=(--moving)
      run=("$bench" --physics "$physics" --cycles "$cycles" "${flag[@]}")
      [ "$pin" = one ] && run=(taskset -c 0 "${run[@]}")
      out=$(for _ in $(seq "$repeats"); do "${run[@]}" 2>/dev/null | grep '^physics='; done)
      echo "$out" | awk -v p="$physics" -v w="$workload" -v c="$pin" '
        { for (i = 1; i <= NF; ++i) { split($i, kv, "="); v[kv[1]] = kv[2] }
          r[NR] = v["sim/wall"] + 0; cpu[NR] = v["server_cpu_per_cycle"] + 0; rss = v["server_VmRSS"] }
        function med(a, n,   i, j, t) { for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j)
          if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
          return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
        END { n = NR; m = med(r, n); printf "| %s | %s | %s | %.0f / %.0f / %.0f | %.3f ms | %s |\n",
          p, (w == "moving" ? "22 joints" : "(syn) only"), (c == "one" ? "one (pinned)" : "two (unpinned)"),
          r[1], m, r[n], med(cpu, n), rss }'
    done
  done
done
