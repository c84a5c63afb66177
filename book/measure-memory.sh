#!/usr/bin/env bash
# Measures the peak memory of the largest image the renderer accepts, an
# 8192 x 8192 EXR of a one-sphere scene at 1 sample per pixel, and writes the
# figure that the scene-format appendix quotes to
# book/src/generated/memory-8192.txt. Needs GNU time (/usr/bin/time -v);
# takes about a minute on two cores. Run from the repository root.
set -euo pipefail

scene="$(mktemp --suffix .toml)"
image="$(mktemp -d)/big.exr"
report="$(mktemp)"
trap 'rm -rf "$scene" "$(dirname "$image")" "$report"' EXIT
cat > "$scene" <<'TOML'
[camera]
eye = [0, 1, -5]
look_at = [0, 1, 0]
fov = 40
[materials.m]
albedo = 0.5
[[spheres]]
center = [0, 1, 0]
radius = 1
material = "m"
TOML
# The dev profile (opt-level 2): memory does not depend on optimisation.
cargo build -q -p whitted
/usr/bin/time -v target/debug/whitted "$scene" -o "$image" \
    --width 8192 --height 8192 --spp 1 --quiet 2> "$report"
kilobytes="$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$report")"
pixels=$((8192 * 8192))
mkdir -p book/src/generated
awk -v kb="$kilobytes" -v px="$pixels" 'BEGIN {
    printf "8192 x 8192 EXR at 1 spp: peak resident memory %d kB, %.1f bytes per pixel\n", kb, kb * 1024 / px
}' > book/src/generated/memory-8192.txt
cat book/src/generated/memory-8192.txt
