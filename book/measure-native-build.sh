#!/usr/bin/env bash
# Measures what building for this machine's own processor gains: the
# release binaries of chapters 1 and 2 built as usual (for any x86-64,
# whose vector instructions are SSE2's) and with
# RUSTFLAGS="-C target-cpu=native" (AVX2 and the three-operand forms of
# every vector instruction, where the processor has them), timed
# alternately in one run on each chapter's scene, and their images
# compared byte for byte. Writes the lines the Acceleration appendix
# quotes to book/src/generated/native-build.txt.
#
#   book/measure-native-build.sh [ROUNDS=7]
#
# Run from the repository root. The native build goes to target/native, so
# the usual one is not rebuilt. Say how loaded the machine was: the script
# prints `uptime` before and after.
set -euo pipefail
rounds="${1:-7}"
cargo build --release -q -p whitted -p soft-shadows
RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR=target/native \
    cargo build --release -q -p whitted -p soft-shadows
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
scenes=("whitted scenes/whitted.toml" "soft-shadows scenes/soft-shadows.toml")
builds=("portable target/release" "native target/native/release")

uptime
for round in $(seq "$rounds"); do
    for entry in "${scenes[@]}"; do
        read -r binary scene <<< "$entry"
        for build in "${builds[@]}"; do
            read -r name dir <<< "$build"
            line=$("$dir/$binary" "$scene" -o "$work/$binary-$name.exr" --threads 2 2>&1 | tail -1)
            # The render's own time, from its summary line ("in 1.234 s").
            seconds=$(sed -n 's/.* in \([0-9.]*\) s, .*/\1/p' <<< "$line")
            echo "$binary $name $seconds" >> "$work/times"
        done
    done
done
uptime

mkdir -p book/src/generated
output=book/src/generated/native-build.txt
: > "$output"
cpu="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)"
echo "$(nproc) cores of an $cpu; median of $rounds alternating runs on 2 threads" >> "$output"
for entry in "${scenes[@]}"; do
    read -r binary scene <<< "$entry"
    if cmp -s "$work/$binary-portable.exr" "$work/$binary-native.exr"; then
        same="byte-identical images"
    else
        same="IMAGES DIFFER"
    fi
    median() { grep "^$binary $1 " "$work/times" | awk '{print $3}' | sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
    portable=$(median portable)
    native=$(median native)
    awk -v b="$binary" -v s="$scene" -v p="$portable" -v n="$native" -v same="$same" 'BEGIN {
        printf "%-13s %-28s portable %.3f s, native %.3f s: %.2fx, %s\n", b, s, p, n, p / n, same
    }' >> "$output"
done
cat "$output"
