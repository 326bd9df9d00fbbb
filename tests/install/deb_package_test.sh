#!/usr/bin/env bash
# cpack's Debian package from this build: its control fields and file list (dpkg-deb --info,
# --field, --contents), then a real dpkg install into a scratch root (dpkg --root, its database
# a copy of this machine's, so Depends are checked against the packages really installed) and
# arena run and import garcia_arena from there, then removal.
# Ports (loopback): 31100-31109.
# Usage: deb_package_test.sh BUILD_DIR PYTHON_INSTALL_DIR VERSION
set -euo pipefail
build=$(cd "$1" && pwd)
pydir=$2
version=$3
fail() { echo "FAIL: $*" >&2; exit 1; }

work=$(mktemp -d "${TMPDIR:-/tmp}/garcia-deb.XXXXXX")
trap 'rm -rf "$work"' EXIT
(cd "$build" && cpack -G DEB -B "$work/pkg") >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack"; }
arch=$(dpkg --print-architecture)
deb=$work/pkg/garcia-arena_${version}_${arch}.deb
[ -f "$deb" ] || fail "no $deb: $(ls "$work/pkg")"

# Control fields.
dpkg-deb --info "$deb"
field() { dpkg-deb --field "$deb" "$1"; }
[ "$(field Package)" = garcia-arena ] || fail "Package: $(field Package)"
[ "$(field Version)" = "$version" ] || fail "Version: $(field Version)"
[ "$(field Architecture)" = "$arch" ] || fail "Architecture: $(field Architecture)"
[[ "$(field Maintainer)" =~ ^.+\ \<.+@.+\>$ ]] || fail "Maintainer: $(field Maintainer)"
depends=$(field Depends)
for d in libmujoco2.2.2 libosmesa6 libpng16-16 libtinyxml2-9 libstdc++6 libc6 'python3 (>= 3.' \
         python3-numpy; do
  grep -qF "$d" <<<"$depends" || fail "Depends lacks $d: $depends"
done

# The file list: everything under /usr, the programs, data, headers, packages, module, man page.
dpkg-deb --contents "$deb" | awk '{print $6}' >"$work/files"
grep -v '^\./usr/' "$work/files" | grep -vx '\./' && fail "files outside /usr"
for f in usr/bin/arena usr/bin/garcia-plugin-worker usr/share/garcia-arena/models/garcia.xml \
         usr/share/garcia-arena/models/arenas/thesis-10x8.xml \
         usr/share/garcia-arena/scenarios/thesis-figure-24.json \
         usr/share/garcia-arena/schemas/result.schema.json \
         usr/share/garcia-arena/scripts/arena_report.py \
         usr/share/garcia-arena/examples/CMakeLists.txt \
         usr/share/garcia-arena/examples/nearest_bid_plugin.c \
         usr/include/garcia_arena/alloc/plugin_api.h usr/include/garcia_arena/alloc/round_plugin_api.h \
         usr/share/cmake/garcia_arena/garcia_arenaConfig.cmake \
         usr/share/cmake/garcia_arena/garcia_arenaTargets.cmake \
         usr/share/pkgconfig/garcia_arena.pc usr/share/man/man1/arena.1.gz \
         "usr/$pydir/garcia_arena/__init__.py" "usr/$pydir/garcia_arena/garcia-plugin-worker"; do
  grep -qx "\./$f" "$work/files" || fail "missing /$f"
done
grep -q "^\./usr/$pydir/garcia_arena/_core\..*\.so$" "$work/files" || fail "no Python module"

# Install into a scratch root with dpkg itself (no triggers: the root has no man-db to run).
root=$work/root
mkdir -p "$root/var/lib"
cp -a /var/lib/dpkg "$root/var/lib/dpkg"
dpkg --root="$root" --no-triggers --install "$deb" || fail "dpkg --install"
dpkg --root="$root" --status garcia-arena | grep -qx 'Status: install ok installed' ||
  fail "not installed"
cd "$work"
v=$("$root/usr/bin/arena" --version)
grep -qx "data: $root/usr/share/garcia-arena (installed)" <<<"$v" || fail "--version: $v"
"$root/usr/bin/arena" run --out ep --udp-port 31100 --tcp-port 31101 --quiet || fail "arena run: $?"
grep -q '"outcome": "completed"' ep/result.json || fail "episode outcome"
PYTHONPATH="$root/usr/$pydir" /usr/bin/python3 -c "
import garcia_arena as ga, sys
assert ga.models_dir() == '$root/usr/share/garcia-arena/models', ga.models_dir()
import numpy as np
print('python:', ga.__version__, ga.allocate('hungarian', np.array([[1.0, 9.0], [9.0, 1.0]]))['assignment'])
" || fail "import garcia_arena"
dpkg --root="$root" --no-triggers --remove garcia-arena || fail "dpkg --remove"
[ ! -e "$root/usr/bin/arena" ] && [ ! -e "$root/usr/share/garcia-arena" ] || fail "files left"
echo "deb package: ok"
