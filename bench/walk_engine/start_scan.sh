#!/usr/bin/env bash
# The start of a walk on the straight protocol: `gaitswarm eval` of a walk config ({optimised,
# fixed}) with each pair of start_time (the double support before the first step, s) and
# max_forward_change (the most a forward step grows per step, m), one CSV line per pair.
# Use another --seed than the one the result is reported with (the scan picks on these trials).
# usage: bench/walk_engine/start_scan.sh BUILD_DIR WALK_CONFIG "T1 T2 .." "C1 C2 .." [TRIALS] [SEED]
set -euo pipefail
build=${1:?build directory}
config=${2:?walk config with optimised and fixed blocks}
times=${3:?start times}
changes=${4:?max forward changes}
trials=${5:-50}
seed=${6:-2}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
field() { grep -o "\"$1\": *[-0-9.e+]*" "$2" | head -1 | sed 's/.*: *//'; }
echo "start_time,max_forward_change,trials,falls,finished,mean_time_s,mean_speed_mps"
for t in $times; do
  for c in $changes; do
    python3 - "$config" "$t" "$c" "$tmp/w.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["fixed"]["start_time"] = float(sys.argv[2])
d["fixed"]["max_forward_change"] = float(sys.argv[3])
json.dump(d, open(sys.argv[4], "w"), indent=1)
PY
    "$build/bin/gaitswarm" --log-level warn eval --params "$tmp/w.json" --physics exact --trials "$trials" --seed "$seed" \
      --json "$tmp/e.json" > /dev/null
    echo "$t,$c,$(field trials "$tmp/e.json"),$(field falls "$tmp/e.json"),$(field finished "$tmp/e.json"),$(field mean_time_s "$tmp/e.json"),$(field mean_speed_mps "$tmp/e.json")"
  done
done
