#!/usr/bin/env bash
# Renders docs/sweep-before-after.png: the first six pairs of tests/sweep-sample.txt (random icon
# pairs) as a player shows the written animation, each pair twice: written by BEFORE (a build
# of an older svgmorph) and by this one, with their default options.
#   docs/make-sweep-strip.sh BEFORE_BINARY
set -euo pipefail
cd "$(dirname "$0")/.."
before=${1:?an older svgmorph binary}
cargo build --release --quiet --bin svgmorph --bin played_strip --workspace
tmp=$(mktemp -d)
rows=()
i=0
while read -r a b; do
    i=$((i + 1))
    "$before" "$a" "$b" -o "$tmp/$i-before.svg" -q || echo "before: $a -> $b refused" >&2
    target/release/svgmorph "$a" "$b" -o "$tmp/$i-after.svg" -q
    [ -f "$tmp/$i-before.svg" ] && rows+=("$tmp/$i-before.svg")
    rows+=("$tmp/$i-after.svg")
done < <(head -6 tests/sweep-sample.txt)
target/release/played_strip docs/sweep-before-after.png "${rows[@]}"
rm -r "$tmp"
