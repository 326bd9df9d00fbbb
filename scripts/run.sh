#!/usr/bin/env bash
# The main job: installs packages, builds, runs the default headless arena run into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_TARGETS=arena bash scripts/build.sh
exec "${BUILD_DIR:-build}/arena" demo "$@"
