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

# Columns (header of the CSV): 1 t, 2 phase, 3 support (0 left, 1 right), 4 step, 5-6 planned COM,
# 7-8 planned ZMP, 9-10 measured COP, 11 swing x, 12 swing z, 13-15 torso (world), 16-19 planned
# feet, 20-21 measured COM (FK), 22-25 measured feet (FK), 26 yaw estimate, 27 true yaw,
# 28 saturated-joint mask, 29-30 measured sole heights.
# Window of the COM/ZMP and swing plots: steady walking after the start ramp.
t0=4.0
t1=5.2

gnuplot <<EOF
set terminal pngcairo size 1000,700 font ",10"
set datafile missing "nan"
stats [$t0:$t1] "$dir/straight.csv" skip 1 u 1:5 name "CX" nooutput
stats [$t0:$t1] "$dir/straight.csv" skip 1 u 1:6 name "CY" nooutput
set output "$img/walk_com_zmp.png"
set multiplot layout 2,1 title "Straight walk, configs/walk/default.json ($physics physics): planned vs measured COM and ZMP (plan frame)"
set xrange [$t0:$t1]
set grid
set key outside right
set ylabel "x (m)"
set yrange [CX_min_y-0.03:CX_max_y+0.03]
plot "$dir/straight.csv" skip 1 u 1:5 w l lw 2 t "COM planned", \
     "" skip 1 u 1:20 w lp pt 7 ps 0.4 t "COM measured (FK)", \
     "" skip 1 u 1:(\$2==2 && abs(\$7-\$5) < 0.1 ? \$7 : NaN) w l lw 2 t "ZMP planned (single support, Eq. 2)", \
     "" skip 1 u 1:9 w lp pt 6 ps 0.5 t "COP measured (FSR)"
set ylabel "y (m)"
set xlabel "time (s)"
set yrange [CY_min_y-0.1:CY_max_y+0.1]
plot "$dir/straight.csv" skip 1 u 1:6 w l lw 2 t "COM planned", \
     "" skip 1 u 1:21 w lp pt 7 ps 0.4 t "COM measured (FK)", \
     "" skip 1 u 1:(\$2==2 && abs(\$8-\$6) < 0.1 ? \$8 : NaN) w l lw 2 t "ZMP planned (single support, Eq. 2)", \
     "" skip 1 u 1:10 w lp pt 6 ps 0.5 t "COP measured (FSR)"
unset multiplot

set autoscale y
set output "$img/walk_swing.png"
set multiplot layout 2,1 title "Left foot over two steps (swing while the right foot supports): planned (Eqs. 16-17) vs measured (FK)"
set xrange [$t0:$t0+0.8]
set ylabel "x (m)"
set xlabel ""
plot "$dir/straight.csv" skip 1 u 1:16 w l lw 2 t "left foot x planned", \
     "" skip 1 u 1:22 w lp pt 7 ps 0.5 t "left foot x measured",
set ylabel "z (m)"
set xlabel "time (s)"
plot "$dir/straight.csv" skip 1 u 1:(\$3==1 ? \$12 : 0) w l lw 2 t "left sole height planned", \
     "" skip 1 u 1:29 w lp pt 7 ps 0.5 t "left sole height measured"
unset multiplot

set output "$img/walk_paths.png"
set terminal pngcairo size 1000,900 font ",10"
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
