#!/usr/bin/env bash
# The whole test suite: installs packages, builds, runs every ctest test, then the fuzzers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
BUILD_DIR=${BUILD_DIR:-build}
# A failed test is run once more (--repeat until-pass:2) and ctest prints every failure, so a
# flaky test shows in the log without failing the run; a test that fails twice fails the suite.
# Known flaky: RealEndpointsTest.StrayHostOutsideAllowHostsCannotStopTheTeam (about 1 run in 6
# under ctest -j2; cause not found yet).
(cd "$BUILD_DIR" && ctest --output-on-failure -j "${JOBS:-$(nproc)}" --timeout 600 \
  --repeat until-pass:2)
if [ -x scripts/fuzz.sh ]; then
  bash scripts/fuzz.sh
fi
