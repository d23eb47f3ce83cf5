#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs each for SECONDS (default
# 60) on its committed corpus: the scene parser, the texture decoder, then
# the .vol grid decoder.
# A crash fails the script and leaves the reproducer in build/fuzz/artifacts/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
"$root/deploy/build.sh" fuzz
out="$root/build/fuzz/artifacts"
mkdir -p "$out" "$root/build/fuzz/corpus"
cp -n "$root"/tests/renderer/scene/corpus/*.xml "$root/build/fuzz/corpus/" 2>/dev/null || true
"$root/build/fuzz/tests/fuzz/scene_parser_fuzzer" -max_total_time="$seconds" -timeout=10 \
  -rss_limit_mb=4096 -artifact_prefix="$out/" -print_final_stats=1 \
  "$root/build/fuzz/corpus" 2>&1 | tail -n 15
mkdir -p "$root/build/fuzz/bitmap_corpus"
cp -n "$root"/tests/fuzz/bitmap_corpus/* "$root/build/fuzz/bitmap_corpus/" 2>/dev/null || true
"$root/build/fuzz/tests/fuzz/bitmap_decoder_fuzzer" -max_total_time="$seconds" -timeout=10 \
  -rss_limit_mb=4096 -artifact_prefix="$out/" -print_final_stats=1 \
  "$root/build/fuzz/bitmap_corpus" 2>&1 | tail -n 15
mkdir -p "$root/build/fuzz/vol_corpus"
cp -n "$root"/tests/fuzz/vol_corpus/* "$root/build/fuzz/vol_corpus/" 2>/dev/null || true
"$root/build/fuzz/tests/fuzz/vol_decoder_fuzzer" -max_total_time="$seconds" -timeout=10 \
  -rss_limit_mb=4096 -artifact_prefix="$out/" -print_final_stats=1 \
  "$root/build/fuzz/vol_corpus" 2>&1 | tail -n 15
