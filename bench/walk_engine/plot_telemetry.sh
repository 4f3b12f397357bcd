#!/usr/bin/env bash
# The swing-foot and COM/ZMP panels of one walk from the harness telemetry CSV (--csv), shared by
# plot_walk.sh and plot_gait.sh:
#   PREFIX_com_zmp.png  planned vs measured COM (FK), planned ZMP and measured COP, x and y,
#                       from t0 to t1;
#   PREFIX_swing.png    left foot x and sole height, planned (Eqs. 16-17) vs measured (FK), from
#                       t0 to swing_t1.
#
#   bench/walk_engine/plot_telemetry.sh CSV PREFIX LABEL t0 t1 [swing_t1]
#
# LABEL heads both titles (the walk and its physics). swing_t1 defaults to t1.
# Columns (header of the CSV): 1 t, 2 phase, 3 support (0 left, 1 right), 4 step, 5-6 planned COM,
# 7-8 planned ZMP, 9-10 measured COP, 11 swing x, 12 swing z, 13-15 torso (world), 16-19 planned
# feet, 20-21 measured COM (FK), 22-25 measured feet (FK), 26 yaw estimate, 27 true yaw,
# 28 saturated-joint mask, 29-30 measured sole heights.
set -euo pipefail
csv=$1
prefix=$2
label=$3
t0=$4
t1=$5
swing_t1=${6:-$t1}

gnuplot <<EOF
set terminal pngcairo size 1000,700 font ",10" noenhanced
set datafile missing "nan"
stats [$t0:$t1] "$csv" skip 1 u 1:5 name "CX" nooutput
stats [$t0:$t1] "$csv" skip 1 u 1:6 name "CY" nooutput
set output "${prefix}_com_zmp.png"
set multiplot layout 2,1 title "$label: planned vs measured COM and ZMP (plan frame)"
set xrange [$t0:$t1]
set grid
set key outside right
set ylabel "x (m)"
set yrange [CX_min_y-0.03:CX_max_y+0.03]
plot "$csv" skip 1 u 1:5 w l lw 2 t "COM planned", \
     "" skip 1 u 1:20 w lp pt 7 ps 0.4 t "COM measured (FK)", \
     "" skip 1 u 1:(\$2==2 && abs(\$7-\$5) < 0.1 ? \$7 : NaN) w l lw 2 t "ZMP planned (single support, Eq. 2)", \
     "" skip 1 u 1:9 w lp pt 6 ps 0.5 t "COP measured (FSR)"
set ylabel "y (m)"
set xlabel "time (s)"
set yrange [CY_min_y-0.1:CY_max_y+0.1]
plot "$csv" skip 1 u 1:6 w l lw 2 t "COM planned", \
     "" skip 1 u 1:21 w lp pt 7 ps 0.4 t "COM measured (FK)", \
     "" skip 1 u 1:(\$2==2 && abs(\$8-\$6) < 0.1 ? \$8 : NaN) w l lw 2 t "ZMP planned (single support, Eq. 2)", \
     "" skip 1 u 1:10 w lp pt 6 ps 0.5 t "COP measured (FSR)"
unset multiplot

set autoscale y
set output "${prefix}_swing.png"
set multiplot layout 2,1 title "$label: left foot, planned (Eqs. 16-17) vs measured (FK)"
set xrange [$t0:$swing_t1]
set ylabel "x (m)"
set xlabel ""
plot "$csv" skip 1 u 1:16 w l lw 2 t "left foot x planned", \
     "" skip 1 u 1:22 w lp pt 7 ps 0.5 t "left foot x measured"
set ylabel "z (m)"
set xlabel "time (s)"
plot "$csv" skip 1 u 1:(\$3==1 ? \$12 : 0) w l lw 2 t "left sole height planned", \
     "" skip 1 u 1:29 w lp pt 7 ps 0.5 t "left sole height measured"
unset multiplot
EOF
