#!/usr/bin/env bash
# The size of `--curves` files against the polyline's, on every corpus pair that morphs
# (tests/corpus/pairs.json without its bad-input and no-overlap pairs): one line per pair
# (polyline bytes, curves bytes, their ratio), then the median ratio and how many are at most
# half.
#   tools/curves-size.sh [SVGMORPH_BINARY] [OUTDIR] [-- OPTIONS...]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-target/release/svgmorph}")
out=${2:-target/curves-size}
shift $(($# < 2 ? $# : 2))
[ "${1:-}" = "--" ] && shift
mkdir -p "$out"
python3 - > "$out/list.txt" <<'PY'
import json
for p in json.load(open("tests/corpus/pairs.json"))["pairs"]:
    if p["category"] not in ("bad-input", "no-overlap"):
        print("tests/corpus/" + p["a"], "tests/corpus/" + p["b"])
PY
while read -r a b; do
    name="$(basename "$a" .svg)-$(basename "$b" .svg)"
    "$bin" "$a" "$b" -o "$out/$name.polyline.svg" "$@" 2>/dev/null || continue
    "$bin" "$a" "$b" -o "$out/$name.curves.svg" --curves "$@"
    p=$(stat -c %s "$out/$name.polyline.svg")
    c=$(stat -c %s "$out/$name.curves.svg")
    echo "$name $p $c $(python3 -c "print(f'{$c / $p:.3f}')")"
done < "$out/list.txt" | sort -k4 -n | tee "$out/sizes.txt"
python3 - "$out/sizes.txt" <<'PY'
import statistics, sys
r = [float(l.split()[3]) for l in open(sys.argv[1])]
print(f"pairs {len(r)}, median ratio {statistics.median(r):.3f}, at most half {sum(x <= 0.5 for x in r)}")
PY
