#!/usr/bin/env bash
# Regenerates the walk plots of docs/walk_engine.md (docs/img/walk_*.png) from the harness CSV.
#
#   bench/walk_engine/plot_walk.sh [harness binary] [csv dir] [physics]
#
# defaults: build/walk/bench/walk_engine/gaitswarm_walk_harness, a temporary directory, exact.
# Runs one trial each of: straight (5 m), sideways, turn on the spot and a path of straight and
# turning segments with configs/walk/default.json, then plots with gnuplot (pngcairo).
# Run from the repository root. Needs gnuplot (gnuplot-nox is enough).
set -euo pipefail

harness=${1:-build/walk/bench/walk_engine/gaitswarm_walk_harness}
dir=${2:-$(mktemp -d)}
physics=${3:-exact}
img=docs/img
mkdir -p "$dir" "$img"

run() { "$harness" --physics "$physics" --trials 1 "$@" | tail -1; }
run --distance 5 --time 30 --csv "$dir/straight.csv"
run --forward 0 --side 0.1 --time 10 --distance 100 --csv "$dir/side.csv"
run --forward 0 --turn 1.0 --time 10 --distance 100 --csv "$dir/turn.csv"
run --turn 0.8 --path "f:4,t:2,f:3,r:2,f:3" --time 20 --distance 100 --csv "$dir/path.csv"

# Window of the COM/ZMP and swing plots: steady walking after the start ramp (the swing plot
# shows the left foot over two steps).
"$(dirname "$0")/plot_telemetry.sh" "$dir/straight.csv" "$img/walk" \
  "Straight walk, configs/walk/default.json ($physics physics)" 4.0 5.2 4.8

# Columns: see plot_telemetry.sh (13-14 torso x, y; 27 true yaw).
gnuplot <<EOF
set terminal pngcairo size 1000,900 font ",10"
set datafile missing "nan"
set grid
set output "$img/walk_paths.png"
set multiplot layout 2,2 title "Paths walked, torso position in the world (one trial each, $physics physics)"
set autoscale xy
set key inside top left box opaque
set size noratio
set xlabel "x (m)"
set ylabel "y (m)"
plot "$dir/straight.csv" skip 1 u 13:14 w l lw 2 t "straight 5 m (y magnified)"
set xrange [-10.3:-9.7]
plot "$dir/side.csv" skip 1 u 13:14 w l lw 2 t "sideways, request 0.1 m/s, 10 s"
set autoscale x
set xlabel "time (s)"
set ylabel "torso yaw (deg)"
prev = 0; off = 0
unwrap(y) = (d = y - prev, off = off + (d > pi ? -2*pi : (d < -pi ? 2*pi : 0)), prev = y, y + off)
plot "$dir/turn.csv" skip 1 u 1:(unwrap(\$27)*180/pi) w l lw 2 t "turn on the spot, request 1 rad/s, 10 s"
set size ratio -1
set xlabel "x (m)"
set ylabel "y (m)"
set key top left
set offsets 0, 0, 0.6, 0
plot "$dir/path.csv" skip 1 u 13:14 w l lw 2 t "path: fwd 4 s, left 2 s, fwd 3 s, right 2 s, fwd 3 s"
unset multiplot
EOF
echo "plots written to $img (CSV in $dir)"
