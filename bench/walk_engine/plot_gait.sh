#!/usr/bin/env bash
# Plots of one gait at its own speed (docs/walk_engine.md "Joint speed: the ceiling"): one 8 m
# trial in the in-process harness with its telemetry (--csv) and leg-joint CSV (--joints-csv), then
#   PREFIX_joint_speed.png  left hip, knee and ankle pitch: the speed the plan asks for
#                           (target(k+1) - target(k)) / 0.02, the commanded velocity and the
#                           measured one ((q(k+1) - q(k)) / 0.02), with the +-6.14 rad/s limit;
#   PREFIX_swing.png,       left foot x and sole height, and COM/ZMP, x and y: planned vs
#   PREFIX_com_zmp.png      measured (plot_telemetry.sh).
#
#   bench/walk_engine/plot_gait.sh HARNESS PARAMS PREFIX [physics] [t0] [t1] [extra harness args...]
#
# Run from the repository root. Needs gnuplot (gnuplot-nox is enough).
set -euo pipefail
harness=$1
params=$2
prefix=$3
out=${prefix}_joint_speed.png
physics=${4:-exact}
t0=${5:-4.0}
t1=${6:-4.6}
shift $(( $# < 6 ? $# : 6 ))
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$harness" --physics "$physics" --trials 1 --distance 8 --time 20 --params "$params" \
  --joints-csv "$dir/joints.csv" --csv "$dir/walk.csv" "$@" | tail -1
# Columns: 1 t, then per leg joint (llj1..llj6, rlj1..rlj6) target, q, v; llj3 (hip pitch) is
# 8-10, llj4 (knee) 11-13, llj5 (ankle pitch) 14-16; last column the time scale.
awk 'NR > 2 { for (i = 1; i <= NF; ++i) cur[i] = $i;
              printf "%s", prev[1];
              for (j = 0; j < 3; ++j) { c = 8 + 3 * j;
                printf " %g %g %g", (cur[c] - prev[c]) / 0.02, prev[c + 2], (cur[c + 1] - prev[c + 1]) / 0.02 }
              printf "\n" }
     NR > 1 { for (i = 1; i <= NF; ++i) prev[i] = $i }' "$dir/joints.csv" > "$dir/rates.dat"
name=$(basename "$params" .json)
gnuplot <<EOF
set terminal pngcairo size 1000,800 font ",10" noenhanced
set output "$out"
set multiplot layout 3,1 title "$name ($physics physics): left leg joint speeds, plan vs command vs measured"
set xrange [$t0:$t1]
set grid
set ylabel "rad/s"
set key outside right
array names[3] = ["hip pitch", "knee", "ankle pitch"]
do for [j = 0:2] {
  set title names[j + 1]
  plot "$dir/rates.dat" u 1:(column(2 + 3 * j)) w lp pt 7 ps 0.4 lc rgb "#1f77b4" t "plan (target rate)", \
       "" u 1:(column(3 + 3 * j)) w steps lc rgb "#d62728" t "commanded", \
       "" u 1:(column(4 + 3 * j)) w lp pt 5 ps 0.4 lc rgb "#2ca02c" t "measured", \
       6.14 w l dt 2 lc rgb "black" t "limit", -6.14 w l dt 2 lc rgb "black" notitle
}
unset multiplot
EOF
"$(dirname "$0")/plot_telemetry.sh" "$dir/walk.csv" "$prefix" "$name ($physics physics)" "$t0" "$t1"
echo "plot_gait: ${prefix}_joint_speed.png ${prefix}_swing.png ${prefix}_com_zmp.png"
