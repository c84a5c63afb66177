#!/usr/bin/env bash
# Regenerates every figure and report of the book: the renders, with the
# chapters' own binaries, into book/src/images/; the one-line render summary
# quoted by chapter 1, into book/src/generated/; the sampler point-set
# pictures, into book/src/images/point-sets/; and the speed-versus-error
# reports, into book/src/reports/. Run it from anywhere:
# `book/render-figures.sh`.
#
# The renders and point sets are deterministic (same scene, seed and settings
# give the same bytes on any number of threads), so re-running the script
# changes them only when the code or the scene changed. The reports' errors
# are deterministic too, but their timings are not: run the script on a quiet
# machine before publishing them.
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"

images=book/src/images
mkdir -p "$images"

echo "building the chapter binaries and the figure tools (release)..."
cargo build --release -q -p whitted -p soft-shadows -p rough-reflection -p depth-of-field -p motion-blur -p tools

# render CHAPTER SCENE OUTPUT [FLAGS...]: one figure, with the chapter's binary.
render() {
    local chapter="$1" scene="$2" output="$3"
    shift 3
    echo "  $output <- $chapter $scene $*"
    cargo run --release -q -p "$chapter" -- "$scene" -o "$output" --quiet "$@"
}

echo "rendering chapter 1 figures..."
# The chapter's title image, at the scene's own settings spelt out. This one
# render keeps its one-line summary (time, rays by kind, Mrays/s), which the
# chapter's "Run it" section includes; it names the number of threads used.
echo "  $images/whitted.png <- whitted scenes/whitted.toml (with its summary)"
mkdir -p book/src/generated
log="$(mktemp)"
summary="$(mktemp)"
trap 'rm -f "$log" "$summary"' EXIT
if ! cargo run --release -q -p whitted -- scenes/whitted.toml -o "$images/whitted.png" \
    --width 640 --height 480 --spp 16 --stats 2> "$log"; then
    cat "$log" >&2
    exit 1
fi
# Keep only the summary line (cargo may replay compiler warnings on stderr).
# Chapter 1's "Run it" section describes its format, e.g.
#   whitted: 640x480 at 16 spp (stratified sampler) on 2 threads in 0.731 s, 39.76 Mrays/s; rays: ...
# (the rays by kind are there because of --stats)
# so a line that no longer matches it stops the script rather than the book
# quoting something else.
summary_format='^whitted: [0-9]+x[0-9]+ at [0-9]+ spp \([a-z_]+ sampler[^)]*\) on [0-9]+ threads? in [0-9.]+ s, [0-9.]+ Mrays/s; rays: '
if ! grep -E "$summary_format" "$log" > "$summary"; then
    echo "render-figures: the whitted binary printed no summary line in the expected format:" >&2
    cat "$log" >&2
    exit 1
fi
if [[ "$(wc -l < "$summary")" -ne 1 ]]; then
    echo "render-figures: expected one summary line, got:" >&2
    cat "$summary" >&2
    exit 1
fi
# Only a good line replaces the one the book quotes.
cp "$summary" book/src/generated/whitted-summary.txt

# Anti-aliasing: the same small image with one jittered sample per pixel and
# with a 4 x 4 stratified grid.
render whitted scenes/whitted.toml "$images/whitted-160x120-1spp.png" --width 160 --height 120 --spp 1
render whitted scenes/whitted.toml "$images/whitted-160x120-16spp.png" --width 160 --height 120 --spp 16

# Direct lighting only: no mirror or refracted rays.
render whitted scenes/whitted.toml "$images/whitted-depth-0.png" --width 320 --height 240 --spp 16 --max-depth 0

# The appendix's example scene, which uses every table of the format.
render whitted book/src/example-scene.toml "$images/example-scene.png"

if [[ -f scenes/textured.toml ]]; then
    render whitted scenes/textured.toml "$images/textured.png" --width 640 --height 480 --spp 16
fi

echo "rendering chapter 2 figures..."
# The chapter's title image, keeping its summary line as for chapter 1.
echo "  $images/soft-shadows-title.png <- soft-shadows scenes/soft-shadows.toml (with its summary)"
if ! cargo run --release -q -p soft-shadows -- scenes/soft-shadows.toml -o "$images/soft-shadows-title.png" \
    --width 640 --height 480 --spp 16 --stats 2> "$log"; then
    cat "$log" >&2
    exit 1
