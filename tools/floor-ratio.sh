#!/usr/bin/env bash
# svgmorph's whole process against the floor (tools/src/bin/floor.rs: parse both files with
# usvg, resample, write 60 keyframes of the plain blend, on both cores), the two run in turn on
# a disc and a five-pointed star of N vertices each (the flubber comparison's pair): the median
# wall time and peak memory of RUNS processes of each, and svgmorph's divided by the floor's.
#   tools/floor-ratio.sh [RUNS] [N ...]     (default: 5 runs of each; 2000 20000 200000)
# Needs GNU time (/usr/bin/time) for the peak memory.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x /usr/bin/time ] || { echo "floor-ratio: /usr/bin/time (GNU time) is not installed" >&2; exit 1; }
cargo build --release --quiet --bin svgmorph
cargo build --release --quiet -p svgmorph-tools --bin floor
runs=${1:-5}
shift || true
counts=${*:-2000 20000 200000}
dir=target/floor-ratio
mkdir -p "$dir"
# A ring of n vertices round (100, 100), radius 50 + amp sin(5a + 0.3).
shape() {
    awk -v n="$1" -v amp="$2" 'BEGIN {
        printf "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 200 200\"><path d=\"M"
        for (i = 0; i < n; i++) {
            a = 6.283185307179586 * i / n; r = 50 + amp * sin(5 * a + 0.3)
            printf "%s%.4f %.4f", (i ? " L" : ""), 100 + r * cos(a), 100 + r * sin(a)
        }
        print " Z\"/></svg>"
    }'
}
# One process: "milliseconds peak-KiB".
run() {
    local t0 t1 kib
    t0=$(date +%s%N)
    /usr/bin/time -f "%M" -o "$dir/peak" "$@" > /dev/null 2>&1
    t1=$(date +%s%N)
    kib=$(tail -1 "$dir/peak")
    echo "$(( (t1 - t0) / 1000 )) $kib"
}
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "| vertices | svgmorph | floor | time ratio | svgmorph peak | floor peak | memory ratio |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
for n in $counts; do
    shape "$n" 0 > "$dir/disc-$n.svg"
    shape "$n" 22 > "$dir/star-$n.svg"
    : > "$dir/svgmorph.txt"
    : > "$dir/floor.txt"
    for _ in $(seq "$runs"); do
        run target/release/svgmorph "$dir/disc-$n.svg" "$dir/star-$n.svg" \
            --points "$n" -q -o "$dir/morph.svg" >> "$dir/svgmorph.txt"
        run target/release/floor "$dir/disc-$n.svg" "$dir/star-$n.svg" \
            "$n" "$dir/floor.svg" >> "$dir/floor.txt"
    done
    st=$(cut -d' ' -f1 "$dir/svgmorph.txt" | median)
    ft=$(cut -d' ' -f1 "$dir/floor.txt" | median)
    sm=$(cut -d' ' -f2 "$dir/svgmorph.txt" | median)
    fm=$(cut -d' ' -f2 "$dir/floor.txt" | median)
    awk -v n="$n" -v st="$st" -v ft="$ft" -v sm="$sm" -v fm="$fm" 'BEGIN {
        printf "| %d | %.1f ms | %.1f ms | %.1f× | %.0f MiB | %.0f MiB | %.1f× |\n",
            n, st / 1000, ft / 1000, st / ft, sm / 1024, fm / 1024, sm / fm
    }'
done
