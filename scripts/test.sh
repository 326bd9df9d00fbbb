#!/usr/bin/env bash
# The whole test suite: installs packages, builds, runs every ctest test, then the fuzzers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
BUILD_DIR=${BUILD_DIR:-build}
# Every test runs once: a failure fails the suite (no retries, so a flaky test cannot hide).
(cd "$BUILD_DIR" && ctest --output-on-failure -j "${JOBS:-$(nproc)}" --timeout 600)
if [ -x scripts/fuzz.sh ]; then
  bash scripts/fuzz.sh
fi