fi
if ! grep -E "${summary_format/whitted/soft-shadows}" "$log" > "$summary" || [[ "$(wc -l < "$summary")" -ne 1 ]]; then
    echo "render-figures: the soft-shadows binary printed no single summary line in the expected format:" >&2
    cat "$log" >&2
    exit 1
fi
cp "$summary" book/src/generated/soft-shadows-summary.txt

# Chapter 2's showcase, at the scene's own settings; its summary line is
# included by chapter 2's "Run it" section.
echo "  $images/showcase.png <- soft-shadows scenes/showcase.toml (with its summary)"
if ! cargo run --release -q -p soft-shadows -- scenes/showcase.toml -o "$images/showcase.png" --stats 2> "$log"; then
    cat "$log" >&2
    exit 1
fi
if ! grep -E "${summary_format/whitted/soft-shadows}" "$log" > "$summary" || [[ "$(wc -l < "$summary")" -ne 1 ]]; then
    echo "render-figures: the soft-shadows binary printed no single summary line for the showcase:" >&2
    cat "$log" >&2
    exit 1
fi
cp "$summary" book/src/generated/showcase-summary.txt

# The 2005 project's two comparison images (commands from the scene's header).
render soft-shadows scenes/soft-shadows-seed.toml "$images/soft-shadows-seed-random_jitter.png" \
    --light-sampling area --shadow-rays 16 --shadow-jitter random_jitter
render soft-shadows scenes/soft-shadows-seed.toml "$images/soft-shadows-seed-constant_jitter.png" \
    --light-sampling area --shadow-rays 16 --shadow-jitter constant_jitter

# The light-size sweep: zero size, 0.5 m, 2 m and 4 m at the same power.
render soft-shadows scenes/soft-shadows-point.toml "$images/soft-shadows-point.png"
render soft-shadows scenes/soft-shadows-small.toml "$images/soft-shadows-small.png"
render soft-shadows scenes/soft-shadows.toml "$images/soft-shadows.png"
render soft-shadows scenes/soft-shadows-large.toml "$images/soft-shadows-large.png"

echo "rendering chapter 3 figures..."
# The chapter's title image, keeping its summary line as for chapters 1 and 2.
echo "  $images/rough-reflection-title.png <- rough-reflection scenes/rough-reflection.toml (with its summary)"
if ! cargo run --release -q -p rough-reflection -- scenes/rough-reflection.toml \
    -o "$images/rough-reflection-title.png" --width 640 --height 480 --spp 16 --stats 2> "$log"; then
    cat "$log" >&2
    exit 1
fi
if ! grep -E "${summary_format/whitted/rough-reflection}" "$log" > "$summary" || [[ "$(wc -l < "$summary")" -ne 1 ]]; then
    echo "render-figures: the rough-reflection binary printed no single summary line in the expected format:" >&2
    cat "$log" >&2
    exit 1
fi
cp "$summary" book/src/generated/rough-reflection-summary.txt

# The three estimators side by side, one lobe ray per camera sample, 16 spp.
for estimator in seed uniform importance; do
    render rough-reflection scenes/rough-reflection.toml "$images/rough-reflection-$estimator.png" \
        --gloss-estimator "$estimator"
done
# The splitting form: the 2005 project's 16 rays per rough hit at 1 spp.
render rough-reflection scenes/rough-reflection.toml "$images/rough-reflection-seed-16-rays.png" \
    --gloss-estimator seed --gloss-rays 16 --spp 1
render rough-reflection scenes/rough-reflection.toml "$images/rough-reflection-importance-16-rays.png" \
    --gloss-rays 16 --spp 1
# The rough mirrors that chapter 3 renders beside Mitsuba 3 (tests/peer/).
render rough-reflection scenes/rough-mirrors.toml "$images/rough-mirrors.png"

# The 2005 project's eight images (commands from the scenes' headers).
for scene in scenes/rough-seed-*.toml; do
    name="$(basename "$scene" .toml)"
    render rough-reflection "$scene" "$images/$name.png" --gloss-estimator seed --gloss-rays 16
done

