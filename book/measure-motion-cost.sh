#!/usr/bin/env bash
# Measures what chapter 5's motion costs a scene that has none: chapter 4's
# and chapter 5's release binaries render the same static scenes
# alternately, ROUNDS times each (interleaved, so that a change in the
# machine's load hits both alike), and the script prints each run's time
# per ray and the mean per binary and scene. textured.toml has triangles,
# whose per-ray shear the moving shapes must not disturb.
#
#   book/measure-motion-cost.sh [ROUNDS=5] [OUT=target/motion-cost.md]
#
# Writes its table to OUT (and prints it); the book includes
# book/src/generated/motion-cost.md, written by passing that path on a
# quiet machine. The script prints `uptime` before and after.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
rounds="${1:-5}"
out="${2:-target/motion-cost.md}"
cargo build --release -q -p depth-of-field -p motion-blur
scenes=(scenes/textured.toml scenes/showcase.toml scenes/whitted.toml)
binaries=(depth-of-field motion-blur)
results="$(mktemp)"
trap 'rm -f "$results"' EXIT
load_before="$(uptime | sed -E 's/.*load average: //')"
uptime
for round in $(seq "$rounds"); do
    for scene in "${scenes[@]}"; do
        for binary in "${binaries[@]}"; do
            line="$(target/release/"$binary" "$scene" -o target/motion-cost.png --stats 2>&1 | grep "^$binary: ")"
            seconds="$(sed -E 's/.* in ([0-9.]+) s,.*/\1/' <<< "$line")"
            rays="$(sed -E 's/.*= ([0-9]+);.*/\1/' <<< "$line")"
            ns="$(awk -v s="$seconds" -v r="$rays" 'BEGIN { printf "%.2f", 1e9 * s / r }')"
            echo "round $round $binary $scene: $seconds s, $rays rays, $ns ns/ray"
            echo "$binary $scene $ns" >> "$results"
        done
    done
done
load_after="$(uptime | sed -E 's/.*load average: //')"
uptime
rm -f target/motion-cost.png
{
    echo "| scene | chapter 4, ns per ray | chapter 5, ns per ray | ratio |"
    echo "| --- | --- | --- | --- |"
    for scene in "${scenes[@]}"; do
        four="$(awk -v s="$scene" '$1 == "depth-of-field" && $2 == s { t += $3; n++ } END { printf "%.2f", t / n }' "$results")"
        five="$(awk -v s="$scene" '$1 == "motion-blur" && $2 == s { t += $3; n++ } END { printf "%.2f", t / n }' "$results")"
        ratio="$(awk -v a="$four" -v b="$five" 'BEGIN { printf "%.3f", b / a }')"
        echo "| \`$scene\` | $four | $five | $ratio |"
    done
    echo
    echo "$rounds rounds; load average (1, 5, 15 min) $load_before before, $load_after after."
} | tee "$out"
