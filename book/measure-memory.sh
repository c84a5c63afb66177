#!/usr/bin/env bash
# Measures the peak memory of the largest image the renderer accepts, an
# 8192 x 8192 image of a one-sphere scene: as EXR and as PNG at 1 sample
# per pixel, with --adaptive-spp, and with --variance. Writes the figures
# that the scene-format appendix quotes to book/src/generated/memory-8192.txt.
# Needs GNU time (/usr/bin/time -v); takes a few minutes on two cores. Run
# from the repository root.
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
pixels=$((8192 * 8192))
mkdir -p book/src/generated
output=book/src/generated/memory-8192.txt
: > "$output"
# One line per way of rendering: what it adds to the film shows in the
# bytes per pixel.
measure() {
    local label="$1"
    shift
    /usr/bin/time -v target/debug/whitted "$scene" --width 8192 --height 8192 --quiet "$@" \
        2> "$report"
    local kilobytes
    kilobytes="$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$report")"
    awk -v label="$label" -v kb="$kilobytes" -v px="$pixels" 'BEGIN {
        printf "%-40s peak resident memory %8d kB, %5.1f bytes per pixel\n", label ":", kb, kb * 1024 / px
    }' >> "$output"
}
measure "8192 x 8192 EXR at 1 spp" -o "$image" --spp 1
measure "8192 x 8192 PNG at 1 spp" -o "${image%.exr}.png" --spp 1
measure "8192 x 8192 EXR, --adaptive-spp at 4 spp" -o "$image" --spp 4 --adaptive-spp
measure "8192 x 8192 EXR, --variance at 16 spp" -o "$image" --spp 16 \
    --variance "${image%.exr}-variance.exr"
cat "$output"
