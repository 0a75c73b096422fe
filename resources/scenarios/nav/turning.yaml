# Own ship zig-zags at 10 kn, turning at 3 deg/s all the time (legs of 6 s, 18 deg from one
# side to the other, the first 3 s), while a coaster 1.5 km ahead crosses from port to
# starboard, keeping its range (its speed along our course is ours). The targets' true course
# and speed must come from the simulated NMEA in nav.nmea (HDT and ROT at 10 Hz, RMC, VTG and
# GGA at 1 Hz), not from the truth: issue 18's measured figure, 3 deg and 0.5 kn 60 s after
# acquisition (tests/core/eval/nav_goals_test.cc).
duration_s: 80
fps: 10
seed: 181
utc_start: 2024-09-12T09:30:00Z
rig: {baseline_m: 8.14, height_m: 20, camera: {width_px: 720, height_px: 480, hfov_deg: 43},
      vibration_deg: 0.005, timestamp_jitter_ms: 2}
own_ship:
  speed_kn: 10
  lat_deg: 54.42
  lon_deg: 10.31
  heading_deg: 35
  roll: {amplitude_deg: 1, period_s: 8}
  pitch: {amplitude_deg: 0.3, period_s: 12}
  manoeuvres:
    - {start_s: 0, end_s: 3, turn_rate_deg_s: 3}
    - {start_s: 3, end_s: 9, turn_rate_deg_s: -3}
    - {start_s: 9, end_s: 15, turn_rate_deg_s: 3}
    - {start_s: 15, end_s: 21, turn_rate_deg_s: -3}
    - {start_s: 21, end_s: 27, turn_rate_deg_s: 3}
    - {start_s: 27, end_s: 33, turn_rate_deg_s: -3}
    - {start_s: 33, end_s: 39, turn_rate_deg_s: 3}
    - {start_s: 39, end_s: 45, turn_rate_deg_s: -3}
    - {start_s: 45, end_s: 51, turn_rate_deg_s: 3}
    - {start_s: 51, end_s: 57, turn_rate_deg_s: -3}
    - {start_s: 57, end_s: 63, turn_rate_deg_s: 3}
    - {start_s: 63, end_s: 69, turn_rate_deg_s: -3}
    - {start_s: 69, end_s: 75, turn_rate_deg_s: 3}
    - {start_s: 75, end_s: 81, turn_rate_deg_s: -3}
environment: {sun: {elevation_deg: 35, azimuth_deg: -50}, sea_state: 3, glitter: 0.3,
              haze_visibility_km: 20, clouds: 0.3}
targets:
  - {name: coaster, type: cargo, length_m: 110, start: {x_m: -200, z_m: 1500}, course_deg: 44,
     speed_kn: 14, ais: {mmsi: 211234560, name: NORDSTERN, callsign: DCNS2}}
