#!/usr/bin/env bash
# The suite under the sanitizers, in two extra build trees (clang-14, RelWithDebInfo):
#   build-tsan   ThreadSanitizer over the threaded layers' tests (labels layer.core, layer.net,
#                layer.agents, layer.episode);
#   build-asan   AddressSanitizer + UndefinedBehaviorSanitizer (and LeakSanitizer) over every
#                test, the Python package's included, but the two install tests (see asan()).
# Any sanitizer report fails the test it came from (halt_on_error / exitcode), so the script
# fails. Prints the build and test wall time of each tree.
#
#   bash scripts/sanitizers.sh            both trees
#   bash scripts/sanitizers.sh tsan|asan  one of them
#
# Environment: JOBS (default nproc), TSAN_DIR / ASAN_DIR (default build-tsan / build-asan).
# ccache is used when it is installed, never required.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
JOBS=${JOBS:-$(nproc)}
WHICH=${1:-both}
SRC=$(pwd)
LAUNCHER=()
if command -v ccache > /dev/null; then
  LAUNCHER=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

# configure <dir> <flags> <link flags> <extra cmake args...>: a clang-14 tree compiled and linked
# with `flags`, linked with `link flags` besides.
configure() {
  local dir=$1 flags=$2 link="$2 $3"
  shift 3
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    # -O1 with line tables only: a sanitizer's stack traces keep file and line, and the trees
    # build in about half the time of -O2 -g (the CI budget holds three trees).
    cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
      -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 "${LAUNCHER[@]}" \
      -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="$link" -DCMAKE_SHARED_LINKER_FLAGS="$link" \
      -DCMAKE_MODULE_LINKER_FLAGS="$link" -DGARCIA_BUILD_BENCH=OFF "$@" > "$dir/configure.log"
  fi
}

# timed <label> <command...>: runs it, prints "<label>: N s wall".
timed() {
  local label=$1 start status=0
  shift
  start=$(date +%s)
  "$@" || status=$?
  echo "sanitizers: $label: $(($(date +%s) - start)) s wall (exit $status)"
  return $status
}

tsan() {
  local dir=${TSAN_DIR:-build-tsan}
  mkdir -p "$dir"
  configure "$dir" "-fsanitize=thread -fno-omit-frame-pointer" "" -DGARCIA_BUILD_PYTHON=OFF
  # Only the threaded layers' test programs (and what they run: the arena binary, plugins),
  # every one garcia_add_test declares in tests/{core,net,agents,episode}: a test program added
  # there is built here without editing this list.
  local targets
  targets=$(sed -n 's/^garcia_add_test(\([A-Za-z0-9_]*\).*/\1/p' \
    tests/core/CMakeLists.txt tests/net/CMakeLists.txt tests/agents/CMakeLists.txt \
    tests/episode/CMakeLists.txt)
  # shellcheck disable=SC2086  # one word per target
  timed "tsan build" cmake --build "$dir" -j "$JOBS" --target $targets
  # tsan.supp: OSMesa's llvmpipe threads (uninstrumented Mesa). handle_segv=0 and friends:
  # the crashing-plugin tests expect the plugin worker to die of its SIGSEGV / SIGFPE / SIGBUS
  # (the parent reports the signal); TSan's handler would turn each into a TSan report and
  # exit 66. A real crash of a test still fails it (the signal then kills the test).
  # second_deadlock_stack: both stacks of a lock-order report.
  (cd "$dir" && export TSAN_OPTIONS="suppressions=$SRC/scripts/tsan.supp halt_on_error=1 \
second_deadlock_stack=1 handle_segv=0 handle_sigbus=0 handle_sigfpe=0 handle_abort=0" &&
    timed "tsan tests" ctest --output-on-failure -j "$JOBS" --timeout 900 \
    -L 'layer\.(core|net|agents|episode)$')
}

asan() {
  local dir=${ASAN_DIR:-build-asan}
  local runtime
  mkdir -p "$dir"
  runtime=$(clang-14 -print-file-name=libclang_rt.asan-x86_64.so)
  # One ASan runtime for every process: the shared one (-shared-libasan, found through an rpath),
  # which the Python tests also preload into their uninstrumented interpreter. With the static
  # runtime in each executable, a binary the Python tests start (arena, the plugin worker)
  # inherited the preload and refused to run ("incompatible ASan runtimes").
  configure "$dir" "-fsanitize=address,undefined -fno-sanitize-recover=all \
-fno-omit-frame-pointer" "-shared-libasan -Wl,-rpath,$(dirname "$runtime")" \
    -DGARCIA_PYTHON_TEST_PRELOAD="$runtime"
  timed "asan build" cmake --build "$dir" -j "$JOBS"
  # handle_segv=0 etc.: as under TSan, the crashing-plugin tests expect the worker's own signal.
  # detect_leaks stays on for the C++ tests (the Python tests turn it off, see
  # tests/python/CMakeLists.txt); lsan.supp: what Mesa keeps allocated per process.
  # Every test but the two install tests (label install): they hide the source and build trees
  # and install the package system-wide, where an ASan binary finds neither its suppressions
  # nor, for the Python module, a preloaded runtime; what they install is the normal tree's.
  (cd "$dir" && export ASAN_OPTIONS="halt_on_error=1 handle_segv=0 handle_sigbus=0 \
handle_sigfpe=0 handle_abort=0" UBSAN_OPTIONS="halt_on_error=1 print_stacktrace=1" \
    LSAN_OPTIONS="suppressions=$SRC/scripts/lsan.supp print_suppressions=0" &&
    timed "asan tests" ctest --output-on-failure -j "$JOBS" --timeout 900 -LE '^install$')
}

case "$WHICH" in
  tsan) tsan ;;
  asan) asan ;;
  both)
    tsan
    asan
    ;;
  *)
    echo "usage: scripts/sanitizers.sh [tsan|asan|both]" >&2
    exit 2
    ;;
esac
