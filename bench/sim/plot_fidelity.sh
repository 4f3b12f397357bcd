#!/usr/bin/env bash
# Plots sim (exact mode) vs rcssserver3d recording for every fixture trace into docs/img/sim_<trace>.png:
# left knee (or ankle pitch) angle, ACC-derived torso tilt, right-foot FRP fz and mypos z (head height).
# usage: bench/sim/plot_fidelity.sh BUILD_DIR [FIXTURES_DIR]
set -euo pipefail
build=${1:?build directory}
root=$(cd "$(dirname "$0")/../.." && pwd)
csv=$(mktemp -d)
trap 'rm -rf "$csv"' EXIT
"$build/bench/sim/gaitswarm_sim_fidelity_report" ${2:+"$2"} --exact --csv "$csv" > "$csv/report.md"
mkdir -p "$root/docs/img"
for f in "$csv"/*_exact.csv; do
  name=$(basename "$f" _exact.csv)
  # Plot the knee (llj4) unless the ankle pitch (llj5) moves more in this trace.
  read -r jr jc jt < <(awk 'NR>1 {k=($2<0?-$2:$2); a=($12<0?-$12:$12); if (k>km) km=k; if (a>am) am=a}
    END {if (am>km) print 12, 13, "left ankle pitch llj5"; else print 2, 3, "left knee llj4"}' "$f")
  gnuplot <<GP
set terminal pngcairo size 1200,800 font ",10" noenhanced
set output "$root/docs/img/sim_${name}.png"
set datafile missing "nan"
set key autotitle columnhead
set multiplot layout 2,2 title "${name}: rcssserver3d recording (points) vs gaitswarm sim exact mode (line)"
set xlabel "frame (0.02 s)"
set ylabel "deg"; set title "$jt"
plot "$f" using 1:$jr with points pt 7 ps 0.4 title "recorded", "" using 1:$jc with lines lw 1.5 title "sim"
set ylabel "deg"; set title "torso tilt from ACC"
plot "$f" using 1:4 with points pt 7 ps 0.4 title "recorded", "" using 1:5 with lines lw 1.5 title "sim"
set ylabel "N"; set title "FRP rf fz"
plot "$f" using 1:6 with points pt 7 ps 0.4 title "recorded", "" using 1:7 with lines lw 1.5 title "sim"
set ylabel "m"; set title "mypos z (head height; recorded on vision frames)"
plot "$f" using 1:10 with points pt 7 ps 0.6 title "recorded", "" using 1:11 with lines lw 1.5 title "sim"
unset multiplot
GP
done
# Fast mode's contact drift correction on squat_open (docs/simulator.md "Contact drift").
mkdir -p "$csv/with" "$csv/without"
"$build/bench/sim/gaitswarm_sim_fidelity_report" ${2:+"$2"} --fast --csv "$csv/with" > /dev/null
"$build/bench/sim/gaitswarm_sim_fidelity_report" ${2:+"$2"} --fast --no-contact-drift --csv "$csv/without" > /dev/null
gnuplot <<GP
set terminal pngcairo size 1200,500 font ",10" noenhanced
set output "$root/docs/img/sim_fast_contact_drift.png"
set datafile missing "nan"
set multiplot layout 1,2 title "squat_open, fast mode: recording (points), without / with the contact drift correction"
set xlabel "frame (0.02 s)"; set xrange [50:*]
set ylabel "deg"; set title "torso tilt from ACC"; set yrange [0:14]
plot "$csv/with/squat_open_fast.csv" using 1:4 with points pt 7 ps 0.4 title "recorded", \
     "$csv/without/squat_open_fast.csv" using 1:5 with lines lw 1.5 title "fast, no correction", \
     "$csv/with/squat_open_fast.csv" using 1:5 with lines lw 1.5 title "fast"
set ylabel "N"; set title "FRP rf fz"; set yrange [20.5:24]
plot "$csv/with/squat_open_fast.csv" using 1:6 with points pt 7 ps 0.4 title "recorded", \
     "$csv/without/squat_open_fast.csv" using 1:7 with lines lw 1.5 title "fast, no correction", \
     "$csv/with/squat_open_fast.csv" using 1:7 with lines lw 1.5 title "fast"
unset multiplot
GP
# Fast mode's hand-off of falls to dWorldStep on fall_backward (docs/simulator.md "Falls in fast mode").
mkdir -p "$csv/falls_off"
"$build/bench/sim/gaitswarm_sim_fidelity_report" ${2:+"$2"} --fast --no-exact-falls --csv "$csv/falls_off" > /dev/null
gnuplot <<GP
set terminal pngcairo size 1200,500 font ",10" noenhanced
set output "$root/docs/img/sim_fast_exact_falls.png"
set datafile missing "nan"
set multiplot layout 1,2 title "fall_backward, fast mode: recording (points), the fall stepped by the fast stepper / handed to dWorldStep"
set xlabel "frame (0.02 s)"; set xrange [60:130]
set ylabel "deg"; set title "torso tilt from ACC"
plot "$csv/with/fall_backward_fast.csv" using 1:4 with points pt 7 ps 0.5 title "recorded", \
     "$csv/falls_off/fall_backward_fast.csv" using 1:5 with lines lw 1.5 title "fast, --no-exact-falls", \
     "$csv/with/fall_backward_fast.csv" using 1:5 with lines lw 1.5 title "fast"
set ylabel "N"; set title "FRP rf fz"
plot "$csv/with/fall_backward_fast.csv" using 1:6 with points pt 7 ps 0.5 title "recorded", \
     "$csv/falls_off/fall_backward_fast.csv" using 1:7 with lines lw 1.5 title "fast, --no-exact-falls", \
     "$csv/with/fall_backward_fast.csv" using 1:7 with lines lw 1.5 title "fast"
unset multiplot
GP
echo "plots written to docs/img/sim_*.png"
