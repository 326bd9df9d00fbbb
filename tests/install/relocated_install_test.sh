#!/usr/bin/env bash
# cmake --install, then the installed tree moved elsewhere and run with the source and build
# trees hidden: a private mount namespace (unshare -m) binds an empty directory over both, so
# any read of them finds nothing. From the moved prefix only: the default episode, arena render,
# the Python package (one episode), and an example plugin built out of tree against the
# installed CMake package (and one against its pkg-config file), run with --allocator-plugin.
# Ports (loopback): 31000-31009 (arena run), 31010-31019 (Python), 31020-31029 (plugin run).
# Usage: relocated_install_test.sh BUILD_DIR SOURCE_DIR PYTHON_INSTALL_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
pydir=$3

work=$(mktemp -d "${TMPDIR:-/tmp}/garcia-relocated.XXXXXX")
trap 'rm -rf "$work"' EXIT
case "$work/" in "$source/"* | "$build/"*) echo "FAIL: $work is inside a tree it hides"; exit 1 ;; esac

# Install into a staging prefix, then move it: the binaries must not know where they were put.
cmake --install "$build" --prefix "$work/staged" >"$work/install.log"
mv "$work/staged" "$work/moved"
mkdir "$work/empty" "$work/run"

# A copy of a build tree's binary with its marker is not in its own build tree: no data.
mkdir "$work/copied-build"
cp "$build/arena" "$build/garcia-arena-build-tree.txt" "$work/copied-build/"
v=$("$work/copied-build/arena" --version)
grep -q "^data: none found" <<<"$v" && grep -qF "(of another build tree: $build)" <<<"$v" ||
  { echo "FAIL: a copied build tree: $v"; exit 1; }
export PATH=/usr/bin:/bin  # the system's tools only (python3 is Debian's: the module's ABI)
unset GARCIA_MODELS_DIR GARCIA_REPORT_SCRIPT PYTHONPATH

# The rest runs in its own mount namespace, from a file (not stdin, which commands may read).
cat >"$work/hidden.sh" <<'EOF'
set -euo pipefail
work=$1 source=$2 build=$3 pydir=$4
fail() { echo "FAIL: $*" >&2; exit 1; }
mount --bind "$work/empty" "$build"
mount --bind "$work/empty" "$source"
[ -z "$(ls -A "$source")" ] && [ ! -e "$build/arena" ] || fail "the trees are not hidden"
P=$work/moved
cd "$work/run"

# --version names the moved prefix's data.
v=$("$P/bin/arena" --version)
echo "$v"
grep -qx "data: $P/share/garcia-arena (installed)" <<<"$v" || fail "--version: $v"

# The default episode, its picture redrawn by arena render.
"$P/bin/arena" run --out ep --udp-port 31000 --tcp-port 31001 --quiet || fail "arena run: $?"
grep -q '"outcome": "completed"' ep/result.json || fail "episode outcome: $(head -c 400 ep/result.json)"
rm ep/paths.png
"$P/bin/arena" render ep --out redrawn.png || fail "arena render: $?"
[ "$(head -c 8 redrawn.png | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] || fail "render: no PNG"
"$P/bin/arena" run "$P/share/garcia-arena/scenarios/thesis-figure-24.json" --out shipped \
  --udp-port 31002 --tcp-port 31003 --quiet --no-image || fail "shipped scenario: $?"

# The Python package: where Debian's python3 finds it under this prefix; one episode.
PYTHONPATH="$P/$pydir" python3 - "$P" <<'PY' || fail "python package"
import sys
import garcia_arena as ga
prefix = sys.argv[1]
assert ga.__file__.startswith(prefix + "/"), ga.__file__
assert ga.models_dir() == prefix + "/share/garcia-arena/models", ga.models_dir()
s = ga.default_scenario()
s["network"]["udp_port"], s["network"]["tcp_port"] = 31010, 31011
r = ga.run(s)
assert r.result["outcome"] == "completed", r.result["outcome"]
print("python:", ga.__version__, r.result["outcome"], r.trajectories.shape)
PY

# The example plugins, out of tree against the installed CMake package only.
cp -r "$P/share/garcia-arena/examples" src
cmake -S src -B plugins -DCMAKE_PREFIX_PATH="$P" -DCMAKE_BUILD_TYPE=Release >plugins.log ||
  { cat plugins.log; fail "configure the examples"; }
cmake --build plugins >>plugins.log || { cat plugins.log; fail "build the examples"; }
! grep -rq -- "$source" plugins/CMakeCache.txt || fail "the plugin build names the source tree"
"$P/bin/arena" run --allocator-plugin plugins/nearest_bid_allocator.so --out plug \
  --udp-port 31020 --tcp-port 31021 --quiet --no-image || fail "arena run with the plugin: $?"
grep -q '"outcome": "completed"' plug/result.json || fail "plugin episode outcome"
grep -q 'nearest_bid_allocator.so' plug/result.json || fail "the episode did not name the plugin"
printf '1, 9\n9, 1\n' >c.csv
out=$("$P/bin/arena" allocate --allocator-plugin plugins/nearest_first_allocator.so \
  --allocator nearest-first --costs c.csv --no-tiebreak) || fail "allocate with the plugin"
grep -q '"assignment":\[0,1\]\|"assignment": \[0, 1\]' <<<"$out" || fail "plugin allocate: $out"

# pkg-config: the same headers for a build without CMake.
cflags=$(PKG_CONFIG_PATH="$P/share/pkgconfig" pkg-config --cflags garcia_arena)
# The .pc file is relocatable (paths relative to itself): the one -I must resolve to the headers.
read -r -a words <<<"$cflags"
[ "${#words[@]}" -eq 1 ] && [ "${words[0]:0:2}" = "-I" ] &&
  [ "$(realpath "${words[0]:2}")" = "$(realpath "$P/include/garcia_arena")" ] ||
  fail "pkg-config --cflags: $cflags"
cc -shared -fPIC -std=c11 $cflags "$P/share/garcia-arena/examples/nearest_bid_plugin.c" -o pc.so
"$P/bin/arena" allocate --allocator-plugin ./pc.so --allocator nearest-bid --costs c.csv \
  --no-tiebreak >/dev/null || fail "allocate with the pkg-config plugin"

# The manual page lists the commands.
zcat "$P/share/man/man1/arena.1.gz" | grep -q '^\.SS arena run$' || fail "man page"

# A binary with no data beside it says so, and what to do.
mkdir lonely && cp "$P/bin/arena" lonely/
if lonely/arena run --out x --quiet 2>err.txt; then fail "a lonely arena ran"; fi
grep -q "garcia-arena's data (the robot model garcia.xml and the arenas) was not found" err.txt ||
  fail "lonely arena: $(cat err.txt)"
grep -q "set GARCIA_MODELS_DIR" err.txt || fail "lonely arena: $(cat err.txt)"
GARCIA_MODELS_DIR="$P/share/garcia-arena/models" lonely/arena --version | grep -q "(GARCIA_MODELS_DIR)" ||
  fail "GARCIA_MODELS_DIR is not read"
echo "relocated install: ok"
EOF
unshare -m --propagation private bash "$work/hidden.sh" "$work" "$source" "$build" "$pydir"
