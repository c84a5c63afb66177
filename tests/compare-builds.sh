#!/usr/bin/env bash
# Times two commits' release binaries side by side, in one run, alternating,
# on the scenes of chapters 1 and 2: the A/B measurement behind a closing
# note's "before/after" figures. Builds each commit in a git worktree under
# target/compare-builds/ (nothing tracked is touched; after `cargo clean`,
# `git worktree prune` forgets them).
#
#   tests/compare-builds.sh BEFORE [AFTER=HEAD] [ROUNDS=5]
#
# COMPARE_FLAGS adds flags to every render, to time another strategy than
# the default: COMPARE_FLAGS="--sampler sobol --spp 64" tests/compare-builds.sh ...
# COMPARE_SCENES replaces the renders, as "binary scene" pairs separated by
# commas (each chapter's binary is named as its package):
# COMPARE_SCENES="depth-of-field scenes/thin-lens.toml" tests/compare-builds.sh ...
#
# Prints every run's wall time and the binary's own summary line, then the
# mean wall time per commit and scene. Say how loaded the machine was: the
# script prints `uptime` before and after.
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$repo_root"
before="$(git rev-parse --short "${1:?usage: tests/compare-builds.sh BEFORE [AFTER] [ROUNDS]}")"
after="$(git rev-parse --short "${2:-HEAD}")"
rounds="${3:-5}"
work="target/compare-builds"
mkdir -p "$work"

scenes=("whitted scenes/whitted.toml" "soft-shadows scenes/soft-shadows.toml")
if [[ -n "${COMPARE_SCENES:-}" ]]; then
    IFS=, read -r -a scenes <<< "$COMPARE_SCENES"
fi
packages=()
for entry in "${scenes[@]}"; do
    read -r binary _ <<< "$entry"
    packages+=(-p "$binary")
done

build() {
    local commit="$1" dir="$work/$1"
    if [[ ! -d "$dir" ]]; then
        git worktree add --detach -q "$dir" "$commit"
    fi
    (cd "$dir" && cargo build --release -q "${packages[@]}")
}
build "$before"
build "$after"

uptime
read -r -a flags <<< "${COMPARE_FLAGS:-}"
echo "flags: ${flags[*]:-(none)}"
results="$(mktemp)"
trap 'rm -f "$results"' EXIT
for round in $(seq "$rounds"); do
    for commit in "$before" "$after"; do
        for entry in "${scenes[@]}"; do
            read -r binary scene <<< "$entry"
            start=$(date +%s.%N)
            line=$("$work/$commit/target/release/$binary" "$scene" -o "$work/out.exr" --threads 2 "${flags[@]}" 2>&1 | tail -1)
            end=$(date +%s.%N)
            seconds=$(echo "$end - $start" | bc)
            echo "$round $commit $binary $seconds | $line"
            echo "$commit $binary $seconds" >> "$results"
        done
    done
done
uptime
echo "wall time over $rounds rounds (seconds): mean, median"
# The median too: on a shared machine one run in a few can take a fifth
# longer, which moves the mean of five by more than a change's effect.
sort -k1,2 -k3,3n "$results" | awk '
    function report() { if (n) printf "  %s %.3f %.3f\n", key, sum / n, (n % 2 ? v[(n + 1) / 2] : (v[n / 2] + v[n / 2 + 1]) / 2) }
    { k = $1 " " $2; if (k != key) { report(); key = k; n = 0; sum = 0 } v[++n] = $3; sum += $3 }
    END { report() }'
