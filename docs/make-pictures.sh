#!/usr/bin/env bash
# Regenerates the pictures of the README from the examples and the corpus in tests/corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
C=tests/corpus
cargo run --release --quiet -p svgmorph-tools --bin filmstrip -- docs/filmstrip.png \
  examples/square.svg examples/square-spiral.svg \
  examples/body.svg examples/tentacles.svg \
  $C/phosphor/circle-fill.svg $C/phosphor/spiral-fill.svg \
  $C/fontawesome/square.svg $C/fontawesome/plus.svg \
  $C/fontawesome/star.svg $C/fontawesome/circle.svg \
  $C/synthetic/disc-a.svg $C/synthetic/disc-b.svg
# One row per method (perimeter, midpoint, projection, auto) for each pair, all grown (the two
# discs, the same disc moved, would slide); a pair that cannot be morphed yet is reported and
# left out.
cargo run --release --quiet -p svgmorph-tools --bin filmstrip -- --motion off --methods perimeter,midpoint,projection,auto docs/methods.png \
  examples/square.svg examples/square-spiral.svg \
  examples/body.svg examples/tentacles.svg \
  $C/phosphor/butterfly-fill.svg $C/phosphor/alien-fill.svg \
  $C/synthetic/disc-a.svg $C/synthetic/disc-b.svg
# Real-world icons: holes, several shapes, several overlaps.
cargo run --release --quiet -p svgmorph-tools --bin filmstrip -- docs/real-world.png \
  $C/fontawesome/circle.svg $C/fontawesome/circle-plus.svg \
  $C/fontawesome/cloud.svg $C/fontawesome/cloud-arrow-up.svg \
  $C/fontawesome/droplet.svg $C/fontawesome/fire.svg \
  $C/fontawesome/circle.svg $C/fontawesome/worm.svg \
  $C/fontawesome/heart.svg $C/fontawesome/heart-pulse.svg \
  $C/phosphor/butterfly-fill.svg $C/phosphor/alien-fill.svg \
  $C/phosphor/hand-fist-fill.svg $C/phosphor/hand-fill.svg \
  $C/fontawesome/hand-fist.svg $C/fontawesome/hand.svg \
  $C/fontawesome/plus.svg $C/fontawesome/fish.svg \
  $C/synthetic/square.svg $C/synthetic/disc-big.svg
# Similar shapes move: a quarter turn, an eighth of a turn, a badge scaled up.
M=examples/motion
cargo run --release --quiet -p svgmorph-tools --bin filmstrip -- docs/motion-filmstrip.png \
  $M/arrow-up.svg $M/arrow-right.svg \
  $M/plus.svg $M/x-mark.svg \
  $M/badge-small.svg $M/badge.svg
