#!/usr/bin/env bash
# Runs the tests under sanitizers (issue 25; tests/fuzz/README.md has the fuzzing):
#   scripts/test-sanitizers.sh [asan|tsan|tsan-core|all]   (default: all)
# asan:      every test but the GUI's under AddressSanitizer and UndefinedBehaviorSanitizer, in
#            build-fuzz: the clang build scripts/fuzz.sh makes its harnesses in (its libFuzzer
#            coverage instrumentation changes nothing else), so one sanitizer build serves both.
#            The first report fails the test.
# tsan:      the tests of the parts that run threads (the hand-over slot and helper thread,
#            paced playback, the recorder, live cameras and pairing, the RTSP server, the
#            navigation inputs and NMEA output, the analysis loop) under ThreadSanitizer, in
#            build-tsan.
# tsan-core: the same for the layers below the pipeline only (util, io, live, bridge; no RTSP
#            server, no CLI), in build-tsan-core: what CI runs (scripts/test.sh).
# Suppressions, each with its reason, are in scripts/sanitizers/.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
which="${1:-all}"
jobs="${LOOKOUT_JOBS:-2}"
export CCACHE_NOHASHDIR=1 CCACHE_BASEDIR="$root"
supp="$root/scripts/sanitizers"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=$supp/tsan.supp"

configure() {  # build dir, cmake options...
  local dir="$1"
  shift
  [ -f "$dir/CMakeCache.txt" ] ||
    cmake -S "$root" -B "$dir" -G Ninja -DLOOKOUT_BUILD_GUI=OFF -DLOOKOUT_BUILD_BENCH=OFF "$@" \
      > /dev/null
}

# The tests that start threads: those of the thread hand-over, playback, the recorder, live
# cameras, the navigation inputs and output, and (tsan) the RTSP server and the analysis loop.
threaded_core='LatestSlot|PacedPlayback|Recording|LiveRecorder|CameraStream|LiveStereoSource|FrameGrabber|StereoPairer|NavInput|NmeaOutput'

if [ "$which" = asan ] || [ "$which" = all ]; then
  command -v clang++ > /dev/null || { echo "asan: clang++ not found (scripts/install-deps.sh)" >&2; exit 1; }
  CC=clang CXX=clang++ configure "$root/build-fuzz" -DLOOKOUT_FUZZ=ON
  cmake --build "$root/build-fuzz" -j"$jobs"
  ctest --test-dir "$root/build-fuzz" --output-on-failure -j"$jobs" --timeout 1800
fi

# TSan in build DIR: builds TARGETS, runs the tests matching REGEX with JOBS at a time.
run_tsan() {  # DIR JOBS REGEX TARGETS...
  local dir="$1" tests_jobs="$2" regex="$3"
  shift 3
  configure "$dir" -DLOOKOUT_TSAN=ON
  cmake --build "$dir" -j"$jobs" --target "$@"
  ctest --test-dir "$dir" --output-on-failure -j"$tests_jobs" --timeout 1800 -R "$regex"
}

if [ "$which" = tsan ] || [ "$which" = all ]; then
  run_tsan "$root/build-tsan" 1 "$threaded_core|AnalysisLoop|RtspTestServer|Record|Live" \
    core_util_test core_io_test core_live_test core_bridge_test core_pipeline_test \
    live_cameras_test live_rtsp_server_test lookout
fi

# Its own build tree, which holds only these four binaries (ccache shares build-tsan's objects).
if [ "$which" = tsan-core ]; then
  run_tsan "$root/build-tsan-core" "$jobs" "$threaded_core" \
    core_util_test core_io_test core_live_test core_bridge_test
fi
