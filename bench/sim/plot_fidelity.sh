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
# Fast mode with one of its corrections switched off against the default, on one trace: torso tilt
# (or, with LEFT = lf, FRP lf fz) and FRP rf fz, recording as points.
# usage: compare_fast OPTION TRACE OUTPUT TITLE OFF_LABEL XRANGE LEFT_YRANGE FRP_YRANGE [LEFT]
compare_fast() {
  local off="$csv/off_${1#--}" lrec=4 lsim=5 lunit=deg ltitle="torso tilt from ACC"
  if [ "${9:-tilt}" = lf ]; then lrec=8 lsim=9 lunit=N ltitle="FRP lf fz"; fi
  mkdir -p "$off"
  "$build/bench/sim/gaitswarm_sim_fidelity_report" ${fixtures:+"$fixtures"} --fast "$1" --csv "$off" > /dev/null
  gnuplot <<GP
set terminal pngcairo size 1200,500 font ",10" noenhanced
set output "$root/docs/img/$3"
set datafile missing "nan"
set multiplot layout 1,2 title "$4"
set xlabel "frame (0.02 s)"; set xrange [$6]
set ylabel "$lunit"; set title "$ltitle"; set yrange [$7]
plot "$csv/fast/$2_fast.csv" using 1:$lrec with points pt 7 ps 0.4 title "recorded", \
     "$off/$2_fast.csv" using 1:$lsim with lines lw 1.5 title "$5", \
     "$csv/fast/$2_fast.csv" using 1:$lsim with lines lw 1.5 title "fast"
set ylabel "N"; set title "FRP rf fz"; set yrange [$8]
plot "$csv/fast/$2_fast.csv" using 1:6 with points pt 7 ps 0.4 title "recorded", \
     "$off/$2_fast.csv" using 1:7 with lines lw 1.5 title "$5", \
     "$csv/fast/$2_fast.csv" using 1:7 with lines lw 1.5 title "fast"
unset multiplot
GP
}
fixtures=${2:-}
mkdir -p "$csv/fast"
"$build/bench/sim/gaitswarm_sim_fidelity_report" ${fixtures:+"$fixtures"} --fast --csv "$csv/fast" > /dev/null
# docs/simulator.md "Contact drift", "Falls in fast mode" and "Leg compliance".
compare_fast --no-contact-drift squat_open sim_fast_contact_drift.png \
  "squat_open, fast mode: recording (points), without / with the contact drift correction" \
  "fast, no correction" "50:*" "0:14" "20.5:24"
compare_fast --no-exact-falls fall_backward sim_fast_exact_falls.png \
  "fall_backward, fast mode: recording (points), the fall stepped by the fast stepper / handed to dWorldStep" \
  "fast, --no-exact-falls" "60:130" "*:*" "*:*"
compare_fast --no-leg-compliance lean_side sim_fast_leg_compliance.png \
  "lean_side, fast mode: recording (points), joints rigid within the step / the legs' soft rows at the contacts" \
  "fast, --no-leg-compliance" "295:345" "*:*" "*:*" lf
echo "plots written to docs/img/sim_*.png"
