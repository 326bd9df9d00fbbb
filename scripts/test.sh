#!/usr/bin/env bash
# The whole test suite: installs packages, builds, runs every ctest test, then the fuzzers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
BUILD_DIR=${BUILD_DIR:-build}
(cd "$BUILD_DIR" && ctest --output-on-failure -j "${JOBS:-$(nproc)}" --timeout 600)
if [ -x scripts/fuzz.sh ]; then
  bash scripts/fuzz.sh
fi
