#!/usr/bin/env bash
# A long watch on two live cameras with recording on (issue 25, soak):
#   scripts/soak.sh [--rtsp] [SECONDS] [WORK_DIR] [LOOKOUT]
# Renders the demo once into WORK_DIR/demo (default build/soak, with --rtsp build/soak-rtsp),
# then runs `lookout watch` with recording on for SECONDS (default 3600) and a health row every
# 10 s (`watch --health`), on the demo's two videos as live file: cameras (read at their frame
# rate, looping) or, with --rtsp, on two H.264 network cameras of the loopback RTSP server
# playing its first 30 s (lookout_rtsp_camera_pair, built with the tests). Prints memory,
# descriptors and threads after a minute's warm-up and at the end, with their slopes, the
# latency percentiles and the drops, each against its goal; fails when a goal is missed.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rtsp=0
[ "${1:-}" = --rtsp ] && { rtsp=1; shift; }
seconds="${1:-3600}"
work="${2:-$root/build/soak$([ "$rtsp" = 1 ] && echo -rtsp)}"
lookout="${3:-$root/build/src/cli/lookout}"
mkdir -p "$work"
[ -f "$work/demo/truth.jsonl" ] || "$lookout" sim "$root/resources/scenarios/demo.yaml" -o "$work/demo" >&2
rm -rf "$work/recording"
cameras=("file:$work/demo/left.mkv" "file:$work/demo/right.mkv")
if [ "$rtsp" = 1 ]; then
  server="$(dirname "$lookout")/../../tests/live/lookout_rtsp_camera_pair"
  "$server" "$work/demo" 300 $((seconds + 60)) > "$work/urls.txt" &
  server_pid=$!
  trap 'kill $server_pid 2> /dev/null || true' EXIT
  for _ in $(seq 300); do [ "$(wc -l < "$work/urls.txt")" -ge 2 ] && break; sleep 0.1; done
  mapfile -t cameras < "$work/urls.txt"
  [ ${#cameras[@]} -eq 2 ] || { echo "soak: $server did not start" >&2; exit 1; }
fi
"$lookout" --json watch "${cameras[@]}" \
  --rig "$work/demo/calibration.yaml" --record "$work/recording" --health "$work/health.csv" \
  --duration-s "$seconds" > "$work/watch.json"
"$lookout" --json info "$work/recording" > "$work/recording.json"
python3 - "$work" <<'PY'
import csv, json, sys
work = sys.argv[1]
rows = list(csv.DictReader(open(f"{work}/health.csv")))
watch = json.load(open(f"{work}/watch.json"))
info = json.load(open(f"{work}/recording.json"))
warm = min(60.0, float(rows[-1]["time_s"]) / 4)
rows = [r for r in rows if float(r["time_s"]) >= warm]
t = [float(r["time_s"]) for r in rows]
def slope(key):  # least squares, per hour
    y = [float(r[key]) for r in rows]
    mt, my = sum(t) / len(t), sum(y) / len(y)
    d = sum((a - mt) ** 2 for a in t)
    return 3600 * sum((a - mt) * (b - my) for a, b in zip(t, y)) / d if d else 0.0
ok = True
def report(what, value, goal, met):
    global ok
    ok &= met
    print(f"{what:44s} {value:>28s}   goal {goal:24s} {'met' if met else 'MISSED'}")
first, last = rows[0], rows[-1]
for key, unit in (("rss_mib", "MiB"), ("open_fds", ""), ("threads", "")):
    a, b = float(first[key]), float(last[key])
    peak = max(float(r[key]) for r in rows)
    value = f"{a:g} -> {b:g} {unit} (peak {peak:g}, {slope(key):+.1f}/h)"
    if key == "rss_mib":
        report(f"resident memory from {warm:.0f} s", value, "within 5 %", b <= 1.05 * a)
    else:
        report(f"{key.replace('_', ' ')} from {warm:.0f} s", value, "no growth", peak <= a)
lat = watch["latency_ms"]
period_ms = 100.0
report("latency capture to processed (p50/p99/p99.9)",
       f"{lat['p50']:.0f}/{lat['p99']:.0f}/{lat['p999']:.0f} ms", "p99.9 < 2 frame periods",
       lat["p999"] < 2 * period_ms)
report("frames processed / dropped while processing", f"{watch['frames']} / {watch['dropped']}",
       "", True)
report("pairs recorded, recording readable", f"{info['frames']}", "all pairs kept",
       int(last["record_dropped"]) == 0)
sys.exit(0 if ok else 1)
PY
