#!/usr/bin/env bash
# Stage 2 by line search: turning sets made from a straight walk config ({optimised, fixed}) by
# setting one parameter to each value, each run on the turn protocol (`gaitswarm eval --protocol
# turn`, the straight config for the straight parts, exact physics). One CSV line per value and
# angle. Use another --seed than the one the result is reported with (the scan picks on these
# trials).
# usage: bench/walk_engine/turn_scan.sh BUILD_DIR STRAIGHT_CONFIG PARAMETER "V1 V2 .." [TRIALS] [SEED] [OUT_DIR]
#   OUT_DIR keeps each value's turning set (turn_<PARAMETER>_<V>.json) and its eval JSON.
set -euo pipefail
build=${1:?build directory}
config=${2:?straight walk config with optimised and fixed blocks}
name=${3:?parameter name}
values=${4:?values}
trials=${5:-100}
seed=${6:-2}
out=${7:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -n "$out" ] && mkdir -p "$out"
echo "$name,angle_deg,trials,falls,finished,mean_time_s,mean_speed_mps"
for v in $values; do
  set_file="$tmp/turn_${name}_$v.json"
  python3 - "$config" "$name" "$v" "$set_file" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
block = "optimised" if sys.argv[2] in d["optimised"] else "fixed"
if sys.argv[2] not in d[block]:
    sys.exit(f"{sys.argv[2]}: not a parameter of {sys.argv[1]}")
d[block][sys.argv[2]] = float(sys.argv[3])
json.dump(d, open(sys.argv[4], "w"), indent=2)
PY
  "$build/bin/gaitswarm" --log-level warn eval --protocol turn --params "$set_file" --straight-params "$config" \
    --physics exact --trials "$trials" --seed "$seed" --json "$tmp/e.json" > /dev/null
  python3 - "$tmp/e.json" "$v" <<'PY'
import json, sys
for a in json.load(open(sys.argv[1]))["angles"]:
    print(f'{sys.argv[2]},{a["angle_deg"]:g},{a["trials"]},{a["falls"]},{a["finished"]},{a["mean_time_s"]:.3f},{a["mean_speed_mps"]:.4f}')
PY
  if [ -n "$out" ]; then cp "$set_file" "$out/"; cp "$tmp/e.json" "$out/turn_${name}_$v.eval.json"; fi
done
