#!/usr/bin/env bash
# The main job: installs packages, builds, runs the default headless episode (the thesis's
# Figure 24 setup) into out/: result.json, trajectories.csv, messages.jsonl, paths.png.
# Arguments go to `arena run` (e.g. a scenario file, --allocator hungarian, --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_TARGETS=arena bash scripts/build.sh
exec "${BUILD_DIR:-build}/arena" run "$@"
