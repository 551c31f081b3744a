#!/usr/bin/env bash
# Plays svgmorph's Lottie, HTML preview and animated SVG in headless Chromium (lottie-web for
# the Lottie file) and compares five instants of each with svgmorph's own frames, on a few
# pairs shipped in the repository: each must ink the same pixels (intersection over union at
# least 0.97). Needs Debian's chromium package and Node.js with npm.
#   tools/browser-check.sh [SVGMORPH_BINARY] [OUTDIR]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(realpath "${1:-target/release/svgmorph}")
out=${2:-target/browser-check}
command -v "${CHROMIUM:-chromium}" >/dev/null || { echo "browser check: chromium is not installed (apt-get install chromium)" >&2; exit 1; }
# The versions package-lock.json pins (lottie-web, playwright-core to drive Chromium, pngjs).
[ -d tools/browser/node_modules ] || (cd tools/browser && npm ci --no-audit --no-fund --silent)
corpus=tests/corpus
pairs=(
    "examples/body.svg examples/tentacles.svg"
    "$corpus/fontawesome/heart.svg $corpus/fontawesome/heart-pulse.svg"
    "$corpus/fontawesome/sun.svg $corpus/fontawesome/moon.svg"
    "$corpus/phosphor/circle-fill.svg $corpus/phosphor/spiral-fill.svg"
    # Two shapes each, paired in order: layers, colours, opacity and a hole.
    "examples/layers-from.svg examples/layers-to.svg -- --pair order"
    # Keyframes as cubic Béziers (the SVG and the HTML preview; Lottie stays a polyline).
    "examples/body.svg examples/tentacles.svg -- --curves"
)
status=0
for pair in "${pairs[@]}"; do
    read -r from to options <<< "$pair"
    name="$(basename "$from" .svg)-$(basename "$to" .svg)$(tr -dc 'a-z' <<< "$options")"
    echo "== $from -> $to ${options#-- }"
    # shellcheck disable=SC2086 # the options are words
    node tools/browser/check.mjs "$bin" "$from" "$to" "$out/$name" $options || status=1
done
exit $status
