#!/usr/bin/env bash
# The main job: installs dependencies, builds gaitswarm, trains a walking gait for a short while
# on the embedded simulator in exact physics (configs/quickstart.json: PCLPSO, 2 groups x 3
# agents, 480 evaluations of one 25 s walk, one `gaitswarm sim --physics exact` per agent), then
# walks the straight protocol with the default and with the optimised parameters (exact physics,
# the figures a real rcssserver3d confirms, docs/rcssserver3d.md) and writes a report page.
#
# Writes runs/quickstart/: best.json (the optimised gait parameter file), history.csv,
# eval_default.json, eval_best.json, walk_telemetry.csv, report.html.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build=${GAITSWARM_BUILD_DIR:-build/release}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DGAITSWARM_BUILD_TESTS=OFF -DGAITSWARM_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target gaitswarm
bin="$build/bin/gaitswarm"
out=runs/quickstart
rm -rf "$out"  # the quick start's own output of an earlier run
"$bin" train configs/quickstart.json --out "$out"
echo "quickstart: optimised gait parameters in $out/best.json"
trials=${GAITSWARM_QUICKSTART_TRIALS:-10}
echo "quickstart: straight 15 m protocol, $trials trials each, default walk then the optimised one"
"$bin" eval --protocol straight --trials "$trials" --json "$out/eval_default.json"
"$bin" eval --protocol straight --trials "$trials" --params "$out/best.json" --json "$out/eval_best.json"
python3 - "$out" <<'PY'
import json, sys
d = json.load(open(sys.argv[1] + "/eval_default.json"))
b = json.load(open(sys.argv[1] + "/eval_best.json"))
for name, r in (("default", d), ("optimised", b)):
    print(f"quickstart: {name:9s} {r['trials']} trials, {r['falls']} falls, mean {r['mean_time_s']:.2f} s, "
          f"{r['mean_speed_mps']:.3f} m/s ({r.get('physics', '?')} physics)")
PY
# the optimised gait walking 5 m, with the telemetry the report plots (COM, ZMP, swing foot, path)
"$bin" walk --params "$out/best.json" --distance 5 --telemetry "$out/walk_telemetry.csv" --json "$out/walk.json"
if "$bin" report "$out" >/dev/null 2>&1; then
  echo "quickstart: report in $out/report.html"
fi