echo "rendering chapter 4 figures..."
# The chapter's title image, keeping its summary line as for chapters 1 to 3.
echo "  $images/depth-of-field-title.png <- depth-of-field scenes/depth-of-field.toml (with its summary)"
if ! cargo run --release -q -p depth-of-field -- scenes/depth-of-field.toml \
    -o "$images/depth-of-field-title.png" --width 640 --height 480 --stats 2> "$log"; then
    cat "$log" >&2
    exit 1
fi
if ! grep -E "${summary_format/whitted/depth-of-field}" "$log" > "$summary" || [[ "$(wc -l < "$summary")" -ne 1 ]]; then
    echo "render-figures: the depth-of-field binary printed no single summary line in the expected format:" >&2
    cat "$log" >&2
    exit 1
fi
cp "$summary" book/src/generated/depth-of-field-summary.txt

# The square aperture of the same half-width.
render depth-of-field scenes/depth-of-field.toml "$images/depth-of-field-square.png" --aperture square
# The 2005 project's two images (commands from the scenes' headers), and the
# first at twice the resolution: its lens is in pixels.
render depth-of-field scenes/dof-seed-128.toml "$images/dof-seed-128.png" --lens-samples 16
render depth-of-field scenes/dof-seed-160.toml "$images/dof-seed-160.png" --lens-samples 16
render depth-of-field scenes/dof-seed-128.toml "$images/dof-seed-128-640.png" --lens-samples 16 \
    --width 640 --height 480

echo "rendering chapter 5 figures..."
# The closing scene, the course's cover, at its own settings, keeping its
# summary line: chapter 5's run page quotes its render time (the issue's
# budget is 30 s on 2 cores).
echo "  $images/closing.png <- motion-blur scenes/closing.toml (with its summary)"
if ! cargo run --release -q -p motion-blur -- scenes/closing.toml -o "$images/closing.png" \
    --stats 2> "$log"; then
    cat "$log" >&2
    exit 1
fi
if ! grep -E "${summary_format/whitted/motion-blur}" "$log" > "$summary" || [[ "$(wc -l < "$summary")" -ne 1 ]]; then
    echo "render-figures: the motion-blur binary printed no single summary line in the expected format:" >&2
    cat "$log" >&2
    exit 1
fi
cp "$summary" book/src/generated/closing-summary.txt
for scheme in shared_pattern decorrelated; do
    render motion-blur scenes/motion-seed.toml "$images/motion-seed-$scheme.png" --time-scheme "$scheme"
    render motion-blur scenes/motion-thin-fast.toml "$images/motion-thin-fast-$scheme.png" \
        --time-scheme "$scheme"
done
render motion-blur scenes/motion-seed-two-spheres.toml "$images/motion-seed-two-spheres.png"
render motion-blur scenes/motion-soft-shadows.toml "$images/motion-soft-shadows.png"

# Chapter 1's recursion page: what the ray tree's cut-offs save (timings: a
# quiet machine, as for the reports).
echo "measuring the ray tree's cut-offs..."
cargo run --release -q -p tools --bin ray-tree -- --book

# The sampling appendix: where each sampler puts one pixel's samples.
echo "drawing the samplers' point sets..."
cargo run --release -q -p tools --bin point-sets -- --book

# The adaptive sampling appendix: how many samples each pixel took.
echo "drawing the adaptive sample counts..."
cargo run --release -q -p tools --bin sample-counts -- --book

# The acceleration appendix: the cover of Ray Tracing in One Weekend, and
# the time per ray against the number of shapes, with and without the
# bounding volume hierarchy (timings: a quiet machine, as for the reports).
# Its comparison with the book's own C++ program needs g++ and the network:
# tests/peer/one_weekend.sh --book, run by hand.
echo "rendering the acceleration appendix's figure and timing the hierarchy..."
render whitted scenes/one-weekend.toml "$images/one-weekend.png" --width 600 --height 338
cargo run --release -q -p tools --bin acceleration -- --book

# Speed against error for every strategy of every chapter (slow: it renders
# each chapter's scene many times, and its converged reference once, cached
# under target/report-cache/).
echo "measuring speed against error (the reports)..."
cargo run --release -q -p tools --bin report -- --book

echo "done: figures in $images/, reports in book/src/reports/"
