format_version: 1
source: fuzz (tests/fuzz/matroska_recording, 3 frames of a 32x24 scene)
created_utc: 2026-12-25T11:48:30Z
fps: 10
width_px: 32
height_px: 24
video_codec: ffv1
