#!/usr/bin/env bash
# Screenshots an animated SVG in headless Chromium at chosen times, to check that it plays.
# Usage: tools/browser-shot.sh ANIM.svg OUTDIR [SECONDS ...]   (needs Debian's chromium package)
set -euo pipefail
svg=$1; out=$2; shift 2
times=("${@:-0 1 2}")
command -v chromium >/dev/null || { echo "chromium is not installed (apt-get install chromium)" >&2; exit 1; }
mkdir -p "$out"
for t in ${times[@]}; do
  page="$out/page-$t.html"
  { echo '<!doctype html><html><body style="margin:0;background:white;overflow:hidden">'
    cat "$svg"
    echo "<script>const s=document.querySelector('svg');s.setAttribute('width','400');s.setAttribute('height','400');s.pauseAnimations();s.setCurrentTime($t);</script></body></html>"
  } > "$page"
  timeout 60 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$(mktemp -d)" --window-size=400,400 --screenshot="$out/shot-$t.png" \
    "file://$(realpath "$page")" >/dev/null 2>&1
  echo "$out/shot-$t.png"
done
