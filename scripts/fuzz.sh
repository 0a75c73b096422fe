#!/usr/bin/env bash
# Fuzzes the parsers of outside input with libFuzzer (tests/fuzz/README.md):
#   scripts/fuzz.sh [SECONDS_EACH] [BUILD_DIR] [HARNESS...]
# Builds the harnesses with clang, ASan and UBSan in BUILD_DIR (default build-fuzz), runs each
# for SECONDS_EACH (default 30; LOOKOUT_JOBS harnesses at a time, default 2) from its seeds and
# the corpus kept in BUILD_DIR/corpus, and prints a line per harness: executions, coverage
# (edges), corpus size, findings. Every finding is copied to tests/fuzz/findings/HARNESS/ as a
# regression input, and the script fails.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-30}"
build="${2:-$root/build-fuzz}"
shift $(($# > 2 ? 2 : $#))
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] ||
  harnesses=(nmea rig_yaml options_yaml scenario_yaml recording_files surveyed_csv source_spec
             matroska)

command -v clang++ > /dev/null || { echo "fuzz: clang++ not found (scripts/install-deps.sh)" >&2; exit 1; }
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DLOOKOUT_FUZZ=ON \
    -DLOOKOUT_BUILD_GUI=OFF -DLOOKOUT_BUILD_BENCH=OFF > /dev/null
fi
targets=()
for h in "${harnesses[@]}"; do targets+=("${h}_fuzz"); done
ninja -C "$build" -j"${LOOKOUT_JOBS:-2}" "${targets[@]}" > "$build/fuzz-build.log" ||
  { tail -30 "$build/fuzz-build.log" >&2; exit 1; }

fuzz_one() {  # HARNESS: fuzzes it for $seconds; leaves its log and findings in artifacts/
  local h="$1" corpus="$build/corpus/$1" artifacts="$build/artifacts/$1" seeds
  rm -rf "$artifacts"
  mkdir -p "$corpus" "$artifacts"
  # Its seeds and kept findings, as tests/fuzz/CMakeLists.txt gives them to its replay test.
  mapfile -t seeds < "$build/tests/fuzz/${h}_fuzz.inputs"
  # Findings stop a run early; -max_len leaves room for whole configuration files.
  "$build/tests/fuzz/${h}_fuzz" -max_total_time="$seconds" -max_len=16384 -timeout=10 \
    -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$artifacts/" \
    "$corpus" "${seeds[@]}" > "$build/artifacts/$h.log" 2>&1 || true
}

# One harness per core at a time: each is a single process.
running=0
for h in "${harnesses[@]}"; do
  fuzz_one "$h" &
  running=$((running + 1))
  if [ "$running" -ge "${LOOKOUT_JOBS:-2}" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait

found=0
printf '%-16s %12s %10s %8s %9s\n' harness executions "cov edges" corpus findings
for h in "${harnesses[@]}"; do
  corpus="$build/corpus/$h" artifacts="$build/artifacts/$h" log="$build/artifacts/$h.log"
  # A run that fails on its first input prints no coverage.
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  coverage=$({ grep -o 'cov: [0-9]*' "$log" || true; } | tail -1 | cut -d' ' -f2)
  crashes=$(find "$artifacts" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
    -o -name 'oom-*' \) | wc -l)
  printf '%-16s %12s %10s %8s %9s\n' "$h" "${executions:-?}" "${coverage:-?}" \
    "$(find "$corpus" -type f | wc -l)" "$crashes"
  if [ "$crashes" -gt 0 ]; then
    found=1
    mkdir -p "$root/tests/fuzz/findings/$h"
    find "$artifacts" -type f -name '*-*' -exec cp {} "$root/tests/fuzz/findings/$h/" \;
    grep -m3 -E 'ERROR|invariant|terminate|SUMMARY' "$log" >&2 || true
  fi
done
exit $found
