#!/usr/bin/env bash
# Hashes the SMIL output of many pairs, to show that a change leaves the output byte for byte
# the same: every ordered pair of the corpus's Font Awesome, Phosphor and synthetic shapes,
# every fifth resvg test file against a disc, and a seeded sample of icon pairs.
#   tools/hash-outputs.sh CORPUS_DIR OUT.txt [BINARY]
# Prints nothing; OUT.txt holds one "hash  pair" line per pair (exit code and stderr hashed too).
set -euo pipefail
corpus=${1:?corpus folder}; out=${2:?output file}; bin=${3:-target/release/svgmorph}
list=$(mktemp)
shapes=$(ls "$corpus"/fontawesome/*.svg "$corpus"/phosphor/*.svg "$corpus"/synthetic/*.svg)
for a in $shapes; do for b in $shapes; do [ "$a" != "$b" ] && echo "$a $b"; done; done > "$list"
find "$corpus"/resvg-tests -name '*.svg' | sort | awk 'NR % 5 == 0' |
    while read -r f; do echo "$f $corpus/synthetic/disc-a.svg"; done >> "$list"
if [ -d "$corpus/icons" ]; then
    find "$corpus"/icons -name '*.svg' | sort > "$list.icons"
    n=$(wc -l < "$list.icons")
    for i in $(seq 1 300); do
        a=$(sed -n "$(( (i * 7919) % n + 1 ))p" "$list.icons")
        b=$(sed -n "$(( (i * 104729 + 13) % n + 1 ))p" "$list.icons")
        echo "$a $b"
    done >> "$list"
fi
sort -u "$list" | xargs -P 2 -L 1 sh -c '
    h=$( { timeout 60 "$0" "$1" "$2" -o - -q 2>&1; echo "rc=$?"; } | sha1sum | cut -c1-16)
    echo "$h  $1 $2"' "$bin" | sort -k2 > "$out"
rm -f "$list" "$list.icons"
