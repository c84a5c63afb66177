#!/usr/bin/env bash
# Times the README's two commands as a newcomer meets them: a fresh clone of
# the current commit, an empty target directory, then the first image (the
# README's first command, exactly) and the whole test suite (its second).
# Run it on an idle machine; it prints `uptime` before and after so the
# reader can judge.
#
#   book/measure-first-build.sh            # print the times
#   book/measure-first-build.sh --readme   # also write them into README.md,
#                                          # between its first-build markers
#   book/measure-first-build.sh --phases   # the same build and tests, split
#                                          # into build, render, test build
#                                          # and test run, with cargo's
#                                          # --timings reports copied to
#                                          # target/first-build-timings/
set -euo pipefail
repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
write_readme=false
phases=false
case "${1:-}" in
  --readme) write_readme=true ;;
  --phases) phases=true ;;
  "") ;;
  *) echo "usage: book/measure-first-build.sh [--readme | --phases]" >&2; exit 2 ;;
esac
clone="$(mktemp -d)"
trap 'rm -rf "$clone"' EXIT
git clone -q "$repo_root" "$clone"
cd "$clone"
load_before="$(uptime | sed 's/.*load average: //')"
echo "load average before: $load_before"
seconds_since() { printf '%.1f' "$(echo "$(date +%s.%N) - $1" | bc)"; }
if $phases; then
  start=$(date +%s.%N)
  cargo build -q -p motion-blur --timings
  build=$(seconds_since "$start")
  start=$(date +%s.%N)
  target/debug/motion-blur scenes/closing.toml -o target/closing.png 2>&1 | tail -1
  render=$(seconds_since "$start")
  start=$(date +%s.%N)
  cargo test -q --workspace --no-run --timings
  test_build=$(seconds_since "$start")
  start=$(date +%s.%N)
  cargo test -q --workspace 2>&1 | grep -E "^test result" | awk '{p += $4; f += $6} END {print p " passed, " f " failed"}'
  test_run=$(seconds_since "$start")
  echo "load average after: $(uptime | sed 's/.*load average: //')"
  echo "build $build s, render $render s, test build $test_build s, test run $test_run s"
  mkdir -p "$repo_root/target/first-build-timings"
  cp target/cargo-timings/cargo-timing-*.html "$repo_root/target/first-build-timings/"
  echo "cargo's timing reports (first the build, then the test build): target/first-build-timings/"
  exit 0
fi
start=$(date +%s.%N)
cargo run -q -p motion-blur -- scenes/closing.toml -o target/closing.png 2>&1 | tail -1
middle=$(date +%s.%N)
cargo test -q --workspace 2>&1 | grep -E "^test result" | awk '{p += $4; f += $6} END {print p " passed, " f " failed"}'
end=$(date +%s.%N)
load_after="$(uptime | sed 's/.*load average: //')"
echo "load average after: $load_after"
first=$(printf '%.0f' "$(echo "$middle - $start" | bc)")
second=$(printf '%.0f' "$(echo "$end - $middle" | bc)")
both=$(printf '%.0f' "$(echo "$end - $start" | bc)")
echo "first command: $first s; second command: $second s; both: $both s"

if $write_readme; then
  cores=$(nproc)
  block="Measured by \`book/measure-first-build.sh --readme\` on $(date -u +%Y-%m-%d), on a
$cores-core machine, from a fresh clone with an empty \`target/\`: the first
command took $first s (building everything it needs and rendering) and the
test command $second s after it, $both s in all. (Load average before:
$load_before; after: $load_after.)"
  python3 - "$repo_root/README.md" "$block" <<'EOF'
import re, sys
path, block = sys.argv[1], sys.argv[2]
text = open(path, encoding="utf-8").read()
begin, end = "<!-- first-build:begin -->", "<!-- first-build:end -->"
if begin not in text or end not in text:
    sys.exit(f"{path}: the markers {begin} and {end} are missing")
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
open(path, "w", encoding="utf-8").write(f"{head}{begin}\n{block}\n{end}{tail}")
EOF
  echo "wrote the times into README.md"
fi
