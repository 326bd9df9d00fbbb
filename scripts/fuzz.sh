#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (ASan + UBSan) and runs each for FUZZ_SECONDS
# (default 30 each, three fuzzers): net_parse_fuzzer (the wire parser),
# endpoint_receive_fuzzer (the endpoint's receive path) and auth_verify_fuzzer (the control-auth
# verifier and its replay window). Each run starts from the committed
# corpus fuzz/corpus/<fuzzer>/ and merges what it found back into it (-merge=1, minimized:
# only inputs that add coverage), so runs build on each other; commit the grown corpus. Fails on any
# crash, sanitizer report or broken invariant. ctest replays the corpus with the normal build.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
FUZZ_SECONDS=${FUZZ_SECONDS:-30}
CXX_FUZZ=${CXX_FUZZ:-clang++-14}
OUT="$BUILD_DIR/fuzz"
mkdir -p "$OUT/obj"
LAUNCHER=$(command -v ccache || true)  # rebuilds of unchanged sources come from the cache
FLAGS=(-std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all -Isrc)
NET=(src/net/codec_parse.cc src/net/codec_format.cc src/net/message.cc src/net/address.cc)
AUTH=(src/net/auth.cc src/net/auth_crypto.cc src/net/key_file.cc src/net/replay_window.cc
  src/core/log.cc)
ENDPOINT=(src/net/endpoint.cc src/net/chunking.cc src/net/directory.cc src/net/tap.cc src/net/fault.cc
  src/net/tcp_server.cc src/net/tcp_client.cc src/net/udp_socket.cc src/net/allow_list.cc
  src/core/lockstep_gate.cc)

# build <fuzzer> <sources...>: one object per source (cached), linked to $OUT/<fuzzer>.
build() {
  local name=$1 objs=() src obj
  shift
  echo "fuzz: building $name with $CXX_FUZZ"
  for src in "$@"; do
    obj="$OUT/obj/$(echo "$src" | tr / _).o"
    $LAUNCHER "$CXX_FUZZ" "${FLAGS[@]}" -c "$src" -o "$obj"
    objs+=("$obj")
  done
  "$CXX_FUZZ" "${FLAGS[@]}" "${objs[@]}" -lcrypto -o "$OUT/$name"
}

# run <fuzzer> [more seed dirs...]: fuzz from the corpus, then merge new finds into it.
run() {
  local name=$1 corpus="fuzz/corpus/$1" fresh="$OUT/$1.new" before after
  shift
  mkdir -p "$corpus"
  rm -rf "$fresh"
  mkdir -p "$fresh"
  echo "fuzz: running $name for ${FUZZ_SECONDS}s"
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=abort_on_error=1 \
    "$OUT/$name" -max_total_time="$FUZZ_SECONDS" -max_len=1024 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$OUT/$name-" "$fresh" "$corpus" "$@" \
    > "$OUT/$name.log" 2>&1 || {
    status=$?
    tail -n 60 "$OUT/$name.log"
    echo "fuzz: $name FAILED (exit $status); the input is in $OUT/$name-*" >&2
    exit 1
  }
  grep -E "^stat::number_of_executed_units|^Done" "$OUT/$name.log" || true
  # Corpus and finds merged into a fresh directory: the smallest set with all their coverage.
  before=$(find "$corpus" -type f | wc -l)
  rm -rf "$OUT/$name.min"
  mkdir -p "$OUT/$name.min"
  "$OUT/$name" -merge=1 -max_len=1024 "$OUT/$name.min" "$corpus" "$fresh" \
    > "$OUT/$name.merge.log" 2>&1 || {
    tail -n 30 "$OUT/$name.merge.log"
    echo "fuzz: merging $name's finds into $corpus failed; $corpus is unchanged" >&2
    exit 1
  }
  rm -rf "$corpus"
  mv "$OUT/$name.min" "$corpus"
  after=$(find "$corpus" -type f | wc -l)
  echo "fuzz: $name passed; corpus $corpus: $before -> $after files"
}

build net_parse_fuzzer fuzz/net_parse_fuzzer.cc "${NET[@]}"
build endpoint_receive_fuzzer fuzz/endpoint_receive_fuzzer.cc "${NET[@]}" "${ENDPOINT[@]}" \
  "${AUTH[@]}"
build auth_verify_fuzzer fuzz/auth_verify_fuzzer.cc "${NET[@]}" "${AUTH[@]}"
run net_parse_fuzzer fuzz/seeds
run endpoint_receive_fuzzer
run auth_verify_fuzzer
