#!/usr/bin/env bash
# Renders (once), processes and scores the evaluation suite (resources/scenarios/suite, or
# another folder of scenarios such as resources/scenarios/motion):
#   scripts/evaluate-suite.sh [WORK_DIR] [LOOKOUT_BINARY] [SCENARIO_DIR]
# Recordings are kept in WORK_DIR (default build/suite) and reused; tracks and scores are
# rewritten on every run. Prints each scenario's evaluate table, then a summary line each.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
work="${1:-$root/build/suite}"
lookout="${2:-$root/build/src/cli/lookout}"
scenarios="${3:-$root/resources/scenarios/suite}"
mkdir -p "$work"
for scenario in "$scenarios"/*.yaml; do
  name="$(basename "$scenario" .yaml)"
  recording="$work/$name"
  if [[ ! -f "$recording/truth.jsonl" ]]; then
    echo "== rendering $name" >&2
    "$lookout" sim "$scenario" -o "$recording" >&2
  fi
  "$lookout" --json process "$recording" -o "$work/$name.tracks.csv" > "$work/$name.process.json"
  "$lookout" --json evaluate "$recording" "$work/$name.tracks.csv" > "$work/$name.eval.json"
  echo "== $name"
  "$lookout" evaluate "$recording" "$work/$name.tracks.csv"
done
