#!/usr/bin/env bash
# Two-thread over one-thread throughput of `trackdyn sweep`, measured side by side: the pad study
# (48 cases, no charts) alternately with -j 1 and -j 2, REPS times each, into fresh folders.
# Prints each wall time, the machine's load before it, and the ratio of the median wall times
# (cases per second with 2 threads over 1). The tables of both must be identical (checked).
# Usage: bench/sweep_throughput.sh [build/trackdyn] [REPS]. Run it on an otherwise idle machine:
# a loaded one shares its cores with others and measures the load, not the sweep.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/trackdyn}
reps=${2:-3}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
vary=(--vary pad.stiffness=20kN/mm,30kN/mm,50kN/mm,80kN/mm,120kN/mm,200kN/mm,300kN/mm,500kN/mm
      --vary vehicle.speed=lin:100km/h:350km/h:6 -q --no-charts)
declare -A times
for r in $(seq "$reps"); do
  for j in 1 2; do
    rm -rf "$tmp/j$j"
    load=$(cut -d' ' -f1 /proc/loadavg)
    s=$(date +%s.%N)
    "$bin" sweep cases/sweep_pads.ini "${vary[@]}" -j "$j" --out "$tmp/j$j" >/dev/null
    e=$(date +%s.%N)
    t=$(echo "$e - $s" | bc -l)
    times[$j]+="$t "
    printf 'rep %d  -j %d  %.2f s  (load before %s)\n' "$r" "$j" "$t" "$load"
  done
  cmp -s "$tmp/j1/results.csv" "$tmp/j2/results.csv" || { echo "tables differ" >&2; exit 1; }
done
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
m1=$(echo "${times[1]}" | median)
m2=$(echo "${times[2]}" | median)
printf 'median wall: -j 1 %.2f s, -j 2 %.2f s; throughput ratio (2 threads / 1) = %.2f\n' \
  "$m1" "$m2" "$(echo "$m1 / $m2" | bc -l)"
