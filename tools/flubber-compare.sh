#!/usr/bin/env bash
# svgmorph side by side with flubber 0.4.2: the same two shapes (a disc and a five-pointed
# star that cross), at 2,000 and 20,000 vertices, 60 keyframe path strings each.
#
#   tools/flubber-compare.sh [VERTICES ...]     (default: 2000 20000)
#
# flubber is installed with npm into target/flubber (ignored by git); svgmorph is built in
# release mode. Timing is in tools/flubber-compare.js.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
dir=target/flubber
if [ ! -f "$dir/node_modules/flubber/package.json" ]; then
    mkdir -p "$dir"
    npm install --prefix "$dir" --no-save --no-package-lock --no-audit --no-fund flubber@0.4.2 >&2
fi
NODE_PATH="$dir/node_modules" node tools/flubber-compare.js target/release/svgmorph "$dir" "${@:-2000 20000}"
