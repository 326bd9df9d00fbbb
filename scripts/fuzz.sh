#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (ASan + UBSan) and runs each for FUZZ_SECONDS
# (default 60). Fails on any crash, sanitizer report or broken invariant.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
CXX_FUZZ=${CXX_FUZZ:-clang++-14}
OUT="$BUILD_DIR/fuzz"
mkdir -p "$OUT"

echo "fuzz: building net_parse_fuzzer with $CXX_FUZZ"
"$CXX_FUZZ" -std=c++20 -O1 -g -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -Isrc fuzz/net_parse_fuzzer.cc \
  src/net/codec_parse.cc src/net/codec_format.cc src/net/message.cc src/net/address.cc \
  -o "$OUT/net_parse_fuzzer"

# A fresh working corpus each run, seeded from the committed examples.
rm -rf "$OUT/net_parse_corpus"
mkdir -p "$OUT/net_parse_corpus"
cp fuzz/seeds/* "$OUT/net_parse_corpus/"

echo "fuzz: running net_parse_fuzzer for ${FUZZ_SECONDS}s"
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=abort_on_error=1 \
  "$OUT/net_parse_fuzzer" -max_total_time="$FUZZ_SECONDS" -max_len=1024 -timeout=10 \
  -print_final_stats=1 -artifact_prefix="$OUT/" "$OUT/net_parse_corpus" \
  > "$OUT/net_parse_fuzzer.log" 2>&1 || {
  status=$?
  tail -n 60 "$OUT/net_parse_fuzzer.log"
  echo "fuzz: net_parse_fuzzer FAILED (exit $status); artifacts in $OUT" >&2
  exit 1
}
grep -E "^stat::number_of_executed_units|^Done" "$OUT/net_parse_fuzzer.log" || true
echo "fuzz: net_parse_fuzzer passed"
