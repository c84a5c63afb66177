#!/usr/bin/env bash
# Times the README's two commands as a newcomer meets them: a fresh clone of
# the current commit, an empty target directory, then the first image and
# the whole test suite. Run it on an idle machine; it prints `uptime` before
# and after so the reader can judge.
#
#   book/measure-first-build.sh
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
clone="$(mktemp -d)"
trap 'rm -rf "$clone"' EXIT
git clone -q "$repo_root" "$clone"
cd "$clone"
uptime
start=$(date +%s.%N)
cargo run -q -p depth-of-field -- scenes/depth-of-field.toml -o target/depth-of-field.png 2>&1 | tail -1
middle=$(date +%s.%N)
cargo test -q --workspace 2>&1 | grep -E "^test result" | awk '{p += $4; f += $6} END {print p " passed, " f " failed"}'
end=$(date +%s.%N)
uptime
printf 'first command: %.0f s; second command: %.0f s; both: %.0f s\n' \
    "$(echo "$middle - $start" | bc)" "$(echo "$end - $middle" | bc)" "$(echo "$end - $start" | bc)"
