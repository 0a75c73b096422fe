#!/usr/bin/env bash
# Builds Lookout and starts the GUI on the bundled demo (generated on first start).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S . -B build "${generator[@]}" -DLOOKOUT_BUILD_GUI=ON
cmake --build build -j"${LOOKOUT_JOBS:-2}" --target lookout lookout-gui
exec build/src/app/lookout-gui "$@"
