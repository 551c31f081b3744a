#!/usr/bin/env bash
# Fetches four icon sets the project was never tuned on from the npm registry (Bootstrap Icons
# `*-fill`, Material Design Icons, Simple Icons, Octicons 24-px), and copies 150 of each,
# picked with a fixed seed, into OUTDIR/{bootstrap,mdi,simple,octicons} (each with its licence),
# for sweeps on shapes svgmorph has not seen:
#   tools/unseen-icons.sh [OUTDIR]     (default target/unseen)
#   cargo run --release -p svgmorph-tools --bin sweep -- --pairs 300 --seed 1 \
#       target/unseen/bootstrap target/unseen/mdi target/unseen/simple target/unseen/octicons
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:-target/unseen}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && npm pack --silent bootstrap-icons@1.13.2 @mdi/svg@7.4.47 simple-icons@16.37.0 \
    @primer/octicons@19.42.0 > /dev/null)
for f in "$work"/*.tgz; do
    d="${f%.tgz}"
    mkdir -p "$d"
    tar xzf "$f" -C "$d"
done
python3 - "$work" "$out" <<'PY'
import os, random, shutil, sys
work, out = sys.argv[1], sys.argv[2]
sets = {
    "bootstrap": ("bootstrap-icons-1.13.2/package", "icons", lambda f: f.endswith("-fill.svg"), "LICENSE"),
    "mdi": ("mdi-svg-7.4.47/package", "svg", lambda f: True, "LICENSE"),
    "simple": ("simple-icons-16.37.0/package", "icons", lambda f: True, "LICENSE.md"),
    "octicons": ("primer-octicons-19.42.0/package", "build/svg", lambda f: f.endswith("-24.svg"), "LICENSE"),
}
random.seed(7)
for name, (root, icons, keep, licence) in sets.items():
    folder = os.path.join(work, root, icons)
    files = sorted(f for f in os.listdir(folder) if f.endswith(".svg") and keep(f))
    dest = os.path.join(out, name)
    os.makedirs(dest, exist_ok=True)
    for f in random.sample(files, min(150, len(files))):
        shutil.copy(os.path.join(folder, f), os.path.join(dest, f))
    shutil.copy(os.path.join(work, root, licence), os.path.join(dest, licence))
    print(f"{dest}: 150 of {len(files)}")
PY
