format_version: 1
source: sim:resources/scenarios/demo.yaml
created_utc: 2026-12-25T05:42:50Z
fps: 10
width_px: 720
height_px: 480
video_codec: ffv1
