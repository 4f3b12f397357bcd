#!/usr/bin/env bash
# The straight protocol (gaitswarm eval) on every best-so-far walk of a `gaitswarm compare` run
# (RUN_DIR/best_so_far/*.json, one per improvement): a CSV line per file with the evaluations and
# wall time when it was found, its training fitness, and its protocol speed and falls. Gives the
# evaluations to a target speed (the first line whose speed reaches it with 0 falls).
# usage: bench/walk_engine/best_so_far_speeds.sh BUILD_DIR RUN_DIR [TRIALS] [exact|fast] [EVERY]
#   EVERY: test every EVERY-th file (and always the last one); default 1.
set -euo pipefail
build=${1:?build directory}
run=${2:?compare run directory}
trials=${3:-20}
physics=${4:-exact}
every=${5:-1}
bin="$build/bin/gaitswarm"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
field() { grep -o "\"$1\": *[-0-9.e+]*" "$2" | head -1 | sed 's/.*: *//'; }
mapfile -t files < <(ls "$run"/best_so_far/*.json | sort)
[ ${#files[@]} -gt 0 ] || { echo "no best_so_far files in $run" >&2; exit 1; }
echo "evaluations,elapsed_s,fitness,trials,falls,finished,mean_time_s,mean_speed_mps"
for i in "${!files[@]}"; do
  f=${files[$i]}
  [ $((i % every)) -eq 0 ] || [ "$i" -eq $((${#files[@]} - 1)) ] || continue
  "$bin" --log-level warn eval --params "$f" --physics "$physics" --trials "$trials" --json "$tmp/e.json" > /dev/null
  echo "$(field evaluations "$f"),$(field elapsed_s "$f"),$(field fitness "$f"),$(field trials "$tmp/e.json"),$(field falls "$tmp/e.json"),$(field finished "$tmp/e.json"),$(field mean_time_s "$tmp/e.json"),$(field mean_speed_mps "$tmp/e.json")"
done
