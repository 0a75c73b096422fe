#!/usr/bin/env bash
# Builds Lookout and runs every test. Used by README's test command and by .ci/run.
#   0. every C++ file clang-formatted (scripts/check-format.sh);
#   1. lookout_core and its tests alone, with the GUI off so Qt is never even searched for:
#      the proof that the core layer is Qt-free (GUIDE §1);
#   2. the whole tree (CLI, GUI, benchmarks) and the GUI tests, in a real X window (the others
#      are the same code and ran in step 1);
#   3. the Debian package of that tree, checked with lintian and run (scripts/check-package.sh);
#      as root (as .ci/run runs, on a throwaway machine) also installed and run from /usr;
#   4. every parser fuzzed for a short while (scripts/fuzz.sh, LOOKOUT_FUZZ_SECONDS each, 30 by
#      default; 0 skips it): clang, libFuzzer, ASan and UBSan;
#   5. the tests of the threaded parts below the pipeline (thread hand-over, playback, recorder,
#      live cameras and pairing, navigation input, NMEA output) under ThreadSanitizer
#      (scripts/test-sanitizers.sh tsan-core; LOOKOUT_TSAN_TESTS=0 skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/check-format.sh
jobs="${LOOKOUT_JOBS:-2}"
# Share compiled objects between the two build trees (ccache, when installed).
export CCACHE_NOHASHDIR=1 CCACHE_BASEDIR="$PWD"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)

cmake -S . -B build-core "${generator[@]}" -DLOOKOUT_BUILD_GUI=OFF -DLOOKOUT_BUILD_BENCH=OFF
cmake --build build-core -j"$jobs"
ctest --test-dir build-core --output-on-failure -j"$jobs"

# Prefix /usr: the tree is also the one packaged (step 3), and the programs look for their
# scenarios under it once installed.
cmake -S . -B build "${generator[@]}" -DLOOKOUT_BUILD_GUI=ON -DLOOKOUT_BUILD_BENCH=ON \
  -DCMAKE_INSTALL_PREFIX=/usr
cmake --build build -j"$jobs"
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 1920x1080x24" ctest --test-dir build -L gui --output-on-failure -j"$jobs"
else
  ctest --test-dir build -L gui --output-on-failure -j"$jobs"
fi

install_check=()
[ "$(id -u)" -eq 0 ] && install_check=(--install)
bash scripts/check-package.sh build "${install_check[@]}"

fuzz_seconds="${LOOKOUT_FUZZ_SECONDS:-30}"
if [ "$fuzz_seconds" -gt 0 ]; then
  bash scripts/fuzz.sh "$fuzz_seconds" build-fuzz
fi

[ "${LOOKOUT_TSAN_TESTS:-1}" = 0 ] || bash scripts/test-sanitizers.sh tsan-core
