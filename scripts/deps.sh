#!/usr/bin/env bash
# Installs the Debian 12 packages garcia-arena needs, only those missing (apt-get as root).
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config git
  libmujoco-dev libosmesa6-dev libeigen3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libtinyxml2-dev libpng-dev
  clang-14 libclang-rt-14-dev
  iproute2 python3 python3-scipy
  # tests validate result.json and the scenarios against schemas/ with it
  python3-jsonschema
  # arena render --frames encodes the MP4 with it; the tests check the MP4 with its ffprobe
  ffmpeg
  # arena report draws its plots with it (called as a child process)
  python3-matplotlib python3-numpy
  # the garcia_arena Python package: bindings, headers, NumPy arrays, its tests (ctest runs pytest)
  pybind11-dev python3-dev python3-pytest
  # the Slurm sweep tests start a single-node cluster (slurmctld, slurmd, munged) of their own
  slurm-wlm munge
  # arena export / run --mcap compress the MCAP file's chunks with it (src/mcap)
  libzstd-dev
  # the view tests open replay.html in it, headless, and the README's report screenshots come from it
  chromium
  # the view tests run the reference readers under node: puppeteer-core (driving chromium) and
  # @mcap/core, installed by npm ci from tests/view/package-lock.json into the build directory
  nodejs npm
  # control auth (docs/security.md): HKDF-SHA256 and HMAC-SHA256 from OpenSSL's libcrypto
  libssl-dev
  # libmujoco-dev's CMake target lists /usr/include/libqhull_r, which only this package makes.
  libqhull-dev
  # cpack's Debian package: dpkg-shlibdeps (dpkg-dev) computes Depends, `file` finds the ELF
  # files for it; the install tests hide the trees with unshare and mount (util-linux, mount)
  dpkg-dev file util-linux mount
)
missing=()
for p in "${PKGS[@]}"; do
  # A node.js from another archive bundles its npm (and conflicts with Debian's): take it.
  if [ "$p" = npm ] && command -v npm >/dev/null; then continue; fi
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "deps: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
