#!/usr/bin/env bash
# Builds the libFuzzer targets with clang-14 (ASan + UBSan) and runs each for FUZZ_SECONDS
# (default 30 each, three fuzzers): net_parse_fuzzer (the wire parser),
# endpoint_receive_fuzzer (the endpoint's receive path) and auth_verify_fuzzer (the control-auth
# verifier and its replay window). Fails on any crash, sanitizer report or
# broken invariant. ctest replays the committed corpus with the normal build.
#
#   bash scripts/fuzz.sh               fuzz; new inputs go to $BUILD_DIR/fuzz/corpus/<fuzzer>/
#   bash scripts/fuzz.sh grow-corpus   add the build's finds to fuzz/corpus/<fuzzer>/ (no fuzzing)
#
# A run never writes into the source tree: each fuzzer starts from the committed corpus
# fuzz/corpus/<fuzzer>/ (read only) and from the build's own corpus, and what it finds is merged
# (-merge=1, minimized: only inputs that add coverage) into the build's corpus, so runs in one
# build directory build on each other. Growing the committed corpus is a deliberate step:
# `grow-corpus` adds to fuzz/corpus/<fuzzer>/ only the build's inputs that add coverage to it
# (nothing there is removed or rewritten); review the new files and commit them.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
FUZZ_SECONDS=${FUZZ_SECONDS:-30}
CXX_FUZZ=${CXX_FUZZ:-clang++-14}
MODE=${1:-fuzz}
case "$MODE" in
  fuzz | grow-corpus) ;;
  *)
    echo "usage: scripts/fuzz.sh [fuzz|grow-corpus]" >&2
    exit 2
    ;;
esac
OUT="$BUILD_DIR/fuzz"
mkdir -p "$OUT/obj"
LAUNCHER=$(command -v ccache || true)  # rebuilds of unchanged sources come from the cache
FLAGS=(-std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=all -Isrc)
NET=(src/net/codec_parse.cc src/net/codec_format.cc src/net/message.cc src/net/address.cc
  src/core/ipv4.cc)
AUTH=(src/net/auth.cc src/net/auth_crypto.cc src/net/key_file.cc src/net/replay_window.cc
  src/core/log.cc)
ENDPOINT=(src/net/endpoint.cc src/net/chunking.cc src/net/directory.cc src/net/tap.cc src/net/fault.cc
  src/net/tcp_server.cc src/net/tcp_client.cc src/net/udp_socket.cc src/net/allow_list.cc
  src/net/radio.cc src/net/radio_model.cc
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

# merge <fuzzer> <into> <from...>: adds to <into> the inputs of <from...> that add coverage.
merge() {
  local name=$1 into=$2
  shift 2
  "$OUT/$name" -merge=1 -max_len=1024 "$into" "$@" > "$OUT/$name.merge.log" 2>&1 || {
    tail -n 30 "$OUT/$name.merge.log"
    echo "fuzz: merging $name's inputs into $into failed" >&2
    exit 1
  }
}

# run <fuzzer> [more seed dirs...]: fuzz from both corpora, then merge the finds into the build's.
run() {
  local name=$1 committed="fuzz/corpus/$1" mine="$OUT/corpus/$1" fresh="$OUT/$1.new" before after
  shift
  mkdir -p "$mine"
  rm -rf "$fresh"
  mkdir -p "$fresh"
  echo "fuzz: running $name for ${FUZZ_SECONDS}s"
  # libFuzzer writes new inputs only into the first directory ($fresh); the others are read.
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=abort_on_error=1 \
    "$OUT/$name" -max_total_time="$FUZZ_SECONDS" -max_len=1024 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$OUT/$name-" "$fresh" "$mine" "$committed" "$@" \
    > "$OUT/$name.log" 2>&1 || {
    status=$?
    tail -n 60 "$OUT/$name.log"
    echo "fuzz: $name FAILED (exit $status); the input is in $OUT/$name-*" >&2
    exit 1
  }
  grep -E "^stat::number_of_executed_units|^Done" "$OUT/$name.log" || true
  # The build's corpus and the finds merged into a fresh directory: the smallest set with all
  # their coverage (the committed corpus stays as it is).
  before=$(find "$mine" -type f | wc -l)
  rm -rf "$OUT/$name.min"
  mkdir -p "$OUT/$name.min"
  merge "$name" "$OUT/$name.min" "$mine" "$fresh"
  rm -rf "$mine" "$fresh"
  mv "$OUT/$name.min" "$mine"
  after=$(find "$mine" -type f | wc -l)
  echo "fuzz: $name passed; build corpus $mine: $before -> $after files" \
    "(grow the committed one with: bash scripts/fuzz.sh grow-corpus)"
}

# grow <fuzzer>: adds the build's finds that add coverage to the committed corpus.
grow() {
  local name=$1 committed="fuzz/corpus/$1" mine="$OUT/corpus/$1" before after
  if [ ! -d "$mine" ]; then
    echo "fuzz: no build corpus $mine: run scripts/fuzz.sh first" >&2
    exit 1
  fi
  before=$(find "$committed" -type f | wc -l)
  merge "$name" "$committed" "$mine"
  after=$(find "$committed" -type f | wc -l)
  echo "fuzz: $committed: $before -> $after files (review and commit them)"
}

build net_parse_fuzzer fuzz/net_parse_fuzzer.cc "${NET[@]}"
build endpoint_receive_fuzzer fuzz/endpoint_receive_fuzzer.cc "${NET[@]}" "${ENDPOINT[@]}" \
  "${AUTH[@]}"
build auth_verify_fuzzer fuzz/auth_verify_fuzzer.cc "${NET[@]}" "${AUTH[@]}"
FUZZERS=(net_parse_fuzzer endpoint_receive_fuzzer auth_verify_fuzzer)
if [ "$MODE" = grow-corpus ]; then
  for f in "${FUZZERS[@]}"; do grow "$f"; done
else
  run net_parse_fuzzer fuzz/seeds
  run endpoint_receive_fuzzer
  run auth_verify_fuzzer
fi
