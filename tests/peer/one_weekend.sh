#!/usr/bin/env bash
# Ray Tracing in One Weekend's own C++ program against this course's
# chapter 1 on the book's cover scene (scenes/one-weekend.toml), one thread
# each, on this machine, interleaved ("Acceleration" appendix).
#
#   tests/peer/one_weekend.sh [--book] [WIDTH] [SPP] [ROUNDS]   # default 400 10 3
#
# Prints a markdown table and writes it to target/peer/one-weekend.md, or
# with --book to book/src/reports/one-weekend-peer.md, which the book's
# "Acceleration" appendix includes.
#
# Fetches the book's code (https://github.com/RayTracing/raytracing.github.io,
# or the git directory in $RTIOW_GIT_DIR) into target/peer/rtiow/, builds
# src/InOneWeekend with g++ -O3, and edits only its main.cc's image width,
# samples per pixel and defocus angle (0: no depth of field, which is
# chapter 4's effect). Nothing of it is kept in the repository. Then renders
# ROUNDS times with each, alternating, and prints camera paths per second:
# WIDTH x WIDTH*9/16 x SPP over the wall-clock time of the whole run
# (scene set-up and image output included, on both sides).
#
# The work per camera path differs, and the table says so: the book's
# program is a path tracer (one ray per bounce, up to 20, every sphere
# tested, no shadow rays); chapter 1 is a Whitted ray tracer (a shadow ray
# to the light at every diffuse hit, a reflected and a refracted ray at
# glass, up to 20 bounces deep, through the bounding volume hierarchy).
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
table=target/peer/one-weekend.md
if [ "${1:-}" = "--book" ]; then
    table=book/src/reports/one-weekend-peer.md
    shift
fi
width=${1:-400}
spp=${2:-10}
rounds=${3:-3}
height=$((width * 9 / 16))
work=target/peer/rtiow
mkdir -p "$work"

if [ ! -f "$work/src/InOneWeekend/main.cc" ]; then
    if [ -n "${RTIOW_GIT_DIR:-}" ]; then
        git --git-dir="$RTIOW_GIT_DIR" archive HEAD src/InOneWeekend | tar -x -C "$work"
    else
        rm -rf "$work/clone"
        git clone --quiet --depth 1 https://github.com/RayTracing/raytracing.github.io "$work/clone"
        git -C "$work/clone" archive HEAD src/InOneWeekend | tar -x -C "$work"
    fi
fi
revision=$( (git --git-dir="${RTIOW_GIT_DIR:-$work/clone/.git}" rev-parse --short HEAD) 2>/dev/null || echo unknown)

main="$work/src/InOneWeekend/main.cc"
sed -e "s/cam.image_width *= [0-9]*;/cam.image_width = $width;/" \
    -e "s/cam.samples_per_pixel *= [0-9]*;/cam.samples_per_pixel = $spp;/" \
    -e "s/cam.defocus_angle *= [0-9.]*;/cam.defocus_angle = 0;/" \
    "$main" > "$work/main_edited.cc"
for setting in "image_width = $width;" "samples_per_pixel = $spp;" "defocus_angle = 0;" "max_depth         = 20;"; do
    grep -qF "$setting" "$work/main_edited.cc" || { echo "main.cc no longer has '$setting'" >&2; exit 1; }
done
cp "$work/main_edited.cc" "$work/src/InOneWeekend/main_edited.cc"
g++ -O3 -o "$work/rtiow" "$work/src/InOneWeekend/main_edited.cc"
cargo build --release --quiet -p whitted
ours=target/release/whitted

paths=$((width * height * spp))
seconds() { # command... -> wall-clock seconds
    local start end
    start=$(date +%s.%N)
    "$@"
    end=$(date +%s.%N)
    echo "$end - $start" | bc -l
}
{
echo "<div class=\"report-table\">"
echo
echo "| round | program | seconds | camera paths/s |"
echo "| ---: | --- | ---: | ---: |"
for round in $(seq 1 "$rounds"); do
    t=$(seconds sh -c "'$work/rtiow' > '$work/rtiow.ppm' 2>/dev/null")
    printf '| %d | RTIOW %s (g++ -O3) | %.2f | %.0f |\n' "$round" "$revision" "$t" "$(echo "$paths / $t" | bc -l)"
    t=$(seconds "$ours" scenes/one-weekend.toml --threads 1 --quiet \
        --width "$width" --height "$height" --spp "$spp" -o "$work/ours.png")
    printf '| %d | chapter 1 (whitted) | %.2f | %.0f |\n' "$round" "$t" "$(echo "$paths / $t" | bc -l)"
done
echo
echo "</div>"
echo
echo "$width × $height pixels, $spp samples per pixel, one thread each, $(uname -m), 1-minute load average $(cut -d' ' -f1 /proc/loadavg) at the end."
echo "Rays cast by chapter 1 in its last run:"
"$ours" scenes/one-weekend.toml --threads 1 --width "$width" --height "$height" --spp "$spp" \
    --stats -o "$work/ours.png" 2>&1 | tail -n 1 | sed -e 's/.*rays: /rays: /' -e 's/; wrote.*//'
} | tee "$table"
echo "wrote $table; images: $work/rtiow.ppm and $work/ours.png"
