#!/usr/bin/env bash
# Regenerates the pictures of the README from the examples and the shared corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
C=../shared/corpus
cargo run --release --quiet --example filmstrip -- docs/filmstrip.png \
  examples/square.svg examples/square-spiral.svg \
  examples/body.svg examples/tentacles.svg \
  $C/phosphor/circle-fill.svg $C/phosphor/spiral-fill.svg \
  $C/fontawesome/square.svg $C/fontawesome/plus.svg \
  $C/fontawesome/star.svg $C/fontawesome/circle.svg \
  $C/synthetic/disc-a.svg $C/synthetic/disc-b.svg
# One row per method (perimeter, midpoint, projection, auto) for each pair; a pair that cannot
# be morphed yet is reported and left out.
cargo run --release --quiet --example filmstrip -- --methods perimeter,midpoint,projection,auto docs/methods.png \
  examples/square.svg examples/square-spiral.svg \
  examples/body.svg examples/tentacles.svg \
  $C/phosphor/butterfly-fill.svg $C/phosphor/alien-fill.svg \
  $C/synthetic/disc-a.svg $C/synthetic/disc-b.svg
