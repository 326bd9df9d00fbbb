#!/usr/bin/env bash
# The whole test suite: installs packages, builds, runs every ctest test, the fuzzers, then the
# sanitizer trees (scripts/sanitizers.sh; SANITIZERS=0 skips them). Prints the wall time of each
# part. Fails when a part fails, or when the run changed the source tree (git status: a test or
# the fuzzers must write only into build directories).
set -euo pipefail
cd "$(dirname "$0")/.."
tree_state() { git status --porcelain 2> /dev/null || true; }
before=$(tree_state)
start=$(date +%s)
bash scripts/build.sh
echo "test: build: $(($(date +%s) - start)) s wall"
BUILD_DIR=${BUILD_DIR:-build}
# Every test runs once: a failure fails the suite (no retries, so a flaky test cannot hide).
start=$(date +%s)
(cd "$BUILD_DIR" && ctest --output-on-failure -j "${JOBS:-$(nproc)}" --timeout 600)
echo "test: ctest: $(($(date +%s) - start)) s wall"
if [ -x scripts/fuzz.sh ]; then
  start=$(date +%s)
  bash scripts/fuzz.sh
  echo "test: fuzz: $(($(date +%s) - start)) s wall"
fi
if [ "${SANITIZERS:-1}" != 0 ]; then
  bash scripts/sanitizers.sh
fi
after=$(tree_state)
if [ "$before" != "$after" ]; then
  echo "test: the run changed the source tree (git status --porcelain before and after):" >&2
  diff <(echo "$before") <(echo "$after") >&2 || true
  exit 1
fi
