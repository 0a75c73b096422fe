#!/usr/bin/env bash
# The test suite on a busy machine, again and again (issue 25: tests that cannot flake):
#   scripts/test-busy.sh [RUNS] [BUILD_DIR] [CTEST_ARGS...]
# Runs `ctest` in BUILD_DIR (default build, already built) RUNS times (default 10) while a
# second build of the core, with ccache off, keeps both cores busy (build-busy-load, rebuilt
# from clean whenever it finishes; LOOKOUT_BUSY_LOAD=0 leaves it out, for a machine kept busy
# otherwise). Stops at the first failing run. The GUI tests run under Xvfb when there is no
# display. A line per run: passed or failed, tests, seconds, the load average at its end.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
runs="${1:-10}"
build="${2:-$root/build}"
shift $(($# > 2 ? 2 : $#))
load="$root/build-busy-load"
[ "${LOOKOUT_BUSY_LOAD:-1}" = 0 ] || [ -f "$load/CMakeCache.txt" ] ||
  cmake -S "$root" -B "$load" -G Ninja -DLOOKOUT_BUILD_GUI=OFF -DLOOKOUT_BUILD_BENCH=OFF > /dev/null
load_pid=
if [ "${LOOKOUT_BUSY_LOAD:-1}" != 0 ]; then
  (
    export CCACHE_DISABLE=1
    while true; do
      ninja -C "$load" -t clean > /dev/null
      ninja -C "$load" -j"${LOOKOUT_JOBS:-2}" > /dev/null 2>&1 || true
    done
  ) &
  load_pid=$!
fi
stop_load() {
  [ -n "$load_pid" ] || return 0
  kill "$load_pid" 2> /dev/null || true
  pkill -f -- "ninja -C $load" 2> /dev/null || true
}
trap stop_load EXIT
x=()
[ -z "${DISPLAY:-}" ] && command -v xvfb-run > /dev/null && x=(xvfb-run -a -s "-screen 0 1920x1080x24")
for run in $(seq "$runs"); do
  start=$SECONDS
  log="$build/busy-run-$run.log"
  if "${x[@]}" ctest --test-dir "$build" -j"${LOOKOUT_JOBS:-2}" --output-on-failure "$@" > "$log" 2>&1; then
    echo "run $run: $(grep 'tests passed' "$log" | tail -1), $((SECONDS - start)) s," \
      "load $(cut -d' ' -f1-3 /proc/loadavg)"
  else
    echo "run $run: FAILED after $((SECONDS - start)) s ($log):"
    grep -E '^\s+[0-9]+ - ' "$log" || true
    exit 1
  fi
done
